// The shared connectivity as both encoder and decoder see it after decoding the connectivity section.
//
// Draco's edgebreaker renumbers vertices ("points"), drops unreferenced vertices and degenerate triangles, and splits
// non-manifold vertices into several points. The section therefore also carries point -> input vertex and the
// degenerate triangles, so every input vertex and triangle comes back. Unreferenced vertices need no bits: they are
// the input vertices no point maps to.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

struct Connectivity {
  uint32_t vertices = 0;
  std::vector<Triangle> point_triangles;  // over points, in Draco's order: what the traversal walks
  std::vector<uint32_t> point_vertex;     // input vertex of each point
  std::vector<Triangle> triangles;        // over input vertices, in output order (Draco's, then degenerate ones)
  std::vector<uint32_t> unreferenced;     // input vertices that no triangle uses, ascending
};

// A triangle with a repeated corner: Draco drops them, OpenMesh refuses them, predictions skip them.
inline bool is_degenerate(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

// How the section stores the mesh.
enum class ConnectivityMethod : uint8_t {
  kEdgebreaker = 0,  // Draco edgebreaker (valence) + coded point -> vertex map
  kIndexed = 1,      // plain delta-coded triangle indices: the fallback if Draco does not reproduce the mesh
};

// Picks edgebreaker and verifies that decoding it yields exactly the input triangles; falls back to kIndexed.
Connectivity encode_connectivity(uint32_t vertices, const std::vector<Triangle>& triangles, ByteWriter& out,
                                 ConnectivityMethod* used = nullptr);
Connectivity decode_connectivity(ByteReader& in, uint32_t vertices, uint64_t triangles);

}  // namespace cobra
