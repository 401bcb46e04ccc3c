// The C ABI's encoder: cobra_encode over cobra::encode.
#include <cstdlib>
#include <cstring>

#include "capi/c_status.hpp"
#include "cobra/cobra.h"
#include "cobra/encoder.hpp"

using cobra::capi::fail;
using cobra::capi::guarded;
using cobra::capi::need;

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

}  // extern "C"
