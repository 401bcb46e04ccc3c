// OpenMesh's half-edges over Draco's points, built once per mesh: the mesh's own walk and each of its vertex clusters'
// (cluster_layout.hpp) go over it (traversal_plan.hpp). Faces OpenMesh's add_face refuses (complex edges and
// vertices) are left out.
//
// A mesh where every point's faces make one fan and no two faces share a directed edge (an oriented manifold, as
// every mesh Draco's edgebreaker decodes is) is filled in directly from the whole connectivity, through the kernel's
// own setters: pjump's mesh builds in 3.7-4.8 ms where add_face, which searches and relinks around every corner,
// takes 16.6-18.4 (cobra_traversal_bench, half_edges/pjump). The result is add_face's down to the circulation order
// and each point's first half-edge (half_edge_mesh_test.cpp), so the walks are the same. Any other mesh is built by
// add_face.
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
  bool filled_directly() const { return filled_directly_; }  // false: built face by face by add_face
  struct Kernel;  // OpenMesh's (half_edge_kernel.hpp)
  const Kernel& kernel() const { return *kernel_; }

 private:
  std::unique_ptr<Kernel> kernel_;
  bool filled_directly_ = false;
};

}  // namespace cobra
