// Linear prediction (LPC) of a quantised signal, the comparison predictor of the paper's Table 1: weights fitted by
// least squares on the unquantised samples (sent as float64), prediction in the integer index domain from the
// reconstructed previous samples, rounded. Shared by the basis encoder and decoder.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace cobra {

constexpr double kMaxLpcWeight = 1e6;  // a decoder refuses larger weights (no encoder fit comes near)

// Least-squares weights w_1..w_order minimising sum_j (x_j - sum_t w_t x_{j-t})^2 over each block of `block`
// samples, j >= order.
std::vector<double> fit_lpc_weights(const double* samples, size_t count, size_t block, int order);

// Sample j of a block predicted from those before it (missing history counts as absent terms).
inline int64_t lpc_prediction(const std::vector<double>& weights, const int64_t* samples, int64_t j) {
  double p = 0;
  for (int64_t t = 1; t <= int64_t(weights.size()) && t <= j; ++t) p += weights[size_t(t - 1)] * double(samples[j - t]);
  return int64_t(std::nearbyint(p));
}

}  // namespace cobra
