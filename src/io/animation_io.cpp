// Format dispatch for read_animation / write_animation.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "cobra/io.hpp"
#include "io/obj_file.hpp"
#include "io/obj_sequence.hpp"
#include "io/point_cache.hpp"

namespace cobra {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void require_mesh(const std::string& cache_path, const std::string& mesh_path) {
  if (mesh_path.empty())
    throw Error(ErrorCode::kInvalidArgument,
                cache_path + ": a point cache holds no triangles: give the mesh (--mesh FILE.obj)");
}

}  // namespace

AnimationFormat format_from_path(const std::string& path) {
  std::string ext = lower_extension(path);
  if (ext == ".pc2") return AnimationFormat::kPc2;
  if (ext == ".mdd") return AnimationFormat::kMdd;
  if (is_printf_pattern(path) || std::filesystem::is_directory(path)) return AnimationFormat::kObjSequence;
  throw Error(ErrorCode::kInvalidArgument,
              path + ": unknown animation format (expected .pc2, .mdd, a directory of .obj, or a pattern like f_%04d.obj)");
}

Animation read_animation(const std::string& path, const std::string& mesh_path) {
  AnimationFormat format = format_from_path(path);
  if (format == AnimationFormat::kObjSequence) {
    Animation a = read_obj_sequence(path);
    validate(a);
    return a;
  }
  require_mesh(path, mesh_path);  // before reading what may be a large file
  Animation a;
  std::vector<uint8_t> bytes = read_file_bytes(path);
  if (format == AnimationFormat::kPc2)
    parse_pc2(bytes.data(), bytes.size(), path, a);
  else
    parse_mdd(bytes.data(), bytes.size(), path, a);
  Animation mesh = point_cache_mesh(path, mesh_path, a.vertices);
  a.triangles = std::move(mesh.triangles);
  a.attributes = std::move(mesh.attributes);
  validate(a);
  return a;
}

Animation point_cache_mesh(const std::string& cache_path, const std::string& mesh_path, uint32_t vertices) {
  require_mesh(cache_path, mesh_path);
  ObjMesh obj = read_obj(mesh_path);
  if (obj.vertex_count() != vertices)
    throw Error(ErrorCode::kBadInput, mesh_path + ": has " + std::to_string(obj.vertex_count()) + " vertices but " +
                                          cache_path + " has " + std::to_string(vertices));
  Animation mesh;
  mesh.attributes = obj_attributes(obj);
  mesh.triangles = std::move(obj.triangles);
  return mesh;
}

std::vector<Triangle> point_cache_triangles(const std::string& cache_path, const std::string& mesh_path,
                                            uint32_t vertices) {
  return point_cache_mesh(cache_path, mesh_path, vertices).triangles;
}

}  // namespace cobra
