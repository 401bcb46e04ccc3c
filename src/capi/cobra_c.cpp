// The C ABI: a thin layer over the C++ API that turns exceptions into status codes and a per-thread message.
#include "cobra/cobra.h"

#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "cobra/cobra.hpp"

struct cobra_decoder {
  cobra::Decoder decoder;
};

struct cobra_stream_decoder {
  cobra::StreamingDecoder decoder;
};

namespace {

thread_local std::string last_error;

cobra_status status_of(cobra::ErrorCode code) {
  switch (code) {
    case cobra::ErrorCode::kOk: return COBRA_OK;
    case cobra::ErrorCode::kInvalidArgument: return COBRA_ERROR_INVALID_ARGUMENT;
    case cobra::ErrorCode::kIo: return COBRA_ERROR_IO;
    case cobra::ErrorCode::kBadInput: return COBRA_ERROR_BAD_INPUT;
    case cobra::ErrorCode::kNotCobra: return COBRA_ERROR_NOT_COBRA;
    case cobra::ErrorCode::kUnsupportedVersion: return COBRA_ERROR_UNSUPPORTED_VERSION;
    case cobra::ErrorCode::kCorrupt: return COBRA_ERROR_CORRUPT;
    case cobra::ErrorCode::kLimit: return COBRA_ERROR_LIMIT;
    case cobra::ErrorCode::kInternal: return COBRA_ERROR_INTERNAL;
  }
  return COBRA_ERROR_INTERNAL;
}

cobra_status fail(cobra_status status, const std::string& message) {
  last_error = message;
  return status;
}

// Runs body, mapping every exception to a status; nothing escapes into C.
template <typename Body>
cobra_status guarded(Body&& body) {
  try {
    return body();
  } catch (const cobra::Error& e) {
    return fail(status_of(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return fail(COBRA_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(COBRA_ERROR_INTERNAL, e.what());
  } catch (...) {
    return fail(COBRA_ERROR_INTERNAL, "unknown exception");
  }
}

cobra_status need(bool ok, const char* what) {
  return ok ? COBRA_OK : fail(COBRA_ERROR_INVALID_ARGUMENT, what);
}


// The calls both decoder handles answer alike; Handle is cobra_decoder or cobra_stream_decoder (const or not).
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

}  // namespace

extern "C" {

unsigned cobra_version(void) { return COBRA_VERSION_NUMBER; }
const char* cobra_version_string(void) { return cobra::version_string(); }

const char* cobra_status_name(cobra_status status) {
  switch (status) {
    case COBRA_OK: return "ok";
    case COBRA_ERROR_OUT_OF_MEMORY: return "out of memory";
    default:
      if (status > COBRA_OK && status <= COBRA_ERROR_INTERNAL) return cobra::error_code_name(cobra::ErrorCode(status));
      return "unknown status";
  }
}

const char* cobra_last_error(void) { return last_error.c_str(); }
void cobra_free(void* pointer) { std::free(pointer); }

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
}

cobra_status cobra_encode(const float* positions, uint32_t frames, uint32_t vertices, const uint32_t* triangles,
                          uint32_t triangle_count, const cobra_encode_options* options, uint8_t** stream,
                          size_t* stream_size, cobra_encode_report* report) {
  return guarded([&] {
    if (cobra_status s = need(positions && stream && stream_size, "positions, stream and stream_size are required"))
      return s;
    if (cobra_status s = need(triangles || triangle_count == 0, "triangles is NULL but triangle_count is not 0"))
      return s;
    cobra::Animation a;
    a.frames = frames;
    a.vertices = vertices;
    a.positions.assign(positions, positions + size_t(frames) * vertices * 3);
    a.triangles.resize(triangle_count);
    if (triangle_count) std::memcpy(a.triangles.data(), triangles, size_t(triangle_count) * 3 * sizeof(uint32_t));
    cobra::EncodeOptions o;
    if (options) {
      if (options->struct_size < sizeof(cobra_encode_options))
        return fail(COBRA_ERROR_INVALID_ARGUMENT, "options were not set up by cobra_encode_options_init");
      o.target_kg = options->target_kg;
      o.target_max_error = options->target_max_error;
      o.target_bpfv = options->target_bpfv;
      o.target_bytes = options->target_bytes;
      o.bases = options->bases;
      o.coefficient_step = options->coefficient_step;
      o.basis_step = options->basis_step;
    }
    cobra::EncodeReport r;
    std::vector<uint8_t> bytes = cobra::encode(a, o, &r);
    uint8_t* out = static_cast<uint8_t*>(std::malloc(bytes.size()));
    if (!out) return fail(COBRA_ERROR_OUT_OF_MEMORY, "out of memory for the stream");
    std::memcpy(out, bytes.data(), bytes.size());
    *stream = out;
    *stream_size = bytes.size();
    if (report) {
      report->bytes = r.total_bytes;
      report->bpfv = r.bpfv;
      report->kg_error = r.kg_error;
      report->max_error = r.max_error;
      report->bases = r.bases;
      report->coefficient_step = r.coefficient_step;
      report->basis_step = r.basis_step;
    }
    return COBRA_OK;
  });
}

cobra_status cobra_decoder_open(const uint8_t* data, size_t size, cobra_decoder** decoder) {
  return guarded([&] {
    if (cobra_status s = need(decoder && (data || size == 0), "data and decoder are required")) return s;
    *decoder = nullptr;
    *decoder = new cobra_decoder{cobra::Decoder(data, size)};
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

cobra_status cobra_stream_decoder_set_threads(cobra_stream_decoder* decoder, int threads) {
  return guarded([&] { return set_threads(decoder, threads); });
}

}  // extern "C"
