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

// The faces' directed edges (each corner's leaving one) bucketed by the point they leave, sorted within a bucket by
// the point they reach: a lookup is a binary search over a point's few edges.
class DirectedEdges {
 public:
  DirectedEdges(const std::vector<Triangle>& faces, uint32_t points) : first_(size_t(points) + 1, 0) {
    for (const Triangle& t : faces)
      for (uint32_t p : t) ++first_[size_t(p) + 1];
    for (uint32_t p = 0; p < points; ++p) first_[p + 1] += first_[p];
    slots_.resize(faces.size() * 3);
    std::vector<uint32_t> fill(first_.begin(), first_.end() - 1);
    for (uint32_t c = 0; c < slots_.size(); ++c) {
      const Triangle& t = faces[c / 3];
      slots_[fill[t[c % 3]]++] = {t[(c % 3 + 1) % 3], c};
    }
    for (uint32_t p = 0; p < points; ++p) {
      const auto begin = slots_.begin() + first_[p], end = slots_.begin() + first_[p + 1];
      std::sort(begin, end, [](const Slot& x, const Slot& y) { return x.to < y.to; });
      auto same_end = [](const Slot& x, const Slot& y) { return x.to == y.to; };
      repeats_ = repeats_ || std::adjacent_find(begin, end, same_end) != end;
    }
  }
  // Whether two faces share a directed edge.
  bool repeats() const { return repeats_; }
  // The corner whose leaving edge is a -> b, or kNone. O(log valence).
  uint32_t corner(uint32_t a, uint32_t b) const {
    const auto begin = slots_.begin() + first_[a], end = slots_.begin() + first_[a + 1];
    const auto it = std::lower_bound(begin, end, b, [](const Slot& s, uint32_t to) { return s.to < to; });
    return it != end && it->to == b ? it->corner : kNone;
  }

 private:
  struct Slot {
    uint32_t to, corner;
  };
  std::vector<uint32_t> first_;
  std::vector<Slot> slots_;
  bool repeats_ = false;
};

// OpenMesh's own build, face by face: add_face refuses complex edges and vertices (and would assert on repeated
// corners, which are left out); such faces are left out of the walk (they still come back in the connectivity, only
// prediction ignores them).
void add_faces(const Connectivity& c, OpenMeshTriangles& mesh) {
  using Mesh = OpenMeshTriangles;
  const uint32_t points = uint32_t(c.point_vertex.size());
  // Room for every element first: add_face then never regrows the kernel's arrays (edges: about 1.5 per triangle,
  // each boundary edge adding a half).
  mesh.reserve(points, c.point_triangles.size() * 3 / 2 + points, c.point_triangles.size());
  for (uint32_t p = 0; p < points; ++p) mesh.add_vertex(Mesh::Point(0, 0, 0));
  for (const Triangle& t : c.point_triangles) {
    if (is_degenerate(t)) continue;
    mesh.add_face(Mesh::VertexHandle(int(t[0])), Mesh::VertexHandle(int(t[1])), Mesh::VertexHandle(int(t[2])));
  }
}

// The same half-edges filled in directly, for a mesh where every point's faces make one fan and no two faces share
// a directed edge (an oriented manifold: what Draco's edgebreaker decodes); for any other fill() says false, having
// left the mesh untouched, and add_faces builds it.
class ManifoldFill {
 public:
  ManifoldFill(const Connectivity& c, OpenMeshTriangles& mesh)
      : points_(uint32_t(c.point_vertex.size())),
        mesh_(mesh),
        faces_(proper_faces(c.point_triangles)),
        edges_(faces_, points_) {}

  bool fill() {
    if (!find_opposites()) return false;
    std::vector<uint32_t> first(points_, kNone), last(points_, kNone);  // per point: its fan's first and last corners
    if (!find_fans(first, last)) return false;
    fill_kernel(first, last);
    return true;
  }

 private:
  static std::vector<Triangle> proper_faces(const std::vector<Triangle>& triangles) {
    std::vector<Triangle> faces;
    faces.reserve(triangles.size());
    for (const Triangle& t : triangles)
      if (!is_degenerate(t)) faces.push_back(t);
    return faces;
  }

  uint32_t point_of(uint32_t corner) const { return faces_[corner / 3][corner % 3]; }

  // Per corner, the corner whose leaving edge is its own reversed (kNone: a boundary); false if a directed edge
  // repeats.
  bool find_opposites() {
    if (edges_.repeats()) return false;
    opposite_.resize(faces_.size() * 3);
    for (uint32_t c = 0; c < opposite_.size(); ++c) opposite_[c] = edges_.corner(point_of(next_corner(c)), point_of(c));
    return true;
  }
  // Around a point, the corner after c (across c's leaving edge) and the one before (across its entering edge).
  uint32_t after(uint32_t c) const { return opposite_[c] == kNone ? kNone : next_corner(opposite_[c]); }
  uint32_t before(uint32_t c) const { return opposite_[previous_corner(c)]; }

  // Each point's one fan, as its first and last corners: an open fan runs from the corner with none before it to the
  // one with none after; a closed one has no last (kNone) and starts at the corner of its highest face, the face
  // add_face closed it with, which leaves the point's circulations starting at that corner's leaving half-edge.
  // False if a point has two fans.
  bool find_fans(std::vector<uint32_t>& first, std::vector<uint32_t>& last) {
    std::vector<uint32_t> corners_at(points_, 0), highest(points_, kNone), open(points_, kNone);
    for (uint32_t c = 0; c < opposite_.size(); ++c) {
      const uint32_t p = point_of(c);
      ++corners_at[p];
      highest[p] = c;  // (corners in increasing order)
      if (before(c) == kNone) {
        if (open[p] != kNone) return false;  // two open fans
        open[p] = c;
      }
    }
    for (uint32_t p = 0; p < points_; ++p) {
      if (corners_at[p] == 0) continue;
      first[p] = open[p] != kNone ? open[p] : highest[p];
      uint32_t end = first[p], fan_size = 1;
      for (uint32_t x = after(end); x != kNone && x != first[p] && fan_size <= corners_at[p]; x = after(x)) {
        end = x;
        ++fan_size;
      }
      if (fan_size != corners_at[p]) return false;  // another fan at p
      if (open[p] != kNone) last[p] = end;
    }
    return true;
  }

  // Half-edges: an edge per face edge whose opposite no earlier face made, 2e its first direction, 2e + 1 the other;
  // then the faces' cycles, each boundary point's boundary half-edges linked and each point's first half-edge.
  void fill_kernel(const std::vector<uint32_t>& first, const std::vector<uint32_t>& last) {
    std::vector<uint32_t> halfedge_of(faces_.size() * 3, kNone), to, face, next;  // halfedge_of: per corner, leaving
    to.reserve(faces_.size() * 4);  // three per face and a few on boundaries (at most six)
    face.reserve(to.capacity());
    next.reserve(to.capacity());
    for (uint32_t f = 0; f < faces_.size(); ++f) {
      uint32_t h[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t c = 3 * f + uint32_t(k);
        if (halfedge_of[c] == kNone) {
          const uint32_t e = uint32_t(to.size() / 2);
          halfedge_of[c] = 2 * e;
          to.push_back(point_of(next_corner(c)));
          to.push_back(point_of(c));
          face.resize(to.size(), kNone);
          next.resize(to.size(), kNone);
          if (opposite_[c] != kNone) halfedge_of[opposite_[c]] = 2 * e + 1;
        }
        h[k] = halfedge_of[c];
        face[h[k]] = f;
      }
      for (int k = 0; k < 3; ++k) next[h[k]] = h[(k + 1) % 3];
    }
    std::vector<uint32_t> point_halfedge(points_, kNone);
    for (uint32_t p = 0; p < points_; ++p) {
      if (first[p] == kNone) continue;
      if (last[p] == kNone) {  // closed
        point_halfedge[p] = halfedge_of[first[p]];
        continue;
      }
      // The boundary half-edge into p (opposite the fan's last corner's leaving one) leads to the one out of p
      // (opposite its first corner's entering one), which is where OpenMesh starts a boundary point.
      const uint32_t out = halfedge_of[previous_corner(first[p])] ^ 1u;
      next[halfedge_of[last[p]] ^ 1u] = out;
      point_halfedge[p] = out;
    }

    using Mesh = OpenMeshTriangles;
    mesh_.resize(points_, to.size() / 2, faces_.size());
    for (uint32_t h = 0; h < to.size(); ++h) {
      const Mesh::HalfedgeHandle handle{int(h)};
      mesh_.set_vertex_handle(handle, Mesh::VertexHandle(int(to[h])));
      if (face[h] != kNone) mesh_.set_face_handle(handle, Mesh::FaceHandle(int(face[h])));
      mesh_.set_next_halfedge_handle(handle, Mesh::HalfedgeHandle(int(next[h])));
    }
    for (uint32_t p = 0; p < points_; ++p)
      if (point_halfedge[p] != kNone)
        mesh_.set_halfedge_handle(Mesh::VertexHandle(int(p)), Mesh::HalfedgeHandle(int(point_halfedge[p])));
    // add_face's choice: the face's last edge.
    for (uint32_t f = 0; f < faces_.size(); ++f)
      mesh_.set_halfedge_handle(Mesh::FaceHandle(int(f)), Mesh::HalfedgeHandle(int(halfedge_of[3 * f + 2])));
  }

  const uint32_t points_;
  OpenMeshTriangles& mesh_;
  const std::vector<Triangle> faces_;
  const DirectedEdges edges_;
  std::vector<uint32_t> opposite_;
};

}  // namespace

HalfEdgeMesh::HalfEdgeMesh(const Connectivity& c) : kernel_(std::make_unique<Kernel>()) {
  filled_directly_ = ManifoldFill(c, kernel_->mesh).fill();
  if (!filled_directly_) add_faces(c, kernel_->mesh);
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
