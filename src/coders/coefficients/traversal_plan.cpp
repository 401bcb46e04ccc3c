#include "coders/coefficients/traversal_plan.hpp"

#include "coders/coefficients/constrained_front.hpp"
#include "coders/coefficients/half_edge_kernel.hpp"

namespace cobra {
namespace {

using Mesh = OpenMeshTriangles;

// Which points and faces a walk covers: every one, or one part's (plan_part_traversal), whose points have indices of
// their own in order. The half-edges of a part are those with a face of the part on either side; a half-edge whose
// own face is outside is a boundary of it. (Only the part's points are ever asked for their local index.)
class WalkedPart {
 public:
  explicit WalkedPart(const Mesh& mesh) : mesh_(mesh) {}
  WalkedPart(const Mesh& mesh, const MeshParts& parts, uint8_t part) : mesh_(mesh), parts_(&parts), part_(part) {}
  uint32_t points() const { return parts_ ? uint32_t(parts_->points[part_].size()) : uint32_t(mesh_.n_vertices()); }
  uint32_t local(Mesh::VertexHandle h) const {
    return parts_ ? parts_->point_local[size_t(h.idx())] : uint32_t(h.idx());
  }
  Mesh::VertexHandle handle(uint32_t local) const {
    return Mesh::VertexHandle(int(parts_ ? parts_->points[part_][local] : local));
  }
  bool has_face(Mesh::HalfedgeHandle h) const {
    const Mesh::FaceHandle f = mesh_.face_handle(h);
    return f.is_valid() && (!parts_ || parts_->face_part[size_t(f.idx())] == part_);
  }
  // (Every edge of the whole mesh has a face on one side at least.)
  bool has_edge(Mesh::HalfedgeHandle h) const {
    return !parts_ || has_face(h) || has_face(mesh_.opposite_halfedge_handle(h));
  }
  uint32_t valence(Mesh::VertexHandle h) const {
    uint32_t n = 0;
    for (Mesh::HalfedgeHandle out : mesh_.voh_range(h)) n += has_edge(out);
    return n;
  }

 private:
  const Mesh& mesh_;
  const MeshParts* parts_ = nullptr;  // null: the whole mesh
  uint8_t part_ = 0;
};

class PlanBuilder {
 public:
  PlanBuilder(const Connectivity& c, const Mesh& mesh, const WalkedPart& part)
      : c_(c), mesh_(mesh), part_(part), coded_(c.vertices, 0) {
    plan_.ref_begin.push_back(0);
    for (const Triangle& t : c.triangles)
      if (!is_degenerate(t)) plan_.triangles.push_back(t);
  }

  // Most constrained first (constrained_front.hpp). Against a breadth-first walk: 3.8% fewer coefficient bytes over
  // the shared animations at the KG 0.3 knobs (scripts/fixed_knob_bytes.py), 3.4% at KG 0.1, none larger by more
  // than 0.1%.
  TraversalPlan build() {
    const uint32_t points = part_.points();
    std::vector<uint32_t> valence(points);
    for (uint32_t p = 0; p < points; ++p) valence[p] = part_.valence(part_.handle(p));
    ConstrainedFront front(valence);
    auto code = [&](uint32_t p, bool seed) {
      const Mesh::VertexHandle h = part_.handle(p);
      front.visit(p);
      visit(h, seed);
      // One circulation: each outgoing half-edge h -> a finds a (the vertex-vertex order) and, with a face
      // (h, a, b), completes it.
      for (Mesh::HalfedgeHandle out : mesh_.voh_range(h)) {
        if (!part_.has_edge(out)) continue;
        const uint32_t a = part_.local(mesh_.to_vertex_handle(out));
        front.find(a);
        if (!part_.has_face(out)) continue;
        front.complete(a, part_.local(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(out))));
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

  uint32_t vertex_of(Mesh::VertexHandle h) const { return c_.point_vertex[part_.local(h)]; }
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
      if (!part_.has_face(out)) continue;
      Mesh::HalfedgeHandle ab = mesh_.next_halfedge_handle(out);  // a -> b
      Mesh::VertexHandle a = mesh_.from_vertex_handle(ab), b = mesh_.to_vertex_handle(ab);
      if (!is_coded(a) || !is_coded(b)) continue;
      Mesh::HalfedgeHandle ba = mesh_.opposite_halfedge_handle(ab);
      if (!part_.has_face(ba)) continue;
      Mesh::VertexHandle far = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(ba));
      if (!is_coded(far) || vertex_of(far) == v) continue;
      plan_.refs.insert(plan_.refs.end(), {vertex_of(a), vertex_of(b), vertex_of(far)});
    }
    if (plan_.refs.size() > start) {
      plan_.kind.push_back(PredictionKind::kParallelogram);
    } else {
      for (Mesh::HalfedgeHandle out : mesh_.voh_range(h)) {
        if (!part_.has_edge(out)) continue;
        const Mesh::VertexHandle n = mesh_.to_vertex_handle(out);
        if (is_coded(n) && vertex_of(n) != v) plan_.refs.push_back(vertex_of(n));
      }
      plan_.kind.push_back(PredictionKind::kNeighbours);
    }
    emit(v);
  }

  const Connectivity& c_;
  const Mesh& mesh_;
  const WalkedPart& part_;
  std::vector<uint8_t> coded_;
  TraversalPlan plan_;
  uint32_t last_ = kNone, last_seed_ = kNone;
};

}  // namespace

TraversalPlan plan_traversal(const Connectivity& c, const HalfEdgeMesh& mesh) {
  const WalkedPart everything(mesh.kernel().mesh);
  return PlanBuilder(c, mesh.kernel().mesh, everything).build();
}

TraversalPlan plan_traversal(const Connectivity& c) { return plan_traversal(c, HalfEdgeMesh(c)); }

MeshParts mesh_parts(const HalfEdgeMesh& half_edges, const std::vector<uint8_t>& point_part, uint32_t parts) {
  const Mesh& mesh = half_edges.kernel().mesh;
  MeshParts m;
  m.points.resize(parts);
  m.point_local.resize(point_part.size());
  for (uint32_t p = 0; p < point_part.size(); ++p) {
    std::vector<uint32_t>& points = m.points[point_part[p]];
    m.point_local[p] = uint32_t(points.size());
    points.push_back(p);
  }
  m.face_part.assign(mesh.n_faces(), kNoPart);
  for (Mesh::FaceHandle f : mesh.faces()) {
    Mesh::HalfedgeHandle h = mesh.halfedge_handle(f);
    const uint8_t part = point_part[size_t(mesh.to_vertex_handle(h).idx())];
    h = mesh.next_halfedge_handle(h);
    if (point_part[size_t(mesh.to_vertex_handle(h).idx())] != part) continue;
    h = mesh.next_halfedge_handle(h);
    if (point_part[size_t(mesh.to_vertex_handle(h).idx())] != part) continue;
    m.face_part[size_t(f.idx())] = part;
  }
  return m;
}

TraversalPlan plan_part_traversal(const Connectivity& part_mesh, const HalfEdgeMesh& mesh, const MeshParts& parts,
                                  uint8_t part) {
  const WalkedPart walked(mesh.kernel().mesh, parts, part);
  return PlanBuilder(part_mesh, mesh.kernel().mesh, walked).build();
}

}  // namespace cobra
