// The order in which vertices' coefficient vectors are coded and, for each, how it is predicted from vertices coded
// before it. Built from the connectivity alone, so encoder and decoder build the same plan.
//
// The walk goes over OpenMesh half-edges on Draco's points, seeded at the lowest unvisited point of each component,
// most constrained point first (the one completing the most triangles with coded corners; traversal_plan.cpp). A vertex is predicted by the average of every parallelogram a + b - c it completes
// (triangle (v, a, b) with a, b coded, c the far vertex across edge ab, coded); else by the average of its coded
// neighbours; else (first vertex of a component) from the previous seed. Vertices no triangle uses come last, each
// predicted from the one before. Points that are split copies of an already coded vertex cost nothing.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/half_edge_mesh.hpp"
#include "coders/connectivity/connectivity.hpp"

namespace cobra {

enum class PredictionKind : uint8_t {
  kParallelogram,  // refs hold triples (a, b, c): mean of a + b - c
  kNeighbours,     // refs hold vertices: their mean
  kPrevious,       // refs hold one vertex (or none: predict zero)
};

struct TraversalPlan {
  std::vector<uint32_t> order;  // input vertices, each exactly once
  std::vector<PredictionKind> kind;
  std::vector<uint32_t> ref_begin;  // refs of step s are refs[ref_begin[s] .. ref_begin[s + 1])
  std::vector<uint32_t> refs;       // input vertices
  // The mesh over input vertices, degenerate triangles left out: what the twin map and the predictions across seams
  // work over (coefficient_twins.hpp, plan_across_seams.hpp).
  std::vector<Triangle> triangles;
};

// Cost O(T) time and memory; the second form without building the half-edges again.
TraversalPlan plan_traversal(const Connectivity& connectivity);
TraversalPlan plan_traversal(const Connectivity& connectivity, const HalfEdgeMesh& mesh);

// The mesh's points cut into parts (vertex clusters), with what walking a part needs: each point's index among its
// part's points, each part's points in order, and each face's part (kNoPart when its corners are in several).
constexpr uint8_t kNoPart = 255;
struct MeshParts {
  std::vector<uint32_t> point_local;
  std::vector<std::vector<uint32_t>> points;
  std::vector<uint8_t> face_part;  // per face of the half-edge mesh
};
// point_part: each point's part, below `parts`. Cost O(P + T).
MeshParts mesh_parts(const HalfEdgeMesh& mesh, const std::vector<uint8_t>& point_part, uint32_t parts);
// Part `part` walked as a mesh of its own: its points, over the faces of the part, the other faces taken for holes.
// `part_mesh` is the part's connectivity over its own indices (its points those of the part, in order:
// cluster_connectivities). Cost O(the part's points and faces).
TraversalPlan plan_part_traversal(const Connectivity& part_mesh, const HalfEdgeMesh& mesh, const MeshParts& parts,
                                  uint8_t part);

// What a plan holds in memory (but its triangles), for a decoder's resident_bytes().
inline size_t plan_bytes(const TraversalPlan& p) {
  return p.order.size() * 4 + p.kind.size() + p.ref_begin.size() * 4 + p.refs.size() * 4;
}

// round(sum / count) with ties up, exact on integers: what every prediction divides with.
inline int64_t rounded_mean(int64_t sum, int64_t count) {
  int64_t twice = 2 * sum + count, den = 2 * count;
  int64_t q = twice / den;
  return (twice % den != 0 && (twice < 0)) ? q - 1 : q;  // floor division
}

// Prediction of component `component` of step s's vertex from the already known values (row-major, stride).
inline int64_t predict_step(const TraversalPlan& plan, size_t s, const int32_t* values, size_t stride) {
  const uint32_t* r = plan.refs.data() + plan.ref_begin[s];
  const size_t n = plan.ref_begin[s + 1] - plan.ref_begin[s];
  if (n == 0) return 0;
  int64_t sum = 0;
  switch (plan.kind[s]) {
    case PredictionKind::kParallelogram:
      for (size_t i = 0; i < n; i += 3)
        sum += int64_t(values[r[i] * stride]) + values[r[i + 1] * stride] - values[r[i + 2] * stride];
      return rounded_mean(sum, int64_t(n / 3));
    case PredictionKind::kNeighbours:
      for (size_t i = 0; i < n; ++i) sum += values[r[i] * stride];
      return rounded_mean(sum, int64_t(n));
    case PredictionKind::kPrevious:
      return values[r[0] * stride];
  }
  return 0;
}

}  // namespace cobra
