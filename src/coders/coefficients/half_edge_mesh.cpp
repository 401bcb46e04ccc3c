#include "coders/coefficients/half_edge_mesh.hpp"

#include <algorithm>
#include <vector>

#include "coders/coefficients/half_edge_kernel.hpp"

namespace cobra {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Corner k of face f is 3f + k: at point t[k], leaving along t[k] -> t[k + 1], entering along t[k - 1] -> t[k].
inline uint32_t next_corner(uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
inline uint32_t previous_corner(uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }

// The faces' directed edges, each corner's leaving edge, bucketed by the point it leaves and sorted within a bucket
// by the point it reaches (then by corner, so by face): equal edges are neighbours, the first of them their group.
class DirectedEdges {
 public:
  DirectedEdges(const std::vector<Triangle>& faces, uint32_t points) : first_(size_t(points) + 1, 0) {
    for (const Triangle& t : faces)
      for (uint32_t p : t) ++first_[size_t(p) + 1];
    for (uint32_t p = 0; p < points; ++p) first_[p + 1] += first_[p];
    const size_t corners = faces.size() * 3;
    slots_.resize(corners);
    slot_of_.resize(corners);
    std::vector<uint32_t> fill(first_.begin(), first_.end() - 1);
    for (uint32_t c = 0; c < corners; ++c) {
      const Triangle& t = faces[c / 3];
      slots_[fill[t[c % 3]]++] = {t[(c % 3 + 1) % 3], c};
    }
    group_.resize(corners);
    for (uint32_t p = 0; p < points; ++p) {
      const auto begin = slots_.begin() + first_[p], end = slots_.begin() + first_[p + 1];
      std::sort(begin, end, [](const Slot& a, const Slot& b) { return a.to != b.to ? a.to < b.to : a.corner < b.corner; });
      for (uint32_t s = first_[p]; s < first_[p + 1]; ++s) {
        slot_of_[slots_[s].corner] = s;
        group_[s] = s > first_[p] && slots_[s - 1].to == slots_[s].to ? group_[s - 1] : s;
      }
    }
  }
  // The group of corner c's leaving edge.
  uint32_t group_of_corner(uint32_t c) const { return group_[slot_of_[c]]; }
  // The group of edge a -> b, or kNone if no face has it. O(log valence).
  uint32_t group(uint32_t a, uint32_t b) const {
    const auto begin = slots_.begin() + first_[a], end = slots_.begin() + first_[a + 1];
    const auto it = std::lower_bound(begin, end, b, [](const Slot& s, uint32_t to) { return s.to < to; });
    return it != end && it->to == b ? uint32_t(it - slots_.begin()) : kNone;
  }
  size_t groups() const { return slots_.size(); }  // group ids are below this
  // Corners at point p (in the order of the points they lead to).
  template <class Visit>
  void for_each_corner_at(uint32_t p, Visit&& visit) const {
    for (uint32_t s = first_[p]; s < first_[p + 1]; ++s) visit(slots_[s].corner);
  }

 private:
  struct Slot {
    uint32_t to, corner;
  };
  std::vector<uint32_t> first_;
  std::vector<Slot> slots_;
  std::vector<uint32_t> slot_of_, group_;
};

class HalfEdgeBuilder {
 public:
  HalfEdgeBuilder(const Connectivity& c, OpenMeshTriangles& mesh)
      : points_(uint32_t(c.point_vertex.size())),
        mesh_(mesh),
        faces_(proper_faces(c.point_triangles)),
        edges_(faces_, points_),
        taker_(edges_.groups(), kNone),
        alive_(faces_.size(), 0),
        fan_mark_(faces_.size(), 0) {}

  static std::vector<Triangle> proper_faces(const std::vector<Triangle>& triangles) {
    std::vector<Triangle> faces;
    faces.reserve(triangles.size());
    for (const Triangle& t : triangles)
      if (!is_degenerate(t)) faces.push_back(t);
    return faces;
  }

  void build() {
    take_faces();
    find_opposites();
    for (uint32_t p = 0; p < points_; ++p) open_closed_fans(p);
    fill_kernel();
  }

 private:
  // Each face whose directed edges no earlier taken face has takes them.
  void take_faces() {
    for (uint32_t f = 0; f < faces_.size(); ++f) {
      const uint32_t g[3] = {edges_.group_of_corner(3 * f), edges_.group_of_corner(3 * f + 1),
                             edges_.group_of_corner(3 * f + 2)};
      if (taker_[g[0]] != kNone || taker_[g[1]] != kNone || taker_[g[2]] != kNone) continue;
      for (int k = 0; k < 3; ++k) taker_[g[k]] = 3 * f + uint32_t(k);
      alive_[f] = 1;
    }
  }

  uint32_t point_of(uint32_t corner) const { return faces_[corner / 3][corner % 3]; }
  // Per corner of a taken face, the corner of a taken face that has its leaving edge reversed (kNone: a boundary).
  void find_opposites() {
    opposite_.assign(faces_.size() * 3, kNone);
    for (uint32_t c = 0; c < opposite_.size(); ++c) {
      if (!alive_[c / 3]) continue;
      const uint32_t g = edges_.group(point_of(next_corner(c)), point_of(c));
      if (g != kNone) opposite_[c] = taker_[g];
    }
  }
  // The corner opposite c's leaving edge if its face is still live.
  uint32_t opposite(uint32_t c) const {
    const uint32_t o = opposite_[c];
    return o != kNone && alive_[o / 3] ? o : kNone;
  }
  // Around a point, the corner after c (across c's leaving edge) and the one before (across its entering edge).
  uint32_t after(uint32_t c) const {
    const uint32_t across = opposite(c);
    return across == kNone ? kNone : next_corner(across);
  }
  uint32_t before(uint32_t c) const { return opposite(previous_corner(c)); }

  // The fans around point p, in the order of their lowest faces: each its first corner (a closed one: the corner of
  // its lowest face), its highest corner, and whether it closes.
  struct Fan {
    uint32_t first, highest;
    bool closed;
  };
  const std::vector<Fan>& fans_at(uint32_t p) {  // (valid until the next call)
    corners_.clear();
    edges_.for_each_corner_at(p, [&](uint32_t c) {
      if (alive_[c / 3]) corners_.push_back(c);
    });
    std::sort(corners_.begin(), corners_.end());
    fans_.clear();
    if (++mark_ == 0) {  // (after 2^32 calls: start the marks again)
      std::fill(fan_mark_.begin(), fan_mark_.end(), 0);
      mark_ = 1;
    }
    for (uint32_t c : corners_) {
      if (fan_mark_[c / 3] == mark_) continue;  // (one corner per face at p: the face marks it)
      uint32_t first = c;
      bool closed = false;
      for (uint32_t b = before(c), steps = 0; b != kNone; b = before(b)) {
        if (b == c || ++steps > corners_.size()) {  // (the bound only guards against a corrupt structure)
          closed = true;
          break;
        }
        first = b;
      }
      Fan fan{closed ? c : first, 0, closed};
      uint32_t x = fan.first;
      for (size_t steps = 0; x != kNone && steps <= corners_.size(); ++steps) {
        fan_mark_[x / 3] = mark_;
        fan.highest = std::max(fan.highest, x);
        x = after(x);
        if (x == fan.first) break;
      }
      fans_.push_back(fan);
    }
    return fans_;
  }

  // OpenMesh links a point's fans through their boundaries, which a closed fan has none of: with other fans around
  // it, each closed fan loses its highest face (which opens it and cannot close another).
  void open_closed_fans(uint32_t p) {
    const std::vector<Fan>& fans = fans_at(p);
    if (fans.size() < 2) return;
    for (const Fan& fan : fans)
      if (fan.closed) alive_[fan.highest / 3] = 0;
  }

  // Half-edges: an edge per face edge whose opposite no earlier live face made, 2e its first direction, 2e + 1 the
  // other; then the faces' cycles, the boundary half-edges' links at each point and the points' first half-edges.
  void fill_kernel() {
    std::vector<uint32_t> halfedge_of(edges_.groups(), kNone), to, face, next, face_halfedge;
    to.reserve(faces_.size() * 4);  // three per face and a few on boundaries (at most six)
    face.reserve(to.capacity());
    next.reserve(to.capacity());
    face_halfedge.reserve(faces_.size());
    uint32_t live_faces = 0;
    for (uint32_t f = 0; f < faces_.size(); ++f) {
      if (!alive_[f]) continue;
      uint32_t h[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t c = 3 * f + uint32_t(k), g = edges_.group_of_corner(c);
        if (halfedge_of[g] == kNone) {
          const uint32_t a = point_of(c), b = point_of(next_corner(c));
          const uint32_t e = uint32_t(to.size() / 2);
          halfedge_of[g] = 2 * e;
          to.push_back(b);
          to.push_back(a);
          face.resize(to.size(), kNone);
          next.resize(to.size(), kNone);
          const uint32_t across = opposite(c);
          if (across != kNone) halfedge_of[edges_.group_of_corner(across)] = 2 * e + 1;
        }
        h[k] = halfedge_of[g];
        face[h[k]] = live_faces;
      }
      for (int k = 0; k < 3; ++k) next[h[k]] = h[(k + 1) % 3];
      face_halfedge.push_back(h[2]);
      ++live_faces;
    }
    auto leaving = [&](uint32_t c) { return halfedge_of[edges_.group_of_corner(c)]; };
    std::vector<uint32_t> point_halfedge(points_, kNone);
    for (uint32_t p = 0; p < points_; ++p) {
      const std::vector<Fan>& fans = fans_at(p);
      if (fans.empty()) continue;
      if (fans[0].closed) {
        point_halfedge[p] = leaving(fans[0].highest);
        continue;
      }
      // Fan i's boundary half-edge into p (opposite its last corner's leaving one) leads to fan i + 1's out of p.
      std::vector<uint32_t> out(fans.size()), in(fans.size());
      for (size_t i = 0; i < fans.size(); ++i) {
        out[i] = leaving(previous_corner(fans[i].first)) ^ 1u;
        uint32_t last = fans[i].first;
        for (uint32_t x = after(last), steps = 0; x != kNone && steps <= corners_.size(); x = after(x), ++steps)
          last = x;
        in[i] = leaving(last) ^ 1u;
      }
      for (size_t i = 0; i < fans.size(); ++i) next[in[i]] = out[(i + 1) % fans.size()];
      point_halfedge[p] = out[0];
    }

    using Mesh = OpenMeshTriangles;
    mesh_.resize(points_, to.size() / 2, live_faces);
    for (uint32_t h = 0; h < to.size(); ++h) {
      const Mesh::HalfedgeHandle handle{int(h)};
      mesh_.set_vertex_handle(handle, Mesh::VertexHandle(int(to[h])));
      if (face[h] != kNone) mesh_.set_face_handle(handle, Mesh::FaceHandle(int(face[h])));
      mesh_.set_next_halfedge_handle(handle, Mesh::HalfedgeHandle(int(next[h])));
    }
    for (uint32_t p = 0; p < points_; ++p)
      if (point_halfedge[p] != kNone)
        mesh_.set_halfedge_handle(Mesh::VertexHandle(int(p)), Mesh::HalfedgeHandle(int(point_halfedge[p])));
    for (uint32_t f = 0; f < live_faces; ++f)
      mesh_.set_halfedge_handle(Mesh::FaceHandle(int(f)), Mesh::HalfedgeHandle(int(face_halfedge[f])));
  }

  const uint32_t points_;
  OpenMeshTriangles& mesh_;
  const std::vector<Triangle> faces_;
  const DirectedEdges edges_;
  std::vector<uint32_t> taker_;  // per directed-edge group, the corner of the taken face that has it
  std::vector<uint8_t> alive_;   // per face: taken and not dropped
  std::vector<uint32_t> opposite_;
  // fans_at's scratch: the corners at the point, its fans, and per face the call of fans_at that last reached it.
  std::vector<uint32_t> corners_;
  std::vector<Fan> fans_;
  std::vector<uint32_t> fan_mark_;
  uint32_t mark_ = 0;
};

}  // namespace

HalfEdgeMesh::HalfEdgeMesh(const Connectivity& c) : kernel_(std::make_unique<Kernel>()) {
  HalfEdgeBuilder(c, kernel_->mesh).build();
}
HalfEdgeMesh::~HalfEdgeMesh() = default;
HalfEdgeMesh::HalfEdgeMesh(HalfEdgeMesh&&) noexcept = default;
HalfEdgeMesh& HalfEdgeMesh::operator=(HalfEdgeMesh&&) noexcept = default;

size_t HalfEdgeMesh::bytes() const {
  // OpenMesh's arrays: per vertex a point (3 floats) and a half-edge; per half-edge its face, vertex, next and
  // previous; per face a half-edge.
  const OpenMeshTriangles& m = kernel_->mesh;
  return m.n_vertices() * 16 + m.n_halfedges() * 16 + m.n_faces() * 4;
}

}  // namespace cobra
