// OpenMesh's half-edges over Draco's points, built once per mesh: the mesh's own walk and each of its vertex clusters'
// (cluster_layout.hpp) go over it (traversal_plan.hpp).
//
// The kernel is filled through OpenMesh's own setters from the whole connectivity at once (each directed edge's faces
// found by bucketing the corners) rather than face by face with add_face, which searches and relinks around every
// corner: pjump's mesh builds in 5.4 ms instead of 14.6 (cobra_traversal_bench, half_edges/pjump). On an oriented
// manifold, as every mesh Draco's edgebreaker decodes is, the result is add_face's to the circulation order and
// its first half-edge (half_edge_mesh_test.cpp checks it on every shared animation), so the walks and the streams are
// the same. The rules, which docs/FORMAT.md (COEF step 1) states for any input:
// - faces are taken in triangle order, degenerate ones left out; a face is refused if an earlier taken face has one
//   of its directed edges (an edge a third face shares, or two faces of opposite orientations);
// - around each point its faces form fans; at a point with two fans or more, each closed fan loses its highest face
//   (points in increasing order, each seeing the drops made before it);
// - a point on a boundary starts its circulation at the boundary half-edge leaving its fan of lowest face, and its
//   fans follow one another in the order of their lowest faces; an interior point starts at the half-edge leaving it
//   in its highest face.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "coders/connectivity/connectivity.hpp"

namespace cobra {

class HalfEdgeMesh {
 public:
  explicit HalfEdgeMesh(const Connectivity& connectivity);  // O(P + T)
  ~HalfEdgeMesh();
  HalfEdgeMesh(HalfEdgeMesh&&) noexcept;
  HalfEdgeMesh& operator=(HalfEdgeMesh&&) noexcept;
  size_t bytes() const;  // what it holds in memory, for a decoder's resident_bytes()
  struct Kernel;         // OpenMesh's (half_edge_kernel.hpp)
  const Kernel& kernel() const { return *kernel_; }

 private:
  std::unique_ptr<Kernel> kernel_;
};

}  // namespace cobra
