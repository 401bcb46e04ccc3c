// Entropy coding of integer residual streams with Draco's rANS symbol coder (within ~0.3% of zero-order entropy).
// A stream is: varint count, then Draco's symbol bitstream (which does not store the count itself).
#pragma once
#include <cstdint>
#include <vector>

#include "common/byte_stream.hpp"

namespace cobra {

void encode_residuals(const std::vector<int32_t>& residuals, ByteWriter& out);
// max_count bounds the allocation by what the caller knows the stream must hold.
std::vector<int32_t> decode_residuals(ByteReader& in, uint64_t max_count);

// Zero-order entropy in bits of a residual sequence: the cost model used for predictor trials.
double zero_order_entropy_bits(const std::vector<int32_t>& residuals);

}  // namespace cobra
