// glTF 2.0 in and out: baking a .glb/.gltf's animations into an Animation, and writing a decoded stream as a .glb/.gltf
// that plays in any glTF viewer.
#pragma once
#include "cobra/export.hpp"
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

class StreamingDecoder;
class Decoder;

struct GltfReadOptions {
  std::vector<std::string> mesh_nodes;  // names of the mesh nodes to take; empty: every mesh node of the scene
  std::vector<std::string> animations;  // names or indices of the animations to bake; empty: all, in file order
  double frame_rate = 30;               // each animation sampled at t = t0 + k / rate while t <= t1
  uint64_t max_values = uint64_t(1) << 32;  // the baked positions (F x V x 3 floats) are held in memory: at most this
};

// Bakes a glTF file as the specification evaluates it: the default scene's node hierarchy, TRS and matrices,
// animations (STEP, LINEAR with slerp, CUBICSPLINE), skins (JOINTS_n / WEIGHTS_n, inverse bind matrices, the skinned
// mesh node's own transform ignored), morph targets (default and animated weights), sparse and normalized
// accessors (KHR_mesh_quantization), KHR_draco_mesh_compression. Every frame holds every mesh node's primitives in
// world space, one after the other (Animation::parts records them); each animation becomes a clip. Texture
// coordinates, COLOR_0 and normals go into Animation::attributes, the materials into Animation::materials.
// Throws kBadInput naming the file for what cannot be coded: no animation, points or lines, a file that is not glTF,
// a mesh node or animation asked for that is not there.
COBRA_EXPORT Animation read_gltf(const std::string& path, const GltfReadOptions& options = GltfReadOptions());

// Whether a file is glTF (binary magic, or JSON with an "asset"): how the tools pick the reader.
COBRA_EXPORT bool is_gltf_file(const std::string& path);

struct GltfWriteOptions {
  // false: the PCA model itself as morph targets (3 N_B targets of one axis each per segment, the basis rows as
  // weight tracks, the means as a translation track); true: one target per frame.
  bool frame_targets = false;
  // A glTF file whose images are copied into the output (typically the input the stream was made from); empty: the
  // output refers to them by their URIs (embedded ones as NAME.EXT beside the output).
  std::string images_from;
};

// Writes the stream as glTF (.glb binary, or .gltf with embedded buffers) to a temporary file renamed into place:
// the mesh split into its parts with their attributes and materials, and each clip (or the whole stream) as an
// animation whose played-back positions are the decoded frames (to float32 rounding).
COBRA_EXPORT void write_gltf(const std::string& path, StreamingDecoder& decoder,
                             const GltfWriteOptions& options = GltfWriteOptions());

}  // namespace cobra
