#include <gtest/gtest.h>

#include <map>
#include <random>

#include "coders/connectivity/connectivity.hpp"
#include "coders/connectivity/vertex_map.hpp"

namespace cobra {
namespace {

std::vector<uint32_t> map_round_trip(const std::vector<uint32_t>& map, const std::vector<Triangle>& triangles,
                                     uint32_t vertices, size_t* bytes = nullptr) {
  ByteWriter out;
  encode_vertex_map(map, triangles, vertices, out);
  if (bytes) *bytes = out.size();
  std::vector<uint8_t> b = out.take();
  ByteReader in(b.data(), b.size(), "vertex map");
  std::vector<uint32_t> back = decode_vertex_map(in, uint32_t(map.size()), triangles, vertices);
  EXPECT_TRUE(in.at_end());
  return back;
}

// Every path of the coder: candidate hits, ranks among unused vertices (points with and without mapped neighbours),
// split copies of used vertices, and vertices no point maps to.
TEST(VertexMap, RandomMapsWithCopiesAndGapsRoundTrip) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const uint32_t points = 1 + rng() % 300, vertices = points + rng() % 50;
    std::vector<uint32_t> order(vertices);
    for (uint32_t v = 0; v < vertices; ++v) order[v] = v;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<uint32_t> map(points);
    for (uint32_t p = 0; p < points; ++p) map[p] = (p > 0 && rng() % 8 == 0) ? map[rng() % p] : order[p];
    std::vector<Triangle> triangles;
    for (uint32_t t = 0; points >= 3 && t < points; ++t) {
      const uint32_t a = rng() % points, b = (a + 1 + rng() % 3) % points, c = (b + 1) % points;
      if (a != b && b != c && a != c) triangles.push_back({a, b, c});
    }
    EXPECT_EQ(map_round_trip(map, triangles, vertices), map) << trial;
  }
}

// Exporters number vertices in the order triangles first use them, and that order follows the mesh only loosely
// (here: tiles of 8 x 8 quads). Draco's traversal is another order, so +-1/+-2 candidates often miss; ranks among the
// unused vertices from the latest neighbour's stay small. The escape from (largest used + 1) it replaced cost 2,040 B
// on this mesh (3.9 bits a vertex); ranks code it in 1,127 B.
TEST(VertexMap, FirstUseOrderOfATiledMeshIsCheap) {
  const uint32_t quads = 64, tile = 8;
  std::map<uint32_t, uint32_t> first_use;
  std::vector<Triangle> triangles;
  auto vertex = [&](uint32_t grid) { return first_use.emplace(grid, uint32_t(first_use.size())).first->second; };
  for (uint32_t ty = 0; ty < quads / tile; ++ty)
    for (uint32_t tx = 0; tx < quads / tile; ++tx)
      for (uint32_t y = ty * tile; y < (ty + 1) * tile; ++y)
        for (uint32_t x = tx * tile; x < (tx + 1) * tile; ++x) {
          const uint32_t a = y * (quads + 1) + x, c = a + quads + 1;
          triangles.push_back({vertex(a), vertex(a + 1), vertex(c + 1)});
          triangles.push_back({vertex(a), vertex(c + 1), vertex(c)});
        }
  ByteWriter out;
  encode_connectivity(uint32_t(first_use.size()), triangles, out);
  EXPECT_LT(out.size(), 1500u);
}

TEST(VertexMap, GarbageIsAnErrorNotACrash) {
  std::mt19937 rng(3);
  const std::vector<Triangle> triangles = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}};
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<uint8_t> b(1 + rng() % 24);
    for (uint8_t& x : b) x = uint8_t(rng());
    ByteWriter framed;
    framed.put_blob(b);
    std::vector<uint8_t> bytes = framed.take();
    ByteReader in(bytes.data(), bytes.size(), "garbage");
    try {
      const std::vector<uint32_t> map = decode_vertex_map(in, 5, triangles, 6);
      for (uint32_t v : map) EXPECT_LT(v, 6u);
    } catch (const Error&) {
    }
  }
}

}  // namespace
}  // namespace cobra
