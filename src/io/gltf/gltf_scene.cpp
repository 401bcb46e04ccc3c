#include "io/gltf/gltf_scene.hpp"

#include "cobra/error.hpp"
#include "io/gltf/gltf_accessor.hpp"

namespace cobra::gltf {
namespace {

[[noreturn]] void bad(const Document& d, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, d.path + ": " + problem);
}

Eigen::Matrix4d local_matrix(const NodePose& p) {
  if (p.has_matrix) return p.matrix;
  Eigen::Affine3d a = Eigen::Translation3d(p.translation) * p.rotation * Eigen::Scaling(p.scale);
  return a.matrix();
}

}  // namespace

Scene::Scene(const Document& d) : d_(d), parent_(d.model.nodes.size(), -1) {
  const auto& m = d.model;
  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const size_t scene = m.defaultScene >= 0 && size_t(m.defaultScene) < m.scenes.size() ? size_t(m.defaultScene) : 0;
    roots = m.scenes[scene].nodes;
  } else {  // no scene: every node that is nobody's child
    std::vector<uint8_t> child(m.nodes.size(), 0);
    for (const tinygltf::Node& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = 1;
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (!child[i]) roots.push_back(int(i));
  }
  std::vector<uint8_t> seen(m.nodes.size(), 0);
  std::vector<std::pair<int, int>> stack;  // node, parent (depth first, children in order)
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, -1});
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    if (node < 0 || size_t(node) >= m.nodes.size()) bad(d, "the scene names node " + std::to_string(node) + ", which does not exist");
    if (seen[size_t(node)]) bad(d, "node " + std::to_string(node) + " appears twice in the hierarchy (a cycle?)");
    seen[size_t(node)] = 1;
    parent_[size_t(node)] = parent;
    order_.push_back(node);
    if (m.nodes[size_t(node)].mesh >= 0) mesh_nodes_.push_back(node);
    const std::vector<int>& children = m.nodes[size_t(node)].children;
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back({*c, node});
  }
  for (size_t s = 0; s < m.skins.size(); ++s) {
    const tinygltf::Skin& skin = m.skins[s];
    std::vector<Eigen::Matrix4d> ibm(skin.joints.size(), Eigen::Matrix4d::Identity());
    if (skin.inverseBindMatrices >= 0) {
      const AccessorValues v = read_accessor(d, skin.inverseBindMatrices, {16}, "skin " + std::to_string(s) + " inverse bind matrices");
      if (v.count < skin.joints.size()) bad(d, "skin " + std::to_string(s) + " has fewer inverse bind matrices than joints");
      for (size_t j = 0; j < skin.joints.size(); ++j) ibm[j] = Eigen::Map<const Eigen::Matrix4d>(v.values.data() + 16 * j);
    }
    for (int joint : skin.joints)
      if (joint < 0 || size_t(joint) >= m.nodes.size()) bad(d, "skin " + std::to_string(s) + " names a joint that does not exist");
    inverse_bind_.push_back(std::move(ibm));
  }
}

std::vector<NodePose> Scene::rest_pose() const {
  const auto& m = d_.model;
  std::vector<NodePose> pose(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    NodePose& p = pose[i];
    if (n.matrix.size() == 16) {
      p.has_matrix = true;
      p.matrix = Eigen::Map<const Eigen::Matrix4d>(n.matrix.data());
    }
    if (n.translation.size() == 3) p.translation = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.scale.size() == 3) p.scale = {n.scale[0], n.scale[1], n.scale[2]};
    if (n.rotation.size() == 4) p.rotation = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized();
    if (n.mesh >= 0 && size_t(n.mesh) < m.meshes.size()) {
      const tinygltf::Mesh& mesh = m.meshes[size_t(n.mesh)];
      const size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives.front().targets.size();
      p.weights = !n.weights.empty() ? n.weights : !mesh.weights.empty() ? mesh.weights : std::vector<double>(targets, 0.0);
      if (p.weights.size() != targets)
        bad(d_, "node " + std::to_string(i) + " has " + std::to_string(p.weights.size()) + " morph weights for " +
                    std::to_string(targets) + " targets");
    }
  }
  return pose;
}

void Scene::animate(const AnimationClip& clip, double time, std::vector<NodePose>& pose) const {
  for (const Channel& c : clip.channels) {
    NodePose& p = pose[size_t(c.node)];
    if (p.has_matrix && c.path != ChannelPath::kWeights)
      bad(d_, "'" + clip.name + "' animates node " + std::to_string(c.node) + ", which has a matrix (not allowed)");
    const std::vector<double> v = sample(c.sampler, time, c.path == ChannelPath::kRotation);
    switch (c.path) {
      case ChannelPath::kTranslation: p.translation = {v[0], v[1], v[2]}; break;
      case ChannelPath::kScale: p.scale = {v[0], v[1], v[2]}; break;
      case ChannelPath::kRotation: p.rotation = Eigen::Quaterniond(v[3], v[0], v[1], v[2]); break;
      case ChannelPath::kWeights:
        if (v.size() != p.weights.size())
          bad(d_, "'" + clip.name + "' animates " + std::to_string(v.size()) + " morph weights of node " +
                      std::to_string(c.node) + ", whose mesh has " + std::to_string(p.weights.size()) + " targets");
        p.weights = v;
        break;
    }
  }
}

std::vector<Eigen::Matrix4d> Scene::world(const std::vector<NodePose>& pose) const {
  std::vector<Eigen::Matrix4d> w(pose.size(), Eigen::Matrix4d::Identity());
  for (int node : order_) {  // parents come before their children
    const Eigen::Matrix4d local = local_matrix(pose[size_t(node)]);
    const int parent = parent_[size_t(node)];
    w[size_t(node)] = parent < 0 ? local : Eigen::Matrix4d(w[size_t(parent)] * local);
  }
  return w;
}

std::vector<Eigen::Matrix4d> Scene::joint_matrices(int skin, const std::vector<Eigen::Matrix4d>& world) const {
  const tinygltf::Skin& s = d_.model.skins.at(size_t(skin));
  std::vector<Eigen::Matrix4d> j(s.joints.size());
  for (size_t i = 0; i < s.joints.size(); ++i) j[i] = world[size_t(s.joints[i])] * inverse_bind_[size_t(skin)][i];
  return j;
}

}  // namespace cobra::gltf
