#include <gtest/gtest.h>

#include <algorithm>

#include "coders/connectivity/connectivity.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

Connectivity round_trip(const Animation& a, ConnectivityMethod* method = nullptr) {
  ByteWriter out;
  Connectivity encoded = encode_connectivity(a.vertices, a.triangles, out, method);
  std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "CONN");
  Connectivity decoded = decode_connectivity(in, a.vertices, encoded.triangles.size());
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(decoded.triangles, encoded.triangles);
  EXPECT_EQ(decoded.point_vertex, encoded.point_vertex);
  EXPECT_EQ(decoded.point_triangles, encoded.point_triangles);
  EXPECT_EQ(decoded.unreferenced, encoded.unreferenced);
  // Every input triangle comes back, with its orientation.
  EXPECT_EQ(canonical_triangles(decoded.triangles), canonical_triangles(a.triangles));
  return decoded;
}

TEST(Connectivity, SheetUsesEdgebreaker) {
  ConnectivityMethod method;
  round_trip(procedural::make_sheet_animation(), &method);
  EXPECT_EQ(method, ConnectivityMethod::kEdgebreaker);
}

TEST(Connectivity, ManyComponentsAndAShuffledOrder) {
  procedural::SheetOptions o;
  o.components = 5;
  o.shuffle_vertices = true;
  round_trip(procedural::make_sheet_animation(o));
}

TEST(Connectivity, UnreferencedVerticesAreImplied) {
  procedural::SheetOptions o;
  o.unreferenced = 7;
  Connectivity c = round_trip(procedural::make_sheet_animation(o));
  ASSERT_EQ(c.unreferenced.size(), 7u);
  EXPECT_EQ(c.unreferenced.front(), o.columns * o.rows);
}

TEST(Connectivity, DegenerateTrianglesComeBack) {
  procedural::SheetOptions o;
  o.degenerate = 4;
  round_trip(procedural::make_sheet_animation(o));
}

TEST(Connectivity, BowTieVertexIsSplitAndMappedBack) {
  procedural::SheetOptions o;
  o.components = 2;
  o.bow_tie = true;
  Connectivity c = round_trip(procedural::make_sheet_animation(o));
  EXPECT_GT(c.point_vertex.size(), size_t(2 * o.columns * o.rows - 2)) << "Draco splits the bow-tie vertex";
}

TEST(Connectivity, NonManifoldEdgeStillRoundTrips) {
  // Three triangles on one edge: Draco cannot keep this as is; either it splits or the indexed fallback takes over.
  Animation a = procedural::make_sheet_animation({3, 3, 2});
  a.triangles.push_back({0, 1, 8});
  round_trip(a);
}

TEST(Connectivity, NoTrianglesAtAll) {
  Animation a = procedural::make_sheet_animation({3, 3, 2});
  a.triangles.clear();
  Connectivity c = round_trip(a);
  EXPECT_TRUE(c.triangles.empty());
}

TEST(Connectivity, TruncatedSectionIsRejected) {
  Animation a = procedural::make_sheet_animation();
  ByteWriter out;
  Connectivity encoded = encode_connectivity(a.vertices, a.triangles, out);
  std::vector<uint8_t> bytes = out.take();
  for (size_t cut : {size_t(0), size_t(1), bytes.size() / 2, bytes.size() - 1}) {
    ByteReader in(bytes.data(), cut, "CONN");
    EXPECT_THROW(decode_connectivity(in, a.vertices, encoded.triangles.size()), Error) << cut;
  }
}

}  // namespace
}  // namespace cobra
