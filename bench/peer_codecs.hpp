// The codecs a user would pick instead of cobra, driven the way their users drive them, for the rate-distortion
// benchmark. Each returns the bytes it produced, the positions it decodes to (input order) and its times.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra::bench {

struct PeerResult {
  size_t bytes = 0;            // everything, connectivity as the variant counts it
  std::vector<float> decoded;  // F * V * 3, input vertex order
  double encode_seconds = 0, decode_seconds = 0;
};

// The cube all frames are quantised on: origin and edge length of the sequence's bounding box.
struct QuantisationCube {
  float origin[3];
  float range;
};
QuantisationCube sequence_cube(const Animation& a);

// Draco per frame: each frame a static mesh (edgebreaker, draco_encoder's default speed 3), positions quantised to
// `bits` on the sequence cube (SetAttributeExplicitQuantization). connectivity_once counts the connectivity of one
// frame only (the rest pay for positions alone); otherwise every frame carries it, as separate .drc files do.
PeerResult draco_per_frame(const Animation& a, int bits, bool connectivity_once);

// meshoptimizer: positions quantised to `bits` on the sequence cube as 4 x uint16 (meshopt needs a multiple of 4
// bytes), each frame through meshopt_encodeVertexBuffer; with deltas, frames after the first as wrap-around
// differences from the previous frame (what gltfpack does for morph targets). The index buffer is not counted.
PeerResult meshopt_frames(const Animation& a, int bits, bool deltas);

}  // namespace cobra::bench
