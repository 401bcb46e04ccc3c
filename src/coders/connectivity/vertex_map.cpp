#include "coders/connectivity/vertex_map.hpp"

#include <algorithm>

#include "coders/entropy/symbol_coder.hpp"

namespace cobra {
namespace {

constexpr int64_t kCandidateOffsets[] = {1, -1, 2, -2};

// Neighbours of each point, each list in a fixed order (triangle order, then corner order).
std::vector<std::vector<uint32_t>> point_neighbours(uint32_t points, const std::vector<Triangle>& triangles) {
  std::vector<std::vector<uint32_t>> adjacency(points);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      adjacency[t[k]].push_back(t[(k + 1) % 3]);
      adjacency[t[k]].push_back(t[(k + 2) % 3]);
    }
  return adjacency;
}

class CandidateBuilder {
 public:
  CandidateBuilder(uint32_t points, const std::vector<Triangle>& triangles, uint32_t vertices)
      : adjacency_(point_neighbours(points, triangles)), used_(vertices, 0), vertices_(vertices) {}

  const std::vector<uint32_t>& candidates(uint32_t point, const std::vector<uint32_t>& mapped) {
    list_.clear();
    for (uint32_t n : adjacency_[point]) {
      if (n >= point) continue;  // not mapped yet
      for (int64_t d : kCandidateOffsets) {
        int64_t x = int64_t(mapped[n]) + d;
        if (x < 0 || x >= int64_t(vertices_) || used_[size_t(x)]) continue;
        if (std::find(list_.begin(), list_.end(), uint32_t(x)) == list_.end()) list_.push_back(uint32_t(x));
      }
    }
    return list_;
  }
  void mark(uint32_t vertex) {
    used_[vertex] = 1;
    next_ = std::max<int64_t>(next_, int64_t(vertex) + 1);
  }
  int64_t next_unseen() const { return next_; }

 private:
  std::vector<std::vector<uint32_t>> adjacency_;
  std::vector<uint8_t> used_;
  std::vector<uint32_t> list_;
  uint32_t vertices_;
  int64_t next_ = 0;
};

}  // namespace

void encode_vertex_map(const std::vector<uint32_t>& point_vertex, const std::vector<Triangle>& point_triangles,
                       uint32_t vertices, ByteWriter& out) {
  const uint32_t points = uint32_t(point_vertex.size());
  CandidateBuilder builder(points, point_triangles, vertices);
  std::vector<int32_t> choices, escapes;
  choices.reserve(points);
  for (uint32_t p = 0; p < points; ++p) {
    const std::vector<uint32_t>& list = builder.candidates(p, point_vertex);
    auto it = std::find(list.begin(), list.end(), point_vertex[p]);
    if (it != list.end()) {
      choices.push_back(int32_t(it - list.begin()) + 1);
    } else {
      choices.push_back(0);
      escapes.push_back(int32_t(int64_t(point_vertex[p]) - builder.next_unseen()));
    }
    builder.mark(point_vertex[p]);
  }
  encode_residuals(choices, out);
  encode_residuals(escapes, out);
}

std::vector<uint32_t> decode_vertex_map(ByteReader& in, uint32_t points, const std::vector<Triangle>& point_triangles,
                                        uint32_t vertices) {
  std::vector<int32_t> choices = decode_residuals(in, points);
  std::vector<int32_t> escapes = decode_residuals(in, points);
  if (choices.size() != points) in.fail("vertex map has " + std::to_string(choices.size()) + " entries, expected " +
                                        std::to_string(points));
  CandidateBuilder builder(points, point_triangles, vertices);
  std::vector<uint32_t> point_vertex(points);
  size_t next_escape = 0;
  for (uint32_t p = 0; p < points; ++p) {
    const std::vector<uint32_t>& list = builder.candidates(p, point_vertex);
    int64_t vertex;
    if (choices[p] == 0) {
      if (next_escape >= escapes.size()) in.fail("vertex map runs out of explicit entries");
      vertex = builder.next_unseen() + escapes[next_escape++];
    } else {
      if (choices[p] < 0 || size_t(choices[p]) > list.size()) in.fail("vertex map candidate out of range");
      vertex = list[size_t(choices[p]) - 1];
    }
    if (vertex < 0 || vertex >= int64_t(vertices)) in.fail("vertex map entry out of range");
    point_vertex[p] = uint32_t(vertex);
    builder.mark(uint32_t(vertex));
  }
  if (next_escape != escapes.size()) in.fail("vertex map has unused explicit entries");
  return point_vertex;
}

}  // namespace cobra
