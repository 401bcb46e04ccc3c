// Wavefront OBJ: v, vt and f lines (polygons fan-triangulated; v, v/vt, v//vn, v/vt/vn and negative indices
// accepted; normals are not read).
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

struct ObjMesh {
  std::vector<float> positions;  // V * 3
  std::vector<Triangle> triangles;
  std::vector<float> texcoords;                  // vt: u, v each
  std::vector<uint32_t> corner_texcoords;        // per triangle corner, into texcoords (kNone: the corner has none)
  static constexpr uint32_t kNone = UINT32_MAX;  // (empty when no face gives any)
  uint32_t vertex_count() const { return uint32_t(positions.size() / 3); }
};

// The texture coordinates as cobra keeps them: per vertex when each vertex has one (its corners agree), else per
// corner; corners without one get (0, 0).
VertexAttributes obj_attributes(const ObjMesh& mesh);

ObjMesh read_obj(const std::string& path);
// The same from a file's bytes; errors name `name` and the line.
ObjMesh parse_obj(const uint8_t* data, size_t size, const std::string& name);
// One frame's positions (V x 3 floats) and the triangles as an OBJ text, with the texture coordinates of `attributes`
// (set 0 per vertex, or per corner) when it has some.
std::vector<uint8_t> obj_bytes(const float* positions, uint32_t vertices, const std::vector<Triangle>& triangles,
                               const VertexAttributes* attributes = nullptr);

}  // namespace cobra
