#include "io/obj_file.hpp"

#include <algorithm>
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
  std::vector<long> polygon, polygon_texcoords;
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
    } else if (eol - p >= 3 && p[0] == 'v' && p[1] == 't' && is_space(p[2])) {
      const char* q = p + 3;
      for (int k = 0; k < 2; ++k) {
        char* next;
        float v = std::strtof(q, &next);
        if (next == q || next > eol) fail("a texture coordinate needs two values");
        mesh.texcoords.push_back(v);
        q = next;
      }
    } else if (eol - p >= 2 && p[0] == 'f' && is_space(p[1])) {
      polygon.clear();
      polygon_texcoords.clear();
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
        long texcoord = -1;  // v/vt, v/vt/vn: the texture coordinate; v//vn, v: none
        if (q < eol && *q == '/' && q + 1 < eol && q[1] != '/') {
          const long index_vt = std::strtol(q + 1, &next, 10);
          if (next == q + 1 || index_vt == 0) fail("a face's texture coordinate index is not a number from 1");
          // Positive indices are checked once every vt is read; negative ones count back from here.
          texcoord = index_vt > 0 ? index_vt - 1 : long(mesh.texcoords.size() / 2) + index_vt;
          if (texcoord < 0 || texcoord > long(UINT32_MAX) - 1) fail("texture coordinate " + std::to_string(index_vt) + " is out of range");
        }
        polygon_texcoords.push_back(texcoord);
        while (q < eol && !is_space(*q)) ++q;  // skip the rest (/vn)
      }
      if (polygon.size() < 3) fail("a face needs at least three vertices");
      for (size_t k = 1; k + 1 < polygon.size(); ++k) {
        mesh.triangles.push_back({uint32_t(polygon[0]), uint32_t(polygon[k]), uint32_t(polygon[k + 1])});
        for (size_t c : {size_t(0), k, k + 1})
          mesh.corner_texcoords.push_back(polygon_texcoords[c] < 0 ? ObjMesh::kNone : uint32_t(polygon_texcoords[c]));
      }
    }
    p = eol + 1;
  }
  // Without any vt line the vt indices of faces are ignored (as exporters that write v/n/n leave them).
  if (mesh.texcoords.empty() || std::all_of(mesh.corner_texcoords.begin(), mesh.corner_texcoords.end(),
                                            [](uint32_t c) { return c == ObjMesh::kNone; }))
    mesh.corner_texcoords.clear();
  for (size_t c = 0; c < mesh.corner_texcoords.size(); ++c)
    if (mesh.corner_texcoords[c] != ObjMesh::kNone && mesh.corner_texcoords[c] >= mesh.texcoords.size() / 2)
      throw Error(ErrorCode::kBadInput, path + ": triangle " + std::to_string(c / 3) + " uses texture coordinate " +
                                            std::to_string(mesh.corner_texcoords[c] + 1) + " but the file has " +
                                            std::to_string(mesh.texcoords.size() / 2));
  uint32_t v = mesh.vertex_count();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t i : mesh.triangles[t])
      if (i >= v)
        throw Error(ErrorCode::kBadInput, path + ": triangle " + std::to_string(t) + " uses vertex " +
                                              std::to_string(i + 1) + " but the file has " + std::to_string(v));
  return mesh;
}

VertexAttributes obj_attributes(const ObjMesh& mesh) {
  VertexAttributes a;
  if (mesh.corner_texcoords.empty()) return a;
  const uint32_t vertices = mesh.vertex_count();
  std::vector<uint32_t> of_vertex(vertices, ObjMesh::kNone);
  bool per_vertex = true;
  for (size_t c = 0; c < mesh.corner_texcoords.size() && per_vertex; ++c) {
    uint32_t& mine = of_vertex[mesh.triangles[c / 3][c % 3]];
    if (mine == ObjMesh::kNone) mine = mesh.corner_texcoords[c];
    per_vertex = mine == mesh.corner_texcoords[c] && mine != ObjMesh::kNone;
  }
  if (per_vertex) {
    std::vector<float> uv(size_t(vertices) * 2, 0.0f);
    for (uint32_t v = 0; v < vertices; ++v)
      if (of_vertex[v] != ObjMesh::kNone) std::copy_n(&mesh.texcoords[2 * size_t(of_vertex[v])], 2, &uv[2 * size_t(v)]);
    a.texcoords.push_back(std::move(uv));
    return a;
  }
  a.corner_texcoords = mesh.texcoords;
  const uint32_t none = uint32_t(a.corner_texcoords.size() / 2);
  bool used_none = false;
  for (uint32_t c : mesh.corner_texcoords) {
    a.corner_texcoord_indices.push_back(c == ObjMesh::kNone ? none : c);
    used_none = used_none || c == ObjMesh::kNone;
  }
  if (used_none) a.corner_texcoords.insert(a.corner_texcoords.end(), {0.0f, 0.0f});
  return a;
}

std::vector<uint8_t> obj_bytes(const float* positions, uint32_t vertices, const std::vector<Triangle>& triangles,
                               const VertexAttributes* attributes) {
  const bool per_vertex = attributes && !attributes->texcoords.empty();
  const bool per_corner = attributes && !per_vertex && !attributes->corner_texcoord_indices.empty();
  std::string text;
  text.reserve(size_t(vertices) * 36 + triangles.size() * 24);
  char line[128];
  for (uint32_t v = 0; v < vertices; ++v) {
    const float* p = positions + size_t(v) * 3;
    // %.9g round-trips every float32 exactly.
    int n = std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
    text.append(line, size_t(n));
  }
  const std::vector<float>* uv = per_vertex ? &attributes->texcoords[0] : per_corner ? &attributes->corner_texcoords : nullptr;
  for (size_t i = 0; uv && i + 1 < uv->size(); i += 2) {
    int n = std::snprintf(line, sizeof line, "vt %.9g %.9g\n", (*uv)[i], (*uv)[i + 1]);
    text.append(line, size_t(n));
  }
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& f = triangles[t];
    int n;
    if (per_vertex) {
      n = std::snprintf(line, sizeof line, "f %u/%u %u/%u %u/%u\n", f[0] + 1, f[0] + 1, f[1] + 1, f[1] + 1, f[2] + 1,
                        f[2] + 1);
    } else if (per_corner) {
      const uint32_t* c = &attributes->corner_texcoord_indices[3 * t];
      n = std::snprintf(line, sizeof line, "f %u/%u %u/%u %u/%u\n", f[0] + 1, c[0] + 1, f[1] + 1, c[1] + 1, f[2] + 1,
                        c[2] + 1);
    } else {
      n = std::snprintf(line, sizeof line, "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    text.append(line, size_t(n));
  }
  return std::vector<uint8_t>(text.begin(), text.end());
}

}  // namespace cobra
