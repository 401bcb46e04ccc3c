// The C ABI's encoder: cobra_encode and its range and file variants over cobra::encode, and the pieces of encoding
// on several machines (windows, scans, joins).
#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "capi/c_status.hpp"
#include "cobra/cobra.h"
#include "cobra/encoder.hpp"
#include "cobra/io.hpp"
#include "cobra/join.hpp"

using cobra::capi::fail;
using cobra::capi::guarded;
using cobra::capi::need;

namespace {

// The options, or the defaults; refuses a struct not set up by cobra_encode_options_init.
cobra::EncodeOptions options_of(const cobra_encode_options* options) {
  cobra::EncodeOptions o;
  if (!options) return o;
  // Fields after basis_step came later: a caller built against an older cobra.h has a smaller struct.
  if (options->struct_size < offsetof(cobra_encode_options, threads))
    throw cobra::Error(cobra::ErrorCode::kInvalidArgument, "options were not set up by cobra_encode_options_init");
  o.target_kg = options->target_kg;
  o.target_max_error = options->target_max_error;
  o.target_bpfv = options->target_bpfv;
  o.target_bytes = options->target_bytes;
  o.bases = options->bases;
  o.coefficient_step = options->coefficient_step;
  o.basis_step = options->basis_step;
  if (options->struct_size >= offsetof(cobra_encode_options, threads) + sizeof options->threads)
    o.threads = static_cast<int>(options->threads);
  if (options->struct_size >= offsetof(cobra_encode_options, clusters) + sizeof options->clusters)
    o.clusters = options->clusters;
  return o;
}

cobra::AnimationStatistics whole_of(const cobra_whole_animation* whole) {
  cobra::AnimationStatistics w;
  if (!whole) return w;
  w.frames = whole->frames;
  w.spread = whole->spread;
  std::memcpy(w.box_min, whole->box_min, sizeof w.box_min);
  std::memcpy(w.box_max, whole->box_max, sizeof w.box_max);
  return w;
}

// Bytes handed to C: malloc'd (cobra_free releases them).
cobra_status hand_out(const std::vector<uint8_t>& bytes, uint8_t** out, size_t* size) {
  uint8_t* copy = static_cast<uint8_t*>(std::malloc(std::max<size_t>(bytes.size(), 1)));
  if (!copy) return fail(COBRA_ERROR_OUT_OF_MEMORY, "out of memory for the stream");
  if (!bytes.empty()) std::memcpy(copy, bytes.data(), bytes.size());
  *out = copy;
  *size = bytes.size();
  return COBRA_OK;
}

void fill_report(const cobra::EncodeReport& r, cobra_encode_report* report) {
  if (!report) return;
  report->bytes = r.total_bytes;
  report->bpfv = r.bpfv;
  report->kg_error = r.kg_error;
  report->max_error = r.max_error;
  report->bases = r.bases;
  report->coefficient_step = r.coefficient_step;
  report->basis_step = r.basis_step;
}

cobra_status encode_positions(const float* positions, uint32_t frames, uint32_t vertices, const uint32_t* triangles,
                              uint32_t triangle_count, const cobra_whole_animation* whole,
                              const cobra_encode_options* options, uint8_t** stream, size_t* stream_size,
                              cobra_encode_report* report) {
  if (cobra_status s = need(positions && stream && stream_size, "positions, stream and stream_size are required"))
    return s;
  if (cobra_status s = need(triangles || triangle_count == 0, "triangles is NULL but triangle_count is not 0")) return s;
  cobra::Animation a;
  a.frames = frames;
  a.vertices = vertices;
  a.positions.assign(positions, positions + size_t(frames) * vertices * 3);
  a.triangles.resize(triangle_count);
  if (triangle_count) std::memcpy(a.triangles.data(), triangles, size_t(triangle_count) * 3 * sizeof(uint32_t));
  cobra::EncodeOptions o = options_of(options);
  o.whole = whole_of(whole);
  cobra::EncodeReport r;
  const std::vector<uint8_t> bytes = cobra::encode(a, o, &r);
  fill_report(r, report);
  return hand_out(bytes, stream, stream_size);
}

}  // namespace

extern "C" {

void cobra_encode_options_init(cobra_encode_options* options) {
  if (!options) return;
  cobra::EncodeOptions defaults;
  options->struct_size = sizeof(cobra_encode_options);
  options->target_kg = defaults.target_kg;
  options->target_max_error = defaults.target_max_error;
  options->target_bpfv = defaults.target_bpfv;
  options->target_bytes = defaults.target_bytes;
  options->bases = defaults.bases;
  options->coefficient_step = defaults.coefficient_step;
  options->basis_step = defaults.basis_step;
  options->threads = static_cast<uint32_t>(defaults.threads);
  options->clusters = defaults.clusters;
}

cobra_status cobra_encode(const float* positions, uint32_t frames, uint32_t vertices, const uint32_t* triangles,
                          uint32_t triangle_count, const cobra_encode_options* options, uint8_t** stream,
                          size_t* stream_size, cobra_encode_report* report) {
  return guarded([&] {
    return encode_positions(positions, frames, vertices, triangles, triangle_count, nullptr, options, stream,
                            stream_size, report);
  });
}

cobra_status cobra_encode_range(const float* positions, uint32_t frames, uint32_t vertices, const uint32_t* triangles,
                                uint32_t triangle_count, const cobra_whole_animation* whole,
                                const cobra_encode_options* options, uint8_t** stream, size_t* stream_size,
                                cobra_encode_report* report) {
  return guarded([&] {
    return encode_positions(positions, frames, vertices, triangles, triangle_count, whole, options, stream,
                            stream_size, report);
  });
}

cobra_status cobra_encode_windows(uint32_t frames, uint32_t vertices, const char* clips_path,
                                  cobra_frame_range* windows, size_t capacity, size_t* count) {
  return guarded([&] {
    if (cobra_status s = need(count && (windows || capacity == 0), "count (and windows) are required")) return s;
    const std::vector<cobra::Clip> clips = clips_path ? cobra::read_clip_file(clips_path) : std::vector<cobra::Clip>();
    const std::vector<cobra::FrameRange> w = cobra::encode_windows(frames, vertices, clips);
    *count = w.size();
    for (size_t i = 0; i < std::min(capacity, w.size()); ++i) windows[i] = {w[i].first_frame, w[i].frames};
    return COBRA_OK;
  });
}

cobra_status cobra_point_cache_info(const char* path, uint32_t* frames, uint32_t* vertices) {
  return guarded([&] {
    if (cobra_status s = need(path && frames && vertices, "path, frames and vertices are required")) return s;
    const std::unique_ptr<cobra::FrameSource> source = cobra::open_point_cache(path);
    *frames = source->frames();
    *vertices = source->vertices();
    return COBRA_OK;
  });
}

}  // extern "C"

namespace {

cobra_status scan(cobra::FrameSource& source, const std::string& name, uint32_t first, uint32_t count, double* spreads,
                  double* box) {
  if (cobra_status s = need(spreads && box, "spreads and box are required")) return s;
  if (uint64_t(first) + count > source.frames())
    return fail(COBRA_ERROR_INVALID_ARGUMENT, name + ": frames " + std::to_string(first) + ".." +
                                                  std::to_string(uint64_t(first) + count) + " of " +
                                                  std::to_string(source.frames()));
  const cobra::RangeStatistics r = cobra::scan_frames(source, first, count);
  std::memcpy(spreads, r.spreads.data(), r.spreads.size() * sizeof(double));
  std::memcpy(box, r.box_min, 3 * sizeof(double));
  std::memcpy(box + 3, r.box_max, 3 * sizeof(double));
  return COBRA_OK;
}

}  // namespace

extern "C" {

cobra_status cobra_scan_file(const char* path, uint32_t first, uint32_t count, double* spreads, double* box) {
  return guarded([&] {
    if (cobra_status s = need(path, "path is required")) return s;
    return scan(*cobra::open_point_cache(path), path, first, count, spreads, box);
  });
}

cobra_status cobra_scan_positions(const float* positions, uint32_t frames, uint32_t vertices, double* spreads,
                                  double* box) {
  return guarded([&] {
    if (cobra_status s = need(positions, "positions are required")) return s;
    cobra::Animation a;  // (a copy: the sources read Animations)
    a.frames = frames;
    a.vertices = vertices;
    a.positions.assign(positions, positions + size_t(frames) * vertices * 3);
    return scan(*cobra::animation_frames(a), "positions", 0, frames, spreads, box);
  });
}

cobra_status cobra_encode_file(const char* path, const char* mesh_path, const char* clips_path, uint32_t first,
                               uint32_t count, const cobra_whole_animation* whole, const cobra_encode_options* options,
                               uint8_t** stream, size_t* stream_size, cobra_encode_report* report) {
  return guarded([&] {
    if (cobra_status s = need(path && mesh_path && stream && stream_size, "path, mesh_path, stream and stream_size are required"))
      return s;
    const std::unique_ptr<cobra::FrameSource> source = cobra::open_point_cache(path);
    cobra::Animation mesh = cobra::point_cache_mesh(path, mesh_path, source->vertices());
    cobra::EncodeOptions o = options_of(options);
    o.first_frame = first;
    o.frame_count = count;
    o.whole = whole_of(whole);
    if (clips_path)  // the whole file's table: the range takes its part of each clip
      mesh.clips = cobra::clips_in_range(cobra::read_clip_file(clips_path), first,
                                         count ? count : source->frames() - std::min(first, source->frames()));
    cobra::EncodeReport r;
    const std::vector<uint8_t> bytes = cobra::encode(*source, mesh, o, &r);
    fill_report(r, report);
    return hand_out(bytes, stream, stream_size);
  });
}

cobra_status cobra_join(const uint8_t* const* streams, const size_t* sizes, size_t count, uint8_t** joined,
                        size_t* joined_size) {
  return guarded([&] {
    if (cobra_status s = need(streams && sizes && joined && joined_size, "streams, sizes and joined are required")) return s;
    std::vector<std::vector<uint8_t>> in;
    for (size_t i = 0; i < count; ++i) {
      if (!streams[i] && sizes[i]) return fail(COBRA_ERROR_INVALID_ARGUMENT, "stream " + std::to_string(i) + " is NULL");
      in.emplace_back(streams[i], streams[i] + sizes[i]);
    }
    return hand_out(cobra::join_streams(in), joined, joined_size);
  });
}

}  // extern "C"
