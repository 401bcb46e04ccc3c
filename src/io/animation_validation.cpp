#include <algorithm>
#include <cmath>
#include <string>

#include "cobra/animation.hpp"
#include "cobra/error.hpp"
#include "codec/clip_table.hpp"
#include "codec/mesh_parts.hpp"
#include "io/animation_validation.hpp"

namespace cobra {

std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles) {
  for (Triangle& t : triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

namespace {
[[noreturn]] void fail(const std::string& problem) { throw Error(ErrorCode::kInvalidArgument, problem); }
}  // namespace

void validate_layout(uint32_t frames, uint32_t vertices, const std::vector<Triangle>& triangles) {
  if (frames == 0) fail("the animation has no frames");
  if (vertices == 0) fail("the animation has no vertices");
  for (size_t t = 0; t < triangles.size(); ++t)
    for (uint32_t i : triangles[t])
      if (i >= vertices)
        fail("triangle " + std::to_string(t) + " uses vertex " + std::to_string(i) + ", beyond the " +
             std::to_string(vertices) + " vertices");
}

void validate_positions(const float* positions, uint32_t first_frame, uint32_t frames, uint32_t vertices) {
  const size_t values = size_t(frames) * vertices * 3;
  for (size_t i = 0; i < values; ++i)
    if (!std::isfinite(positions[i]))
      fail("vertex " + std::to_string((i / 3) % vertices) + " of frame " +
           std::to_string(first_frame + i / 3 / vertices) + " has a non-finite coordinate");
}

void validate_clips(const std::vector<Clip>& clips, uint32_t frames) {
  if (const std::string problem = clip_table_problem(clips, frames); !problem.empty()) fail(problem);
}

namespace {

void check_values(const std::vector<float>& values, size_t expected, const std::string& what) {
  if (values.size() != expected)
    fail(what + " hold " + std::to_string(values.size()) + " values, expected " + std::to_string(expected));
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) fail(what + " value " + std::to_string(i) + " is not finite");
}

}  // namespace

void validate_static_data(const Animation& mesh, uint32_t vertices) {
  const VertexAttributes& a = mesh.attributes;
  for (size_t s = 0; s < a.texcoords.size(); ++s)
    check_values(a.texcoords[s], size_t(vertices) * 2, "texture coordinates " + std::to_string(s));
  if (a.texcoords.size() > 30) fail("more than 30 sets of texture coordinates");
  if (!a.colors.empty()) check_values(a.colors, size_t(vertices) * 4, "colours");
  if (!a.normals.empty()) check_values(a.normals, size_t(vertices) * 3, "normals");
  if (!a.corner_texcoord_indices.empty() || !a.corner_texcoords.empty()) {
    check_values(a.corner_texcoords, a.corner_texcoords.size() / 2 * 2, "corner texture coordinates");
    if (a.corner_texcoord_indices.size() != mesh.triangles.size() * 3)
      fail("corner texture coordinate indices: " + std::to_string(a.corner_texcoord_indices.size()) + " for " +
           std::to_string(mesh.triangles.size()) + " triangles");
    for (uint32_t i : a.corner_texcoord_indices)
      if (i >= a.corner_texcoords.size() / 2) fail("a corner texture coordinate index is out of range");
  }
  if (const std::string problem = mesh_parts_problem(mesh.parts, vertices); !problem.empty()) fail(problem);
}

void validate_position_count(const Animation& a) {
  if (a.frames && a.vertices && a.positions.size() != size_t(a.frames) * a.vertices * 3)
    fail("positions hold " + std::to_string(a.positions.size()) + " values, expected F*V*3 = " +
         std::to_string(size_t(a.frames) * a.vertices * 3));
}

void validate(const Animation& a) {
  validate_position_count(a);
  validate_layout(a.frames, a.vertices, a.triangles);
  validate_clips(a.clips, a.frames);
  validate_static_data(a, a.vertices);
  validate_positions(a.positions.data(), 0, a.frames, a.vertices);
}

}  // namespace cobra
