// One glTF mesh primitive's vertex data, from its accessors or decoded from KHR_draco_mesh_compression: positions,
// skin influences, morph target displacements, texture coordinates, colour, normals, and its triangles (strips and
// fans unrolled).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "io/gltf/gltf_document.hpp"

namespace cobra::gltf {

struct PrimitiveData {
  uint32_t vertices = 0;
  std::vector<double> positions;                  // 3 per vertex
  std::vector<Triangle> triangles;                // over this primitive's vertices
  std::vector<std::vector<uint32_t>> joints;      // per influence set (JOINTS_n): 4 per vertex
  std::vector<std::vector<double>> weights;       // per influence set (WEIGHTS_n): 4 per vertex
  std::vector<std::vector<double>> targets;       // per morph target: POSITION displacements, 3 per vertex
  std::vector<std::vector<double>> texcoords;     // per set (TEXCOORD_n): 2 per vertex
  std::vector<double> colors;                     // COLOR_0 as RGBA, 4 per vertex, or empty
  std::vector<double> normals;                    // 3 per vertex, or empty
};

// `what` names the primitive in errors. Throws kBadInput for what cannot be coded (points or lines, a missing
// POSITION, indices out of range, Draco data that does not decode, morph targets on a Draco-compressed primitive).
PrimitiveData read_primitive(const Document& d, const tinygltf::Primitive& p, const std::string& what);

}  // namespace cobra::gltf
