#include "io/obj_file.hpp"

#include <cstdlib>
#include <cstring>

#include "cobra/error.hpp"
#include "cobra/io.hpp"

namespace cobra {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

ObjMesh read_obj(const std::string& path) {
  std::vector<uint8_t> bytes = read_file_bytes(path);
  return parse_obj(bytes.data(), bytes.size(), path);
}

ObjMesh parse_obj(const uint8_t* data, size_t size, const std::string& path) {
  std::vector<uint8_t> bytes(data, data + size);
  bytes.push_back('\n');
  bytes.push_back('\0');  // strtof/strtol stop at the terminator
  ObjMesh mesh;
  const char* p = reinterpret_cast<const char*>(bytes.data());
  const char* end = p + bytes.size() - 1;
  size_t line_number = 0;
  std::vector<long> polygon;
  auto fail = [&](const std::string& problem) {
    throw Error(ErrorCode::kBadInput, path + ":" + std::to_string(line_number) + ": " + problem);
  };
  while (p < end) {
    ++line_number;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
    while (p < eol && is_space(*p)) ++p;
    if (eol - p >= 2 && p[0] == 'v' && is_space(p[1])) {
      const char* q = p + 2;
      for (int k = 0; k < 3; ++k) {
        char* next;
        float v = std::strtof(q, &next);
        if (next == q || next > eol) fail("a vertex needs three coordinates");
        mesh.positions.push_back(v);
        q = next;
      }
    } else if (eol - p >= 2 && p[0] == 'f' && is_space(p[1])) {
      polygon.clear();
      const char* q = p + 2;
      while (true) {
        while (q < eol && is_space(*q)) ++q;
        if (q >= eol) break;
        char* next;
        long index = std::strtol(q, &next, 10);
        if (next == q) fail("a face index is not a number");
        if (index == 0) fail("face index 0 (OBJ indices start at 1)");
        long vertices_so_far = long(mesh.positions.size() / 3);
        long zero_based = index > 0 ? index - 1 : vertices_so_far + index;
        if (zero_based < 0) fail("face index " + std::to_string(index) + " before the first vertex");
        if (zero_based > long(UINT32_MAX) - 1) fail("face index " + std::to_string(index) + " is too large");
        polygon.push_back(zero_based);
        q = next;
        while (q < eol && !is_space(*q)) ++q;  // skip /vt/vn
      }
      if (polygon.size() < 3) fail("a face needs at least three vertices");
      for (size_t k = 1; k + 1 < polygon.size(); ++k)
        mesh.triangles.push_back({uint32_t(polygon[0]), uint32_t(polygon[k]), uint32_t(polygon[k + 1])});
    }
    p = eol + 1;
  }
  uint32_t v = mesh.vertex_count();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t i : mesh.triangles[t])
      if (i >= v)
        throw Error(ErrorCode::kBadInput, path + ": triangle " + std::to_string(t) + " uses vertex " +
                                              std::to_string(i + 1) + " but the file has " + std::to_string(v));
  return mesh;
}

std::vector<uint8_t> obj_bytes(const float* positions, uint32_t vertices, const std::vector<Triangle>& triangles) {
  std::string text;
  text.reserve(size_t(vertices) * 36 + triangles.size() * 24);
  char line[96];
  for (uint32_t v = 0; v < vertices; ++v) {
    const float* p = positions + size_t(v) * 3;
    // %.9g round-trips every float32 exactly.
    int n = std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
    text.append(line, size_t(n));
  }
  for (const Triangle& t : triangles) {
    int n = std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    text.append(line, size_t(n));
  }
  return std::vector<uint8_t>(text.begin(), text.end());
}

}  // namespace cobra
