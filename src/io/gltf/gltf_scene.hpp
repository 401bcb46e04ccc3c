// A glTF scene's node hierarchy posed by an animation: each node's local transform (its matrix, or translation,
// rotation and scale, animated ones replaced), morph weights, world matrices from the roots down, and the joint
// matrices of skins (joint world matrix x inverse bind matrix).
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "io/gltf/gltf_animation.hpp"
#include "io/gltf/gltf_document.hpp"

namespace cobra::gltf {

struct NodePose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero(), scale = Eigen::Vector3d::Ones();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  bool has_matrix = false;  // a node given by a matrix (never animated: the specification forbids it)
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  std::vector<double> weights;  // morph weights of the node's mesh
};

class Scene {
 public:
  // The default scene (or the first); throws kBadInput for cycles or nodes that do not exist.
  explicit Scene(const Document& d);

  // Nodes of the scene in depth-first order from its roots (each once), and those with a mesh among them.
  const std::vector<int>& nodes() const { return order_; }
  const std::vector<int>& mesh_nodes() const { return mesh_nodes_; }

  // The file's own transforms and weights, for every node of the model.
  std::vector<NodePose> rest_pose() const;
  // `pose` with the clip's channels evaluated at `time`; throws kBadInput if one animates a matrix node or gives
  // weights of the wrong count.
  void animate(const AnimationClip& clip, double time, std::vector<NodePose>& pose) const;
  // World matrices of every node of the model (identity for nodes outside the scene).
  std::vector<Eigen::Matrix4d> world(const std::vector<NodePose>& pose) const;
  // Joint matrices of skin `skin` in this pose (inverse bind matrices read once).
  std::vector<Eigen::Matrix4d> joint_matrices(int skin, const std::vector<Eigen::Matrix4d>& world) const;

 private:
  const Document& d_;
  std::vector<int> order_, mesh_nodes_, parent_;
  std::vector<std::vector<Eigen::Matrix4d>> inverse_bind_;  // per skin
};

}  // namespace cobra::gltf
