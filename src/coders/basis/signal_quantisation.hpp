// A basis vector or the means vector, read as three 1-D signals of F samples (x, y, z blocks), quantised with one step
// and predicted within each block by a physical predictor on the integer indices (value = index * step).
// Shared by the basis encoder and decoder so the two cannot drift apart.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "coders/basis/physical_predictor.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr int64_t kMaxSignalIndex = int64_t(1) << 40;  // keeps order-4 predictions far from int64 overflow

// Residuals of already-quantised indices under one predictor order, blocks of `block` samples.
template <int Order>
std::vector<int32_t> signal_residuals(const std::vector<int64_t>& indices, size_t block) {
  std::vector<int32_t> residuals(indices.size());
  for (size_t start = 0; start < indices.size(); start += block)
    for (size_t j = 0; j < block; ++j) {
      int64_t r = indices[start + j] - physical_prediction<Order>(indices.data() + start, int64_t(j));
      if (r > INT32_MAX || r < INT32_MIN)
        throw Error(ErrorCode::kInvalidArgument, "basis quantisation step too fine for the range of the basis");
      residuals[start + j] = int32_t(r);
    }
  return residuals;
}

std::vector<int32_t> signal_residuals(int order, const std::vector<int64_t>& indices, size_t block);
// Without prediction (the residual is the index), and with LPC weights (lpc_predictor.hpp).
std::vector<int32_t> signal_residuals_unpredicted(const std::vector<int64_t>& indices);
std::vector<int32_t> lpc_residuals(const std::vector<double>& weights, const std::vector<int64_t>& indices, size_t block);

// Inverse of signal_residuals; throws kCorrupt when an index leaves the range an encoder can produce.
std::vector<int64_t> signal_indices(int order, const int32_t* residuals, size_t count, size_t block, ByteReader& context);
std::vector<int64_t> signal_indices_unpredicted(const int32_t* residuals, size_t count);
std::vector<int64_t> lpc_indices(const std::vector<double>& weights, const int32_t* residuals, size_t count,
                                 size_t block, ByteReader& context);

}  // namespace cobra
