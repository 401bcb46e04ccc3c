#include "coders/coefficients/plan_across_seams.hpp"

#include <algorithm>

#include "coders/coefficients/coefficient_twins.hpp"
#include "coders/coefficients/constrained_front.hpp"

namespace cobra {
namespace {

// Welded triangles looked at around a vertex, wherever the walk or a prediction looks: real meshes have a dozen or
// fewer.
constexpr uint32_t kMaxSeamTriangles = 32;

struct WeldedMesh {
  std::vector<Triangle> triangles;   // over group roots, none degenerate
  std::vector<uint32_t> begin, ids;  // the triangles around each root: ids[begin[g] .. begin[g + 1])
};

WeldedMesh weld(const std::vector<Triangle>& triangles, const std::vector<uint32_t>& root) {
  WeldedMesh m;
  for (const Triangle& t : triangles) {
    const Triangle w = {root[t[0]], root[t[1]], root[t[2]]};
    if (!is_degenerate(w)) m.triangles.push_back(w);
  }
  m.begin.assign(root.size() + 1, 0);
  for (const Triangle& t : m.triangles)
    for (uint32_t g : t) ++m.begin[g + 1];
  for (size_t g = 0; g < root.size(); ++g) m.begin[g + 1] += m.begin[g];
  m.ids.resize(m.begin.back());
  std::vector<uint32_t> fill(m.begin.begin(), m.begin.end() - 1);
  for (uint32_t t = 0; t < m.triangles.size(); ++t)
    for (uint32_t g : m.triangles[t]) m.ids[fill[g]++] = t;
  return m;
}

// The order over the welded mesh, most constrained group first (constrained_front.hpp; a group's valence is its
// welded triangles), seeded at the first group
// in the plan's order not yet reached; each group's vertices together, in the plan's order. Vertices of no
// triangle keep their places at the end.
std::vector<uint32_t> welded_order(const TraversalPlan& plan, const std::vector<uint32_t>& root,
                                   const WeldedMesh& mesh) {
  const size_t vertices = root.size();
  std::vector<uint32_t> members_begin(vertices + 1, 0), members(plan.order.size());
  for (uint32_t v : plan.order) ++members_begin[root[v] + 1];
  for (size_t g = 0; g < vertices; ++g) members_begin[g + 1] += members_begin[g];
  {
    std::vector<uint32_t> fill(members_begin.begin(), members_begin.end() - 1);
    for (uint32_t v : plan.order) members[fill[root[v]]++] = v;
  }
  auto around = [&](uint32_t g) { return std::min(mesh.begin[g + 1] - mesh.begin[g], kMaxSeamTriangles); };
  std::vector<uint32_t> valence(vertices);
  for (uint32_t g = 0; g < vertices; ++g) valence[g] = around(g);
  ConstrainedFront front(valence);
  std::vector<uint32_t> order;
  order.reserve(plan.order.size());
  auto code = [&](uint32_t g) {
    front.visit(g);
    order.insert(order.end(), members.begin() + members_begin[g], members.begin() + members_begin[g + 1]);
    for (uint32_t k = 0; k < around(g); ++k) {
      const Triangle& t = mesh.triangles[mesh.ids[mesh.begin[g] + k]];
      const int corner = t[0] == g ? 0 : t[1] == g ? 1 : 2;
      const uint32_t a = t[(corner + 1) % 3], b = t[(corner + 2) % 3];
      front.find(a);
      front.find(b);
      front.complete(a, b);
    }
  };
  for (uint32_t v : plan.order) {
    const uint32_t g = root[v];
    if (front.visited(g) || mesh.begin[g + 1] == mesh.begin[g]) continue;
    code(g);
    for (uint32_t x = front.next(); x != ConstrainedFront::kNone; x = front.next()) code(x);
  }
  for (uint32_t v : plan.order)
    if (!front.visited(root[v])) order.push_back(v);  // no welded triangle: in the plan's order
  return order;
}

}  // namespace

TraversalPlan plan_across_seams(const TraversalPlan& plan, const std::vector<uint32_t>& twin_of) {
  const size_t steps = plan.order.size();
  std::vector<uint32_t> root(twin_of.size());
  for (size_t v = 0; v < twin_of.size(); ++v) root[v] = twin_of[v] == kNoTwin ? uint32_t(v) : twin_of[v];
  const WeldedMesh mesh = weld(plan.triangles, root);
  TraversalPlan p;
  p.order = welded_order(plan, root, mesh);
  constexpr uint32_t kUncoded = UINT32_MAX;
  std::vector<uint32_t> first_step(twin_of.size(), kUncoded);  // per root
  for (size_t s = 0; s < steps; ++s) {
    uint32_t& first = first_step[root[p.order[s]]];
    if (first == kUncoded) first = uint32_t(s);
  }
  auto stand_in = [&](uint32_t g) { return p.order[first_step[g]]; };
  uint32_t previous_seed = kUncoded;
  p.kind.reserve(steps);
  p.ref_begin.reserve(steps + 1);
  p.ref_begin.push_back(0);
  std::vector<uint32_t> seen;  // neighbours gathered for the step
  for (size_t s = 0; s < steps; ++s) {
    const uint32_t g = root[p.order[s]];
    auto coded = [&](uint32_t x) { return first_step[x] < s; };
    const size_t start = p.refs.size();
    PredictionKind kind = PredictionKind::kParallelogram;
    if (first_step[g] == s) {
      const uint32_t around = std::min(mesh.begin[g + 1] - mesh.begin[g], kMaxSeamTriangles);
      for (uint32_t k = 0; k < around; ++k) {
        const uint32_t t = mesh.ids[mesh.begin[g] + k];
        const Triangle& tri = mesh.triangles[t];
        const int corner = tri[0] == g ? 0 : tri[1] == g ? 1 : 2;
        const uint32_t a = tri[(corner + 1) % 3], b = tri[(corner + 2) % 3];
        if (!coded(a) || !coded(b)) continue;
        const uint32_t around_a = std::min(mesh.begin[a + 1] - mesh.begin[a], kMaxSeamTriangles);
        for (uint32_t j = 0; j < around_a; ++j) {
          const uint32_t u = mesh.ids[mesh.begin[a] + j];
          if (u == t) continue;
          const Triangle& other = mesh.triangles[u];
          if (other[0] != b && other[1] != b && other[2] != b) continue;
          const uint32_t c = other[0] != a && other[0] != b ? other[0] : other[1] != a && other[1] != b ? other[1] : other[2];
          if (c == g || !coded(c)) continue;
          p.refs.insert(p.refs.end(), {stand_in(a), stand_in(b), stand_in(c)});
        }
      }
      if (p.refs.size() == start) {
        kind = PredictionKind::kNeighbours;
        seen.clear();
        for (uint32_t k = 0; k < around; ++k)
          for (uint32_t x : mesh.triangles[mesh.ids[mesh.begin[g] + k]])
            if (x != g && coded(x) && std::find(seen.begin(), seen.end(), x) == seen.end()) seen.push_back(x);
        for (uint32_t x : seen) p.refs.push_back(stand_in(x));
      }
    }
    if (p.refs.size() == start) {
      // A copy (not predicted), a seed (from the seed before) or a vertex of no triangle (from the vertex before).
      kind = PredictionKind::kPrevious;
      const bool seed = first_step[g] == s && mesh.begin[g + 1] > mesh.begin[g];
      const uint32_t from = seed ? previous_seed : s > 0 ? p.order[s - 1] : kUncoded;
      if (from != kUncoded) p.refs.push_back(from);
      if (seed) previous_seed = p.order[s];
    }
    p.kind.push_back(kind);
    p.ref_begin.push_back(uint32_t(p.refs.size()));
  }
  return p;
}

}  // namespace cobra
