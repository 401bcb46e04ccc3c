#include "coders/entropy/symbol_coder.hpp"

#include <draco/compression/entropy/symbol_decoding.h>
#include <draco/compression/entropy/symbol_encoding.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/encoder_buffer.h>
#include <draco/compression/config/compression_shared.h>

#include <algorithm>
#include <cmath>

#include "common/zigzag.hpp"

namespace cobra {

namespace {

// Draco's symbol coder fails on symbols of 2^31 and above and sizes its tables by the largest symbol (2^24 took
// seconds): rare large values travel as an escape symbol plus a varint.
constexpr uint32_t kEscapeSymbol = 1u << 16;

}  // namespace

void encode_residuals(const std::vector<int32_t>& residuals, ByteWriter& out) {
  out.put_varint(residuals.size());
  if (residuals.empty()) return;
  std::vector<uint32_t> symbols(residuals.size());
  std::vector<uint32_t> escaped;
  for (size_t i = 0; i < residuals.size(); ++i) {
    uint32_t u = zigzag_encode(residuals[i]);
    if (u >= kEscapeSymbol) {
      escaped.push_back(u);
      u = kEscapeSymbol;
    }
    symbols[i] = u;
  }
  out.put_varint(escaped.size());
  for (uint32_t u : escaped) out.put_varint(u);
  draco::EncoderBuffer buffer;
  if (!draco::EncodeSymbols(symbols.data(), int(symbols.size()), 1, nullptr, &buffer))
    throw Error(ErrorCode::kInternal, "rANS symbol encoding failed");
  out.put_varint(buffer.size());
  out.put_bytes(reinterpret_cast<const uint8_t*>(buffer.data()), buffer.size());
}

std::vector<int32_t> decode_residuals(ByteReader& in, uint64_t max_count) {
  uint64_t count = in.get_count(max_count, "residual count");
  std::vector<int32_t> residuals(static_cast<size_t>(count));
  if (count == 0) return residuals;
  std::vector<uint32_t> escaped(static_cast<size_t>(in.get_count(count, "escaped residual count")));
  for (uint32_t& u : escaped) {
    uint64_t v = in.get_varint();
    if (v < kEscapeSymbol || v > UINT32_MAX) in.fail("escaped residual out of range");
    u = uint32_t(v);
  }
  uint64_t bytes = in.get_count(in.remaining(), "residual stream length");
  const uint8_t* data = in.get_bytes(size_t(bytes));
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size_t(bytes), draco::kDracoMeshBitstreamVersion);
  std::vector<uint32_t> symbols(static_cast<size_t>(count));
  bool decoded = false;
  try {
    decoded = draco::DecodeSymbols(uint32_t(count), 1, &buffer, symbols.data());
  } catch (const std::exception&) {  // Draco sizes vectors from the stream: garbage can throw length_error
  }
  if (!decoded) in.fail("rANS residual stream is invalid");
  size_t next_escape = 0;
  for (size_t i = 0; i < symbols.size(); ++i) {
    uint32_t u = symbols[i];
    if (u == kEscapeSymbol) {
      if (next_escape == escaped.size()) in.fail("more escape symbols than escaped residuals");
      u = escaped[next_escape++];
    } else if (u > kEscapeSymbol) {
      in.fail("residual symbol out of range");
    }
    residuals[i] = zigzag_decode(u);
  }
  if (next_escape != escaped.size()) in.fail("unused escaped residuals");
  return residuals;
}

double zero_order_entropy_bits(const std::vector<int32_t>& residuals) {
  // Counted in order of value, so the sum is the same with every standard library (a hash map's order is not):
  // in an array when the values span little (the usual case, and faster than hashing), else by sorting a copy.
  if (residuals.empty()) return 0;
  const auto [low, high] = std::minmax_element(residuals.begin(), residuals.end());
  const double n = double(residuals.size());
  double bits = 0;
  const auto add = [&](double count) { bits -= count * std::log2(count / n); };
  const int64_t span = int64_t(*high) - int64_t(*low) + 1;
  if (span <= int64_t(1) << 16) {
    std::vector<uint32_t> counts(size_t(span), 0);
    for (int32_t r : residuals) ++counts[size_t(int64_t(r) - *low)];
    for (uint32_t c : counts)
      if (c) add(double(c));
    return bits;
  }
  std::vector<int32_t> sorted = residuals;
  std::sort(sorted.begin(), sorted.end());
  for (size_t first = 0; first < sorted.size();) {
    size_t end = first + 1;
    while (end < sorted.size() && sorted[end] == sorted[first]) ++end;
    add(double(end - first));
    first = end;
  }
  return bits;
}

}  // namespace cobra
