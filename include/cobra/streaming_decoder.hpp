// Playing a cobra stream segment by segment: memory bounded by one temporal segment, not the whole animation.
//
// A StreamingDecoder reads the stream through a StreamSource (a file, memory, or the caller's own reader, e.g. HTTP
// range requests). Opening reads the head, the connectivity and the 12-byte header of every other section; a segment's
// sections are read, verified and decoded when a frame of it is first asked for, and replace the segment held before.
// Held at any time: the triangles and traversal (O(V + T)) and one segment's model (3F_s x N_B floats, N_B x V
// coefficient indices as int16 when they fit).
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cobra/decoder.hpp"

namespace cobra {

// Bytes of a stream read at offsets. Implementations throw cobra::Error (kIo) naming the source on failure.
class COBRA_EXPORT StreamSource {
 public:
  virtual ~StreamSource();
  virtual uint64_t size() const = 0;
  // Exactly `size` bytes at `offset` (offset + size <= size()) into out.
  virtual void read(uint64_t offset, size_t size, uint8_t* out) = 0;
  // How errors name this source, e.g. its path.
  virtual std::string name() const = 0;
};

// A file read with positioned reads; throws kIo naming the path if it cannot be opened.
COBRA_EXPORT std::unique_ptr<StreamSource> open_stream_file(const std::string& path);
// Bytes in memory, not copied: they must outlive the source.
COBRA_EXPORT std::unique_ptr<StreamSource> stream_in_memory(const uint8_t* data, size_t size,
                                                            const std::string& name = "stream");

// Not thread-safe (it holds a segment and reads its source): one per thread, like a file handle. Frames decode to the
// same floats as Decoder's.
class COBRA_EXPORT StreamingDecoder {
 public:
  // Reads and verifies the head and connectivity and indexes the segments' sections; throws cobra::Error (kNotCobra,
  // kCorrupt, kLimit, kIo, ...) naming the source. limits.max_output_values caps one segment's model here, since
  // the frames are never all held.
  explicit StreamingDecoder(std::unique_ptr<StreamSource> source, const DecodeLimits& limits = DecodeLimits());
  ~StreamingDecoder();
  StreamingDecoder(StreamingDecoder&&) noexcept;
  StreamingDecoder& operator=(StreamingDecoder&&) noexcept;

  uint32_t frames() const;
  uint32_t vertices() const;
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
  uint32_t bases() const;  // the largest N_B of any segment (read from the section index)

  using FrameRange = cobra::FrameRange;
  uint32_t segment_count() const;
  FrameRange segment_range(uint32_t index) const;
  // The segment that holds `frame`.
  uint32_t segment_of(uint32_t frame) const;

  // As Decoder::decode_frame(s); a range may span segments (each is loaded in turn). A corrupt segment is reported
  // (kCorrupt naming the source and the section) when it is first loaded.
  void decode_frame(uint32_t frame, float* out, uint32_t max_bases = UINT32_MAX);
  void decode_frames(uint32_t first, uint32_t count, float* out, uint32_t max_bases = UINT32_MAX);
  // Loads segment `index` (if it is not the one held) and returns its model, as Decoder::segment() (a float copy of
  // int16 coefficients is made on the first call for the held segment). The pointers stay valid until another
  // segment is loaded.
  Decoder::Segment segment(uint32_t index);
  // How many leading columns of segment(index) a preview of max_bases basis vectors evaluates with (what
  // decode_frame(s) with max_bases uses): min(max_bases, bases) without vertex clusters; with them a means column
  // per cluster and each cluster's first max_bases vectors.
  uint32_t preview_columns(uint32_t index, uint32_t max_bases);
  // Loads segment `index` and gives its vertex clusters, as Decoder::cluster_count() / cluster(); the pointers stay
  // valid until another segment is loaded.
  uint32_t cluster_count(uint32_t index);
  Decoder::Cluster cluster(uint32_t index, uint32_t cluster);

  // Threads for loading a segment (its coefficient lanes) and for the reconstruction (default 1, 0 = every core; the
  // floats do not depend on it).
  void set_threads(int threads);
  // Bytes held now (the connectivity, the section index and the segment held); for memory budgets and tests.
  size_t resident_bytes() const;
  // Stream bytes read from the source so far.
  uint64_t bytes_read() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cobra
