// The C ABI's decoders: cobra_decoder (a whole stream in memory) and cobra_stream_decoder (one segment at a time),
// thin handles over cobra::Decoder and cobra::StreamingDecoder.
#include <cstring>
#include <memory>

#include "capi/c_status.hpp"
#include "cobra/cobra.h"
#include "cobra/decoder.hpp"
#include "cobra/io.hpp"
#include "cobra/streaming_decoder.hpp"

using cobra::capi::fail;
using cobra::capi::guarded;
using cobra::capi::need;

struct cobra_decoder {
  cobra::Decoder decoder;
};

struct cobra_stream_decoder {
  cobra::StreamingDecoder decoder;
};

namespace {

template <typename Handle>
cobra_status fill_info(Handle* decoder, cobra_stream_info* info) {
  if (cobra_status s = need(decoder && info, "decoder and info are required")) return s;
  const auto& d = decoder->decoder;
  info->frames = d.frames();
  info->vertices = d.vertices();
  info->triangles = uint32_t(d.triangles().size());
  info->bases = d.bases();
  info->segments = d.segment_count();
  info->start_frame = d.start_frame();
  info->sample_rate = d.sample_rate();
  return COBRA_OK;
}

template <typename Handle>
cobra_status copy_triangles(Handle* decoder, uint32_t* out, size_t capacity) {
  if (cobra_status s = need(decoder && out, "decoder and out are required")) return s;
  const std::vector<cobra::Triangle>& t = decoder->decoder.triangles();
  if (capacity < t.size() * 3)
    return fail(COBRA_ERROR_INVALID_ARGUMENT, "triangle buffer holds " + std::to_string(capacity) +
                                                  " indices, the stream has " + std::to_string(t.size() * 3));
  if (!t.empty()) std::memcpy(out, t.data(), t.size() * 3 * sizeof(uint32_t));
  return COBRA_OK;
}

template <typename Handle>
cobra_status decode_frames(Handle* decoder, uint32_t first, uint32_t count, uint32_t max_bases, float* out,
                           size_t capacity) {
  if (cobra_status s = need(decoder && out, "decoder and out are required")) return s;
  auto& d = decoder->decoder;
  const size_t needed = size_t(count) * d.vertices() * 3;
  if (capacity < needed)
    return fail(COBRA_ERROR_INVALID_ARGUMENT, "frame buffer holds " + std::to_string(capacity) + " floats, " +
                                                  std::to_string(needed) + " needed");
  d.decode_frames(first, count, out, max_bases == 0 ? UINT32_MAX : max_bases);
  return COBRA_OK;
}

template <typename Handle>
cobra_status copy_segment(Handle* decoder, uint32_t index, cobra_segment* segment) {
  if (cobra_status s = need(decoder && segment, "decoder and segment are required")) return s;
  const cobra::Decoder::Segment s = decoder->decoder.segment(index);
  segment->first_frame = s.first_frame;
  segment->frames = s.frames;
  segment->bases = s.bases;
  segment->basis = s.basis;
  segment->means = s.means;
  segment->coefficients = s.coefficients;
  return COBRA_OK;
}

template <typename Handle>
cobra_status cluster_count(Handle* decoder, uint32_t segment, uint32_t* count) {
  if (cobra_status s = need(decoder && count, "decoder and count are required")) return s;
  *count = decoder->decoder.cluster_count(segment);
  return COBRA_OK;
}

template <typename Handle>
cobra_status copy_cluster(Handle* decoder, uint32_t segment, uint32_t index, cobra_cluster* cluster) {
  if (cobra_status s = need(decoder && cluster, "decoder and cluster are required")) return s;
  const cobra::Decoder::Cluster c = decoder->decoder.cluster(segment, index);
  *cluster = {c.vertices, c.bases, c.vertex, c.basis, c.means, c.coefficients};
  return COBRA_OK;
}

template <typename Handle>
cobra_status set_threads(Handle* decoder, int threads) {
  if (cobra_status s = need(decoder, "decoder is required")) return s;
  decoder->decoder.set_threads(threads);
  return COBRA_OK;
}

// A cobra_read_callback as a StreamSource.
class CallbackSource final : public cobra::StreamSource {
 public:
  CallbackSource(cobra_read_callback callback, void* user, uint64_t size)
      : read_(callback), user_(user), size_(size) {}
  uint64_t size() const override { return size_; }
  std::string name() const override { return "stream (read callback)"; }
  void read(uint64_t offset, size_t size, uint8_t* out) override {
    if (offset > size_ || size > size_ - offset || read_(user_, offset, size, out) != 0)
      throw cobra::Error(cobra::ErrorCode::kIo, name() + ": read of " + std::to_string(size) + " bytes at " +
                                                    std::to_string(offset) + " failed");
  }

 private:
  cobra_read_callback read_;
  void* user_;
  uint64_t size_;
};

template <typename Handle>
cobra_status clip_count(Handle* decoder, uint32_t* count) {
  if (cobra_status s = need(decoder && count, "decoder and count are required")) return s;
  *count = uint32_t(decoder->decoder.clips().size());
  return COBRA_OK;
}

template <typename Handle>
cobra_status copy_clip(Handle* decoder, uint32_t index, cobra_clip* clip) {
  if (cobra_status s = need(decoder && clip, "decoder and clip are required")) return s;
  const std::vector<cobra::Clip>& clips = decoder->decoder.clips();
  if (index >= clips.size())
    return fail(COBRA_ERROR_INVALID_ARGUMENT, "clip " + std::to_string(index) + " of " + std::to_string(clips.size()));
  const cobra::Clip& c = clips[index];
  clip->name = c.name.c_str();
  clip->first_frame = c.first_frame;
  clip->frames = c.frames;
  clip->frame_rate = c.frame_rate;
  return COBRA_OK;
}

template <typename Handle>
cobra_status find_clip_index(Handle* decoder, const char* name, uint32_t* index) {
  if (cobra_status s = need(decoder && name && index, "decoder, name and index are required")) return s;
  const std::vector<cobra::Clip>& clips = decoder->decoder.clips();
  *index = uint32_t(&cobra::find_clip(clips, name) - clips.data());
  return COBRA_OK;
}

}  // namespace

extern "C" {

cobra_status cobra_decoder_open(const uint8_t* data, size_t size, cobra_decoder** decoder) {
  return cobra_decoder_open_threads(data, size, 1, decoder);
}

cobra_status cobra_decoder_open_threads(const uint8_t* data, size_t size, int threads, cobra_decoder** decoder) {
  return guarded([&] {
    if (cobra_status s = need(decoder && (data || size == 0), "data and decoder are required")) return s;
    *decoder = nullptr;
    *decoder = new cobra_decoder{cobra::Decoder(data, size, cobra::DecodeLimits(), threads)};
    return COBRA_OK;
  });
}

cobra_status cobra_decoder_open_file(const char* path, cobra_decoder** decoder) {
  return guarded([&] {
    if (cobra_status s = need(path && decoder, "path and decoder are required")) return s;
    *decoder = nullptr;
    std::vector<uint8_t> bytes = cobra::read_file_bytes(path);
    try {
      *decoder = new cobra_decoder{cobra::Decoder(bytes)};
    } catch (const cobra::Error& e) {
      throw cobra::Error(e.code(), std::string(path) + ": " + e.what());
    }
    return COBRA_OK;
  });
}

void cobra_decoder_close(cobra_decoder* decoder) { delete decoder; }

cobra_status cobra_decoder_info(const cobra_decoder* decoder, cobra_stream_info* info) {
  return guarded([&] { return fill_info(decoder, info); });
}

cobra_status cobra_decoder_triangles(const cobra_decoder* decoder, uint32_t* out, size_t capacity) {
  return guarded([&] { return copy_triangles(decoder, out, capacity); });
}

cobra_status cobra_decoder_frames(const cobra_decoder* decoder, uint32_t first, uint32_t count, uint32_t max_bases,
                                  float* out, size_t capacity) {
  return guarded([&] { return decode_frames(decoder, first, count, max_bases, out, capacity); });
}

cobra_status cobra_decoder_frame(const cobra_decoder* decoder, uint32_t frame, uint32_t max_bases, float* out,
                                 size_t capacity) {
  return cobra_decoder_frames(decoder, frame, 1, max_bases, out, capacity);
}

cobra_status cobra_decoder_set_threads(cobra_decoder* decoder, int threads) {
  return guarded([&] { return set_threads(decoder, threads); });
}

cobra_status cobra_decoder_segment(const cobra_decoder* decoder, uint32_t index, cobra_segment* segment) {
  return guarded([&] { return copy_segment(decoder, index, segment); });
}

cobra_status cobra_decoder_segment_range(const cobra_decoder* decoder, uint32_t index, cobra_frame_range* range) {
  return guarded([&] {
    if (cobra_status s = need(decoder && range, "decoder and range are required")) return s;
    const cobra::FrameRange r = decoder->decoder.segment_range(index);
    *range = {r.first_frame, r.frames};
    return COBRA_OK;
  });
}

cobra_status cobra_decoder_preview_columns(const cobra_decoder* decoder, uint32_t index, uint32_t max_bases,
                                           uint32_t* columns) {
  return guarded([&] {
    if (cobra_status s = need(decoder && columns, "decoder and columns are required")) return s;
    *columns = decoder->decoder.preview_columns(index, max_bases);
    return COBRA_OK;
  });
}

cobra_status cobra_decoder_cluster_count(const cobra_decoder* decoder, uint32_t segment, uint32_t* count) {
  return guarded([&] { return cluster_count(decoder, segment, count); });
}

cobra_status cobra_decoder_cluster(const cobra_decoder* decoder, uint32_t segment, uint32_t index,
                                   cobra_cluster* cluster) {
  return guarded([&] { return copy_cluster(decoder, segment, index, cluster); });
}

cobra_status cobra_decoder_clip_count(const cobra_decoder* decoder, uint32_t* count) {
  return guarded([&] { return clip_count(decoder, count); });
}

cobra_status cobra_decoder_clip(const cobra_decoder* decoder, uint32_t index, cobra_clip* clip) {
  return guarded([&] { return copy_clip(decoder, index, clip); });
}

cobra_status cobra_decoder_find_clip(const cobra_decoder* decoder, const char* name, uint32_t* index) {
  return guarded([&] { return find_clip_index(decoder, name, index); });
}

cobra_status cobra_decoder_texcoord_sets(const cobra_decoder* decoder, uint32_t* sets) {
  return guarded([&] {
    if (cobra_status s = need(decoder && sets, "decoder and sets are required")) return s;
    *sets = uint32_t(decoder->decoder.attributes().texcoords.size());
    return COBRA_OK;
  });
}

cobra_status cobra_decoder_attribute(const cobra_decoder* decoder, cobra_attribute attribute, uint32_t set, float* out,
                                     size_t capacity) {
  return guarded([&] {
    if (cobra_status s = need(decoder && out, "decoder and out are required")) return s;
    const cobra::VertexAttributes& a = decoder->decoder.attributes();
    const std::vector<float>* values = attribute == COBRA_ATTRIBUTE_TEXCOORD ? (set < a.texcoords.size() ? &a.texcoords[set] : nullptr)
                                       : attribute == COBRA_ATTRIBUTE_COLOR  ? &a.colors
                                       : attribute == COBRA_ATTRIBUTE_NORMAL ? &a.normals
                                                                             : nullptr;
    if (!values || values->empty()) return fail(COBRA_ERROR_INVALID_ARGUMENT, "the stream has no such vertex attribute");
    if (capacity < values->size())
      return fail(COBRA_ERROR_INVALID_ARGUMENT, "attribute buffer holds " + std::to_string(capacity) + " floats, " +
                                                    std::to_string(values->size()) + " needed");
    std::memcpy(out, values->data(), values->size() * sizeof(float));
    return COBRA_OK;
  });
}

cobra_status cobra_stream_decoder_open_file(const char* path, cobra_stream_decoder** decoder) {
  return guarded([&] {
    if (cobra_status s = need(path && decoder, "path and decoder are required")) return s;
    *decoder = nullptr;
    *decoder = new cobra_stream_decoder{cobra::StreamingDecoder(cobra::open_stream_file(path))};
    return COBRA_OK;
  });
}

cobra_status cobra_stream_decoder_open_reader(cobra_read_callback read, void* user, uint64_t stream_size,
                                              cobra_stream_decoder** decoder) {
  return guarded([&] {
    if (cobra_status s = need(read && decoder, "read and decoder are required")) return s;
    *decoder = nullptr;
    *decoder = new cobra_stream_decoder{
        cobra::StreamingDecoder(std::make_unique<CallbackSource>(read, user, stream_size))};
    return COBRA_OK;
  });
}

void cobra_stream_decoder_close(cobra_stream_decoder* decoder) { delete decoder; }

cobra_status cobra_stream_decoder_info(const cobra_stream_decoder* decoder, cobra_stream_info* info) {
  return guarded([&] { return fill_info(decoder, info); });
}

cobra_status cobra_stream_decoder_triangles(const cobra_stream_decoder* decoder, uint32_t* out, size_t capacity) {
  return guarded([&] { return copy_triangles(decoder, out, capacity); });
}

cobra_status cobra_stream_decoder_frames(cobra_stream_decoder* decoder, uint32_t first, uint32_t count,
                                         uint32_t max_bases, float* out, size_t capacity) {
  return guarded([&] { return decode_frames(decoder, first, count, max_bases, out, capacity); });
}

cobra_status cobra_stream_decoder_segment(cobra_stream_decoder* decoder, uint32_t index, cobra_segment* segment) {
  return guarded([&] { return copy_segment(decoder, index, segment); });
}

cobra_status cobra_stream_decoder_cluster_count(cobra_stream_decoder* decoder, uint32_t segment, uint32_t* count) {
  return guarded([&] { return cluster_count(decoder, segment, count); });
}

cobra_status cobra_stream_decoder_cluster(cobra_stream_decoder* decoder, uint32_t segment, uint32_t index,
                                          cobra_cluster* cluster) {
  return guarded([&] { return copy_cluster(decoder, segment, index, cluster); });
}

cobra_status cobra_stream_decoder_set_threads(cobra_stream_decoder* decoder, int threads) {
  return guarded([&] { return set_threads(decoder, threads); });
}

cobra_status cobra_stream_decoder_clip_count(const cobra_stream_decoder* decoder, uint32_t* count) {
  return guarded([&] { return clip_count(decoder, count); });
}

cobra_status cobra_stream_decoder_clip(const cobra_stream_decoder* decoder, uint32_t index, cobra_clip* clip) {
  return guarded([&] { return copy_clip(decoder, index, clip); });
}

cobra_status cobra_stream_decoder_find_clip(const cobra_stream_decoder* decoder, const char* name, uint32_t* index) {
  return guarded([&] { return find_clip_index(decoder, name, index); });
}

}  // extern "C"
