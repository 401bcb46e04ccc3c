// What HalfEdgeMesh holds: an OpenMesh triangle mesh (its kernel's connectivity only; no positions are used). For the
// files that build it or walk it.
#pragma once

// GCC 12 reports a false -Wmaybe-uninitialized inside OpenMesh's property containers instantiated here.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning and would warn about the pragma
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Core/Mesh/PolyConnectivity.hh>
#include <OpenMesh/Core/Mesh/TriConnectivity.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "coders/coefficients/half_edge_mesh.hpp"

namespace cobra {

using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;

struct HalfEdgeMesh::Kernel {
  OpenMeshTriangles mesh;
};

}  // namespace cobra
