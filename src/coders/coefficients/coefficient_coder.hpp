// PCA coefficients: quantised with one step to integers, predicted over the traversal plan in the integer domain,
// each residual coded in the stream of its context (residual_context.hpp: how large the residuals around it were).
// On chickenCrossing at KG 0.3 six context streams pooled over all basis indices take 9% less than one stream per
// basis index: the per-index tables cost more than the index tells, the neighbourhood tells more.
//
// Stream (after the caller's f64 step): kResidualContexts residual streams, N_B * V symbols in all, read basis index
// by basis index in traversal order.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr int64_t kMaxCoefficientIndex = int64_t(1) << 30;

// quantised: N_B x V, basis-major (quantised[i * V + v]): the traversal of one basis index reads and writes one
// contiguous row (V x 4 bytes, in L2), not one value per cache line.
// Residuals are computed on up to `threads` threads; the bytes do not depend on the count.
void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads = 1);
std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices);

}  // namespace cobra
