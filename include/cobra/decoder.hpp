// Decoding a cobra stream: everything, or any single frame at O(N_B * V) cost.
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// Caps on what a stream may declare, checked before anything is allocated. Raise them for bigger assets.
struct DecodeLimits {
  uint64_t max_frames = 1u << 20;
  uint64_t max_vertices = 1u << 26;
  uint64_t max_triangles = 1u << 27;
  uint64_t max_bases = 4096;
  // F * V * 3 floats of decoded positions (a StreamingDecoder: the floats of one segment's model)
  uint64_t max_output_values = uint64_t(1) << 32;
};

// All const member functions may run concurrently on one Decoder (e.g. several threads decoding different frames).
class COBRA_EXPORT Decoder {
 public:
  // Parses and verifies the whole stream (checksums, structure) and decodes every segment's model; throws
  // cobra::Error (kCorrupt, kLimit, ...) if bad. `threads` decode the coefficient lanes side by side (0 = every
  // core) and stay set for decode_frame(s), as set_threads; the decoded model does not depend on them.
  explicit Decoder(const std::vector<uint8_t>& stream, const DecodeLimits& limits = DecodeLimits(), int threads = 1);
  Decoder(const uint8_t* data, size_t size, const DecodeLimits& limits = DecodeLimits(), int threads = 1);
  ~Decoder();
  Decoder(Decoder&&) noexcept;
  Decoder& operator=(Decoder&&) noexcept;

  uint32_t frames() const;
  uint32_t vertices() const;
  uint32_t bases() const;  // the largest N_B of any segment
  float start_frame() const;
  float sample_rate() const;
  const std::vector<Triangle>& triangles() const;
  // The clip table (empty when the stream has none: its frames are one unnamed clip). Decode a clip with
  // decode_frames(clip.first_frame, clip.frames, ...); find_clip (animation.hpp) looks one up by name.
  const std::vector<Clip>& clips() const;
  // Texture coordinates, colours and rest-pose normals (as coded: quantised), the parts of the mesh and the glTF
  // materials, when the stream carries them (empty otherwise); corner texture coordinates follow triangles().
  const VertexAttributes& attributes() const;
  const std::vector<MeshPart>& parts() const;
  const std::string& materials() const;

  // Positions of one frame, V * 3 floats (xyz interleaved), in input vertex order, at O(N_B * V) cost without
  // touching other frames. With max_bases < N_B, only the first max_bases basis vectors are used (with vertex
  // clusters, of each cluster's): a cheaper, coarser preview. A frame decodes to the same floats whichever call
  // produced it.
  void decode_frame(uint32_t frame, float* out, uint32_t max_bases = UINT32_MAX) const;
  // Frames [first, first + count) into out (count * V * 3 floats).
  void decode_frames(uint32_t first, uint32_t count, float* out, uint32_t max_bases = UINT32_MAX) const;
  // The whole animation, with triangles and timing metadata.
  Animation decode_all() const;

  // The decoded PCA model of each temporal segment, for renderers that evaluate t = B c + m themselves (e.g. in a
  // vertex shader). Pointers stay valid while the Decoder lives.
  struct Segment {
    uint32_t first_frame = 0, frames = 0, bases = 0;
    // In float, exactly what the decoder evaluates: position = means + sum over i of basis * coefficient, summed
    // in order of i. A segment with vertex clusters comes as one combined model: means 0, a column per cluster with
    // its means (coefficient 1 on its vertices), then the clusters' vectors rank by rank (coefficients 0 off a
    // column's cluster); preview_columns() says how many leading columns a preview uses.
    const float* basis = nullptr;         // 3 * frames x bases, column-major: rows x_1..x_F, y_1..y_F, z_1..z_F;
                                          // the decoded basis already multiplied by the coefficient step
    const float* means = nullptr;         // 3 * frames
    const float* coefficients = nullptr;  // bases x V, row-major: coefficients[i * V + v], integer-valued (the
                                          // decoder holds them as int16 when they fit: the first segment(i) call
                                          // then makes this float copy)
  };
  // Threads for decode_frame(s) and decode_all (default 1; 0 = every core); the floats do not depend on it. Not to be
  // called while other threads decode.
  void set_threads(int threads);

  uint32_t segment_count() const;
  // The frames of segment `index` (nothing is built: segment() makes a view the first time it is called).
  FrameRange segment_range(uint32_t index) const;
  Segment segment(uint32_t index) const;
  // How many leading columns of segment(index) a preview of max_bases basis vectors evaluates with (what
  // decode_frame(s) with max_bases uses): min(max_bases, bases) without vertex clusters; with them a means column
  // per cluster and each cluster's first max_bases vectors.
  uint32_t preview_columns(uint32_t index, uint32_t max_bases) const;

  // A segment's vertex clusters, each its own PCA model over some of the mesh's vertices (a segment without
  // clusters has one, of every vertex): what decode_frames evaluates, model by model, without segment()'s zero
  // columns, so a renderer can upload each vertex's own coefficients only. Pointers stay valid while the Decoder lives.
  struct Cluster {
    uint32_t vertices = 0, bases = 0;
    const uint32_t* vertex = nullptr;     // the mesh vertex of each of the cluster's, ascending (null: i is i)
    const float* basis = nullptr;         // 3 * frames x bases, as Segment::basis
    const float* means = nullptr;         // 3 * frames
    const float* coefficients = nullptr;  // bases x vertices (the cluster's), row-major, integer-valued (a float
                                          // copy, made on the first cluster() call of the segment)
  };
  uint32_t cluster_count(uint32_t segment) const;
  Cluster cluster(uint32_t segment, uint32_t index) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// What a stream declares, from its header alone (all section checksums are verified, nothing else is decoded).
struct StreamInfo {
  uint32_t frames = 0, vertices = 0, triangles = 0;
  uint32_t segments = 0;
  float start_frame = 0, sample_rate = 1;
  size_t bytes = 0;
};
COBRA_EXPORT StreamInfo inspect_stream(const uint8_t* data, size_t size, const DecodeLimits& limits = DecodeLimits());

// Convenience: decode everything.
COBRA_EXPORT Animation decode(const std::vector<uint8_t>& stream);

}  // namespace cobra
