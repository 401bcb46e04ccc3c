#include "coders/coefficients/traversal_plan.hpp"

// GCC 12 reports a false -Wmaybe-uninitialized inside OpenMesh's property containers instantiated here.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning and would warn about the pragma
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Core/Mesh/PolyConnectivity.hh>
#include <OpenMesh/Core/Mesh/TriConnectivity.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "coders/coefficients/constrained_front.hpp"

namespace cobra {
namespace {

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh refuses complex edges and vertices (add_face returns an invalid handle) and asserts on repeated corners;
// such faces are left out of the walk (they still come back in the connectivity, only prediction ignores them).
Mesh build_mesh(const Connectivity& c) {
  Mesh mesh;
  const uint32_t points = uint32_t(c.point_vertex.size());
  // Room for every element first: add_face then never regrows the kernel's arrays (edges: about 1.5 per triangle,
  // each boundary edge adding a half).
  mesh.reserve(points, c.point_triangles.size() * 3 / 2 + points, c.point_triangles.size());
  for (uint32_t p = 0; p < points; ++p) mesh.add_vertex(Mesh::Point(0, 0, 0));
  for (const Triangle& t : c.point_triangles) {
    if (is_degenerate(t)) continue;
    mesh.add_face(Mesh::VertexHandle(int(t[0])), Mesh::VertexHandle(int(t[1])), Mesh::VertexHandle(int(t[2])));
  }
  return mesh;
}

class PlanBuilder {
 public:
  explicit PlanBuilder(const Connectivity& c) : c_(c), mesh_(build_mesh(c)), coded_(c.vertices, 0) {
    plan_.ref_begin.push_back(0);
    for (const Triangle& t : c.triangles)
      if (!is_degenerate(t)) plan_.triangles.push_back(t);
  }

  // Most constrained first (constrained_front.hpp). Against a breadth-first walk: 3.8% fewer coefficient bytes over
  // the shared animations at the KG 0.3 knobs (scripts/fixed_knob_bytes.py), 3.4% at KG 0.1, none larger by more
  // than 0.1%.
  TraversalPlan build() {
    const uint32_t points = uint32_t(mesh_.n_vertices());
    std::vector<uint32_t> valence(points);
    for (uint32_t p = 0; p < points; ++p) valence[p] = uint32_t(mesh_.valence(Mesh::VertexHandle(int(p))));
    ConstrainedFront front(valence);
    auto code = [&](uint32_t p, bool seed) {
      const Mesh::VertexHandle h{int(p)};
      front.visit(p);
      visit(h, seed);
      // One circulation: each outgoing half-edge h -> a finds a (the vertex-vertex order) and, with a face
      // (h, a, b), completes it.
      for (Mesh::HalfedgeHandle out : mesh_.voh_range(h)) {
        const uint32_t a = uint32_t(mesh_.to_vertex_handle(out).idx());
        front.find(a);
        if (mesh_.is_boundary(out)) continue;
        front.complete(a, uint32_t(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(out)).idx()));
      }
    };
    for (uint32_t seed = 0; seed < points; ++seed) {
      if (front.visited(seed)) continue;
      code(seed, /*seed=*/true);
      for (uint32_t p = front.next(); p != ConstrainedFront::kNone; p = front.next()) code(p, false);
    }
    for (uint32_t v : c_.unreferenced) {
      plan_.kind.push_back(PredictionKind::kPrevious);
      if (last_ != kNone) plan_.refs.push_back(last_);
      emit(v);
    }
    return std::move(plan_);
  }

 private:
  static constexpr uint32_t kNone = UINT32_MAX;

  uint32_t vertex_of(Mesh::VertexHandle h) const { return c_.point_vertex[size_t(h.idx())]; }
  bool is_coded(Mesh::VertexHandle h) const { return coded_[vertex_of(h)] != 0; }

  void emit(uint32_t v) {
    plan_.order.push_back(v);
    plan_.ref_begin.push_back(uint32_t(plan_.refs.size()));
    coded_[v] = 1;
    last_ = v;
  }

  void visit(Mesh::VertexHandle h, bool seed) {
    const uint32_t v = vertex_of(h);
    if (coded_[v]) return;  // a split copy of a vertex already coded
    if (seed) {
      plan_.kind.push_back(PredictionKind::kPrevious);
      if (last_seed_ != kNone) plan_.refs.push_back(last_seed_);
      last_seed_ = v;
      emit(v);
      return;
    }
    // Parallelograms: for each outgoing half-edge h->a whose face (h, a, b) has a, b coded, the far vertex c of
    // the face across edge a-b.
    const size_t start = plan_.refs.size();
    for (Mesh::HalfedgeHandle out : mesh_.voh_range(h)) {
      if (mesh_.is_boundary(out)) continue;
      Mesh::HalfedgeHandle ab = mesh_.next_halfedge_handle(out);  // a -> b
      Mesh::VertexHandle a = mesh_.from_vertex_handle(ab), b = mesh_.to_vertex_handle(ab);
      if (!is_coded(a) || !is_coded(b)) continue;
      Mesh::HalfedgeHandle ba = mesh_.opposite_halfedge_handle(ab);
      if (mesh_.is_boundary(ba)) continue;
      Mesh::VertexHandle far = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(ba));
      if (!is_coded(far) || vertex_of(far) == v) continue;
      plan_.refs.insert(plan_.refs.end(), {vertex_of(a), vertex_of(b), vertex_of(far)});
    }
    if (plan_.refs.size() > start) {
      plan_.kind.push_back(PredictionKind::kParallelogram);
    } else {
      for (Mesh::VertexHandle n : mesh_.vv_range(h))
        if (is_coded(n) && vertex_of(n) != v) plan_.refs.push_back(vertex_of(n));
      plan_.kind.push_back(PredictionKind::kNeighbours);
    }
    emit(v);
  }

  const Connectivity& c_;
  Mesh mesh_;
  std::vector<uint8_t> coded_;
  TraversalPlan plan_;
  uint32_t last_ = kNone, last_seed_ = kNone;
};

}  // namespace

TraversalPlan plan_traversal(const Connectivity& c) { return PlanBuilder(c).build(); }

}  // namespace cobra
