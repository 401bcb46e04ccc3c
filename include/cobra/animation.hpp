// An animated triangle mesh: F frames of V float32 positions over one triangle list.
#pragma once
#include "cobra/export.hpp"
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cobra {

using Triangle = std::array<uint32_t, 3>;

// Frames [first_frame, first_frame + frames) of an animation or stream.
struct FrameRange {
  uint32_t first_frame = 0, frames = 0;
};

// A named run of frames (a character's walk, run, idle...). Clips are in frame order and do not overlap; frames
// between them belong to no clip. Each comes out as one glTF animation and can be decoded on its own.
struct Clip {
  std::string name;
  uint32_t first_frame = 0;
  uint32_t frames = 0;
  float frame_rate = 0;  // frames per second; 0 when unknown (PC2 caches do not say)
};

// What stays the same in every frame besides the triangles: texture coordinates, colours and rest-pose normals per
// vertex (as glTF holds them), and texture coordinates per triangle corner (as OBJ files hold them when a vertex has
// several). Any of them may be empty.
struct VertexAttributes {
  std::vector<std::vector<float>> texcoords;  // sets TEXCOORD_0, _1, ...: 2 floats per vertex each
  std::vector<float> colors;                  // COLOR_0 as RGBA: 4 floats per vertex
  std::vector<float> normals;                 // rest-pose normals: 3 floats per vertex
  std::vector<float> corner_texcoords;          // OBJ 'vt' values, 2 floats each
  std::vector<uint32_t> corner_texcoord_indices;  // 3 per triangle, in Animation::triangles' order, into them
  bool empty() const {
    return texcoords.empty() && colors.empty() && normals.empty() && corner_texcoord_indices.empty();
  }
};

// A run of vertices that came from one source primitive (a glTF mesh primitive of one node), so that outputs can
// split the mesh again; its triangles are those whose vertices lie in it.
struct MeshPart {
  std::string name;
  uint32_t first_vertex = 0, vertices = 0;
  int32_t material = -1;  // index into the materials (Animation::materials), -1 for none
  uint32_t attributes = 0;  // which of the per-vertex attributes the part has: bit i for TEXCOORD_i, and
                            // kHasColors, kHasNormals (the others are zero-filled)
  static constexpr uint32_t kHasColors = 1u << 30, kHasNormals = 1u << 31;
};

struct Animation {
  uint32_t frames = 0;
  uint32_t vertices = 0;
  // Frame-major: positions[(f * vertices + v) * 3 + axis], as in PC2 and MDD.
  std::vector<float> positions;
  std::vector<Triangle> triangles;
  // Timing metadata carried through from point caches (PC2 start frame and sample rate).
  float start_frame = 0.0f;
  float sample_rate = 1.0f;
  // Empty: the frames are one unnamed clip of unknown frame rate.
  std::vector<Clip> clips;
  VertexAttributes attributes;
  std::vector<MeshPart> parts;  // empty: one part, every vertex
  // Materials, textures, samplers and images of a glTF input, as glTF JSON ({"materials": [...], ...}; images keep
  // their name, MIME type and URI, not their bytes), for a glTF output to point at the same images.
  std::string materials;

  const float* vertex(uint32_t frame, uint32_t v) const { return &positions[(size_t(frame) * vertices + v) * 3]; }
  float* vertex(uint32_t frame, uint32_t v) { return &positions[(size_t(frame) * vertices + v) * 3]; }
};

// The triangles sorted, each rotated to start at its smallest index (orientation kept): equal for two triangle lists
// that hold the same triangles in any order, as a decoder gives them back.
COBRA_EXPORT std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles);

// Throws cobra::Error (kInvalidArgument) naming the first problem: sizes, indices out of range, non-finite values,
// clips out of order, overlapping or beyond the frames.
COBRA_EXPORT void validate(const Animation& animation);

// The clip called `name`, or else the one whose index `name` spells ("0", "1", ...); throws kInvalidArgument listing
// the clips there are.
COBRA_EXPORT const Clip& find_clip(const std::vector<Clip>& clips, const std::string& name);

// The parts of the clips within frames [first_frame, first_frame + frames), numbered from first_frame: the clip
// table of a range encoded on its own (join_streams puts a clip cut between ranges back together).
COBRA_EXPORT std::vector<Clip> clips_in_range(const std::vector<Clip>& clips, uint32_t first_frame, uint32_t frames);

}  // namespace cobra
