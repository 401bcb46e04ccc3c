// Wavefront OBJ: v and f lines (polygons fan-triangulated; v, v/vt, v//vn, v/vt/vn and negative indices accepted).
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

struct ObjMesh {
  std::vector<float> positions;  // V * 3
  std::vector<Triangle> triangles;
  uint32_t vertex_count() const { return uint32_t(positions.size() / 3); }
};

ObjMesh read_obj(const std::string& path);
// The same from a file's bytes; errors name `name` and the line.
ObjMesh parse_obj(const uint8_t* data, size_t size, const std::string& name);
// One frame's positions (V x 3 floats) and the triangles as an OBJ text.
std::vector<uint8_t> obj_bytes(const float* positions, uint32_t vertices, const std::vector<Triangle>& triangles);

}  // namespace cobra
