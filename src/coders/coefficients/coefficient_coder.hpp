// PCA coefficients: quantised with one step to integers, predicted over the traversal plan in the integer domain,
// one residual stream per basis index (their statistics differ by orders of magnitude), so a decoder can also stop
// after the first K streams.
//
// Stream: f64 step, then N_B residual streams of V symbols each.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr int64_t kMaxCoefficientIndex = int64_t(1) << 30;

// quantised: V x N_B, vertex-major (quantised[v * bases + i]).
// The N_B streams are coded on up to `threads` threads; the bytes do not depend on the count.
void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads = 1);
std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices);

}  // namespace cobra
