// Animation files: PC2 and MDD point caches (with an OBJ for the triangles) and OBJ sequences.
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "cobra/frame_source.hpp"
#include <memory>

namespace cobra {

enum class AnimationFormat { kPc2, kMdd, kObjSequence };

// The format implied by a path: *.pc2, *.mdd, a directory, or an OBJ name with a printf pattern ("f_%04d.obj").
COBRA_EXPORT AnimationFormat format_from_path(const std::string& path);

// Reads an animation. Point caches need mesh_path (an OBJ whose triangles are used and whose vertex count must match).
// Throws cobra::Error naming the file and the problem.
COBRA_EXPORT Animation read_animation(const std::string& path, const std::string& mesh_path = "");

// A PC2 or MDD file read frame range by frame range (for inputs larger than memory); the header and file size are
// checked here. Throws cobra::Error naming the file.
COBRA_EXPORT std::unique_ptr<FrameSource> open_point_cache(const std::string& path);
// The triangles of a point cache's mesh (an OBJ of frame 0, which must have the cache's `vertices` vertices).
// Throws naming the file: no mesh given, or unreadable, or the wrong vertex count.
COBRA_EXPORT std::vector<Triangle> point_cache_triangles(const std::string& cache_path, const std::string& mesh_path,
                                                         uint32_t vertices);
// The same with the OBJ's texture coordinates (Animation::attributes): what encode() of the cache's frames takes.
COBRA_EXPORT Animation point_cache_mesh(const std::string& cache_path, const std::string& mesh_path, uint32_t vertices);

// A clip table for a point cache: text lines "name first count [fps]" ('#' comments), or a JSON array of
// {"name", "first", "count", "fps"}. Throws kBadInput naming the file; the encoder checks the clips fit the frames.
COBRA_EXPORT std::vector<Clip> read_clip_file(const std::string& path);

// Writes an animation; for point caches the triangles go to mesh_path as an OBJ of frame 0 (skipped when empty).
// Each file is written to a temporary name beside the target and renamed, so a failure leaves nothing half-written.
COBRA_EXPORT void write_animation(const std::string& path, const Animation& animation, const std::string& mesh_path = "");

// The same a few frames at a time, for a decoder that produces frames in order without holding them all: memory is
// the caller's buffer. A point cache goes to a temporary file renamed over `path` by commit(); destroyed without
// commit() (an error, an interrupt), the writer removes it. OBJ sequences write each frame's file as it comes.
class COBRA_EXPORT AnimationWriter {
 public:
  // What the file declares; exactly `frames` frames must be written before commit(). Throws kIo naming the path.
  // OBJ outputs carry the texture coordinates of `attributes` (set 0, or per corner) when it has some.
  AnimationWriter(const std::string& path, uint32_t frames, uint32_t vertices, std::vector<Triangle> triangles,
                  float start_frame = 0, float sample_rate = 1, const std::string& mesh_path = "",
                  const VertexAttributes& attributes = VertexAttributes());
  ~AnimationWriter();
  AnimationWriter(const AnimationWriter&) = delete;
  AnimationWriter& operator=(const AnimationWriter&) = delete;

  // The next `count` frames: count x V x 3 floats, frame-major xyz.
  void write(const float* positions, uint32_t count);
  // Every frame written: the point cache and the mesh OBJ move into place.
  void commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The file of frame `frame` in an OBJ sequence pattern such as "out/f_%04d.obj" (%d, %Nd and %0Nd are understood).
COBRA_EXPORT std::string sequence_file_name(const std::string& pattern, uint32_t frame);

// Whole-file read; throws kIo naming the file.
COBRA_EXPORT std::vector<uint8_t> read_file_bytes(const std::string& path);
// Writes to a temporary file in the same folder, fsyncs, renames over path; removes the temporary on failure.
COBRA_EXPORT void write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace cobra
