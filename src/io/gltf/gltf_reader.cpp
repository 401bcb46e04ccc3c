// Baking a glTF file into an Animation: the chosen mesh nodes' primitives, one after the other, evaluated in world
// space at every sampling time of every chosen animation (each becomes a clip).
#include <cmath>
#include <map>
#include <set>

#include "cobra/error.hpp"
#include "cobra/gltf.hpp"
#include "io/gltf/gltf_animation.hpp"
#include "io/gltf/gltf_document.hpp"
#include "io/gltf/gltf_primitive.hpp"
#include "io/gltf/gltf_reader.hpp"
#include "io/gltf/gltf_scene.hpp"

namespace cobra {
namespace {

using gltf::Document;

[[noreturn]] void bad(const Document& d, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, d.path + ": " + problem);
}

// One primitive of one mesh node, as baked.
struct Placed {
  int node = -1;
  int skin = -1;  // the node's skin, when the primitive has joints
  uint32_t first_vertex = 0;
  gltf::PrimitiveData data;
};

std::string node_name(const tinygltf::Model& m, int node) {
  const std::string& name = m.nodes[size_t(node)].name;
  return name.empty() ? "node " + std::to_string(node) : name;
}

// Extensions a file may require: those the baking reads, and those of materials and images, which travel verbatim.
// Anything else changes what the geometry is (meshopt-compressed buffers, GPU instancing): refused, not guessed.
void check_extensions(const Document& d) {
  auto supported = [](const std::string& e) {
    return e == "KHR_mesh_quantization" || e == "KHR_draco_mesh_compression" || e == "KHR_texture_transform" ||
           e == "KHR_texture_basisu" || e == "EXT_texture_webp" || e == "EXT_texture_avif" || e == "KHR_lights_punctual" ||
           e.rfind("KHR_materials_", 0) == 0;
  };
  for (const std::string& e : d.model.extensionsRequired)
    if (!supported(e)) bad(d, "requires the extension " + e + ", which cobra cannot bake");
  for (size_t i = 0; i < d.model.nodes.size(); ++i)
    if (d.model.nodes[i].extensions.count("EXT_mesh_gpu_instancing"))
      bad(d, "node " + std::to_string(i) + " uses EXT_mesh_gpu_instancing, which cobra cannot bake");
}

std::vector<int> chosen_animations(const Document& d, const std::vector<std::string>& asked) {
  const auto& animations = d.model.animations;
  if (animations.empty()) bad(d, "has no animation to bake (cobra codes animated meshes)");
  std::vector<int> out;
  if (asked.empty()) {
    for (size_t i = 0; i < animations.size(); ++i) out.push_back(int(i));
    return out;
  }
  for (const std::string& a : asked) {
    int found = -1;
    for (size_t i = 0; i < animations.size() && found < 0; ++i)
      if (animations[i].name == a) found = int(i);
    if (found < 0 && !a.empty() && a.find_first_not_of("0123456789") == std::string::npos && a.size() < 9 &&
        std::stoul(a) < animations.size())
      found = int(std::stoul(a));
    if (found < 0) {
      std::string names;
      for (size_t i = 0; i < animations.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + (animations[i].name.empty() ? "" : " '" + animations[i].name + "'");
      bad(d, "has no animation '" + a + "' (it has " + names + ")");
    }
    out.push_back(found);
  }
  return out;
}

std::vector<int> chosen_mesh_nodes(const Document& d, const gltf::Scene& scene, const std::vector<std::string>& asked) {
  if (scene.mesh_nodes().empty()) bad(d, "has no mesh in its scene");
  if (asked.empty()) return scene.mesh_nodes();
  std::vector<int> out;
  std::set<std::string> found;
  for (int n : scene.mesh_nodes())
    if (std::find(asked.begin(), asked.end(), d.model.nodes[size_t(n)].name) != asked.end()) {
      out.push_back(n);
      found.insert(d.model.nodes[size_t(n)].name);
    }
  for (const std::string& a : asked)
    if (!found.count(a)) {
      std::string names;
      for (int n : scene.mesh_nodes()) names += (names.empty() ? "'" : ", '") + node_name(d.model, n) + "'";
      bad(d, "has no mesh node '" + a + "' in its scene (its mesh nodes: " + names + ")");
    }
  return out;
}

// The materials, textures, samplers and images, verbatim but for the images' bytes (kept by name and type).
std::string materials_json(const Document& d) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* key : {"materials", "textures", "samplers"})
    if (d.json.contains(key)) out[key] = d.json[key];
  if (d.json.contains("images") && d.json["images"].is_array()) {
    nlohmann::json images = nlohmann::json::array();
    for (const nlohmann::json& image : d.json["images"]) {
      nlohmann::json kept = image;
      kept.erase("bufferView");  // the bytes stay in the source file (cobra_dec --images-from copies them)
      images.push_back(std::move(kept));
    }
    out["images"] = std::move(images);
  }
  return out.empty() ? std::string() : out.dump();
}

// Positions of one primitive in world space: morphed, then skinned (joint matrices) or moved by its node's world
// matrix.
void place(const Placed& p, const gltf::NodePose& pose, const std::vector<Eigen::Matrix4d>& world,
           const std::vector<Eigen::Matrix4d>* joints, float* out) {
  const gltf::PrimitiveData& data = p.data;
  const Eigen::Matrix4d& node_world = world[size_t(p.node)];
  for (uint32_t v = 0; v < data.vertices; ++v) {
    Eigen::Vector4d x(data.positions[3 * v], data.positions[3 * v + 1], data.positions[3 * v + 2], 1.0);
    for (size_t t = 0; t < data.targets.size(); ++t)
      for (int k = 0; k < 3; ++k) x[k] += pose.weights[t] * data.targets[t][3 * v + size_t(k)];
    Eigen::Vector4d y = Eigen::Vector4d::Zero();
    if (joints) {
      for (size_t set = 0; set < data.joints.size(); ++set)
        for (int c = 0; c < 4; ++c) {
          const double w = data.weights[set][4 * v + size_t(c)];
          if (w != 0) y += w * ((*joints)[data.joints[set][4 * v + size_t(c)]] * x);
        }
    } else {
      y = node_world * x;
    }
    for (int k = 0; k < 3; ++k) out[3 * size_t(v) + size_t(k)] = float(y[k]);
  }
}

}  // namespace

bool is_gltf_file(const std::string& path) { return gltf::looks_like_gltf(path); }

Animation read_gltf(const std::string& path, const GltfReadOptions& options) {
  return gltf::bake(gltf::load_document(path), options);
}

Animation gltf::bake(const Document& d, const GltfReadOptions& options) {
  if (!(options.frame_rate > 0) || !std::isfinite(options.frame_rate))
    throw Error(ErrorCode::kInvalidArgument, "the glTF sampling rate must be a positive number");
  check_extensions(d);
  const gltf::Scene scene(d);
  const std::vector<int> animations = chosen_animations(d, options.animations);
  const std::vector<int> nodes = chosen_mesh_nodes(d, scene, options.mesh_nodes);
  const tinygltf::Model& m = d.model;

  Animation a;
  std::vector<Placed> placed;
  size_t texcoord_sets = 0;
  bool colors = false, normals = false;
  for (int node : nodes) {
    const tinygltf::Node& n = m.nodes[size_t(node)];
    if (size_t(n.mesh) >= m.meshes.size()) bad(d, node_name(m, node) + " names mesh " + std::to_string(n.mesh) + ", which does not exist");
    const tinygltf::Mesh& mesh = m.meshes[size_t(n.mesh)];
    for (size_t k = 0; k < mesh.primitives.size(); ++k) {
      const std::string name = node_name(m, node) + (mesh.primitives.size() > 1 ? "/" + std::to_string(k) : "");
      Placed p;
      p.node = node;
      p.first_vertex = a.vertices;
      p.data = gltf::read_primitive(d, mesh.primitives[k], "primitive " + std::to_string(k) + " of mesh node '" + name + "'");
      if (p.data.targets.size() != mesh.primitives.front().targets.size())
        bad(d, "the primitives of mesh node '" + name + "' have different numbers of morph targets");
      if (!p.data.joints.empty()) {
        if (n.skin < 0 || size_t(n.skin) >= m.skins.size()) bad(d, "mesh node '" + name + "' has joints but no skin");
        p.skin = n.skin;
        for (const std::vector<uint32_t>& set : p.data.joints)
          for (uint32_t j : set)
            if (j >= m.skins[size_t(n.skin)].joints.size()) bad(d, "mesh node '" + name + "' uses joint " + std::to_string(j) + " of its skin's " + std::to_string(m.skins[size_t(n.skin)].joints.size()));
      }
      if (uint64_t(a.vertices) + p.data.vertices > (uint64_t(1) << 31)) bad(d, "has too many vertices");
      MeshPart part;
      part.name = name;
      part.first_vertex = a.vertices;
      part.vertices = p.data.vertices;
      part.material = mesh.primitives[k].material;
      for (size_t s = 0; s < p.data.texcoords.size() && s < 30; ++s) part.attributes |= 1u << s;
      if (!p.data.colors.empty()) part.attributes |= MeshPart::kHasColors;
      if (!p.data.normals.empty()) part.attributes |= MeshPart::kHasNormals;
      texcoord_sets = std::max(texcoord_sets, std::min<size_t>(p.data.texcoords.size(), 30));
      colors = colors || !p.data.colors.empty();
      normals = normals || !p.data.normals.empty();
      for (const Triangle& t : p.data.triangles)
        a.triangles.push_back({t[0] + a.vertices, t[1] + a.vertices, t[2] + a.vertices});
      a.vertices += p.data.vertices;
      a.parts.push_back(std::move(part));
      placed.push_back(std::move(p));
    }
  }
  if (a.triangles.empty()) bad(d, "has no triangles in the mesh nodes taken");

  // Static attributes, zero where a part has none. Normals of rigid nodes turn with the node's rest world matrix.
  const std::vector<gltf::NodePose> rest = scene.rest_pose();
  const std::vector<Eigen::Matrix4d> rest_world = scene.world(rest);
  a.attributes.texcoords.assign(texcoord_sets, std::vector<float>(size_t(a.vertices) * 2, 0.0f));
  if (colors) a.attributes.colors.assign(size_t(a.vertices) * 4, 0.0f);
  if (normals) a.attributes.normals.assign(size_t(a.vertices) * 3, 0.0f);
  for (const Placed& p : placed) {
    const size_t v0 = p.first_vertex;
    for (size_t s = 0; s < std::min(texcoord_sets, p.data.texcoords.size()); ++s)
      for (size_t i = 0; i < p.data.texcoords[s].size(); ++i) a.attributes.texcoords[s][2 * v0 + i] = float(p.data.texcoords[s][i]);
    for (size_t i = 0; i < p.data.colors.size(); ++i) a.attributes.colors[4 * v0 + i] = float(p.data.colors[i]);
    if (!p.data.normals.empty()) {
      const Eigen::Matrix3d turn = p.skin >= 0 ? Eigen::Matrix3d::Identity()
                                               : Eigen::Matrix3d(rest_world[size_t(p.node)].topLeftCorner<3, 3>().inverse().transpose());
      for (uint32_t v = 0; v < p.data.vertices; ++v) {
        Eigen::Vector3d n = turn * Eigen::Vector3d(p.data.normals[3 * v], p.data.normals[3 * v + 1], p.data.normals[3 * v + 2]);
        if (n.norm() > 0) n.normalize();
        for (int k = 0; k < 3; ++k) a.attributes.normals[3 * (v0 + v) + size_t(k)] = float(n[k]);
      }
    }
  }
  a.materials = materials_json(d);

  // The frames: each animation from the rest pose, sampled at t0 + k / rate while t <= t1.
  std::vector<gltf::AnimationClip> clips;
  std::set<std::string> names;
  for (int index : animations) {
    gltf::AnimationClip clip = gltf::read_animation(d, index);
    for (int copy = 2; !names.insert(clip.name).second; ++copy) clip.name += " (" + std::to_string(copy) + ")";
    // (a thousandth of a frame of slack: times stored as float32 land a hair before k / rate)
    const double span = std::floor((clip.end - clip.start) * options.frame_rate + 1e-3);
    if (!(span < double(1u << 20))) bad(d, "'" + clip.name + "' lasts more than 2^20 frames at this rate");
    const uint64_t count = uint64_t(span) + 1;
    if (a.frames + count > (1u << 20)) bad(d, "its animations last more than 2^20 frames at this rate");
    a.clips.push_back({clip.name, a.frames, uint32_t(count), float(options.frame_rate)});
    a.frames += uint32_t(count);
    clips.push_back(std::move(clip));
  }
  a.sample_rate = 1.0f;
  if (uint64_t(a.frames) * a.vertices * 3 > options.max_values)
    bad(d, "baking gives " + std::to_string(a.frames) + " frames of " + std::to_string(a.vertices) +
               " vertices, more than GltfReadOptions::max_values floats");
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  for (size_t c = 0; c < clips.size(); ++c)
    for (uint32_t k = 0; k < a.clips[c].frames; ++k) {
      std::vector<gltf::NodePose> pose = rest;
      scene.animate(clips[c], clips[c].start + double(k) / options.frame_rate, pose);
      const std::vector<Eigen::Matrix4d> world = scene.world(pose);
      std::map<int, std::vector<Eigen::Matrix4d>> joints;  // per skin
      float* frame = a.vertex(a.clips[c].first_frame + k, 0);
      for (const Placed& p : placed) {
        const std::vector<Eigen::Matrix4d>* j = nullptr;
        if (p.skin >= 0) {
          auto it = joints.find(p.skin);
          if (it == joints.end()) it = joints.emplace(p.skin, scene.joint_matrices(p.skin, world)).first;
          j = &it->second;
        }
        place(p, pose[size_t(p.node)], world, j, frame + 3 * size_t(p.first_vertex));
      }
    }
  for (float x : a.positions)
    if (!std::isfinite(x)) bad(d, "baking gives non-finite positions (degenerate transforms?)");
  return a;
}

}  // namespace cobra
