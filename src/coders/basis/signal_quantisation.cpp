#include "coders/basis/signal_quantisation.hpp"

#include "coders/basis/lpc_predictor.hpp"

namespace cobra {

std::vector<int32_t> signal_residuals(int order, const std::vector<int64_t>& indices, size_t block) {
  switch (order) {
    case 1: return signal_residuals<1>(indices, block);
    case 2: return signal_residuals<2>(indices, block);
    case 3: return signal_residuals<3>(indices, block);
    default: return signal_residuals<4>(indices, block);
  }
}

namespace {

int32_t checked_residual(int64_t r) {
  if (r > INT32_MAX || r < INT32_MIN)
    throw Error(ErrorCode::kInvalidArgument, "basis quantisation step too fine for the range of the basis");
  return int32_t(r);
}

// Inverts a prediction block by block: index = prediction from the indices before it + residual, range-checked.
template <class Predict>
std::vector<int64_t> indices_from_residuals(const int32_t* residuals, size_t count, size_t block, ByteReader& context,
                                            Predict predict) {
  std::vector<int64_t> indices(count);
  for (size_t start = 0; start < count; start += block)
    for (size_t j = 0; j < block; ++j) {
      int64_t v = predict(indices.data() + start, int64_t(j)) + residuals[start + j];
      if (v > kMaxSignalIndex || v < -kMaxSignalIndex) context.fail("basis sample out of range");
      indices[start + j] = v;
    }
  return indices;
}

}  // namespace

std::vector<int32_t> signal_residuals_unpredicted(const std::vector<int64_t>& indices) {
  std::vector<int32_t> residuals(indices.size());
  for (size_t j = 0; j < indices.size(); ++j) residuals[j] = checked_residual(indices[j]);
  return residuals;
}

std::vector<int32_t> lpc_residuals(const std::vector<double>& weights, const std::vector<int64_t>& indices,
                                   size_t block) {
  std::vector<int32_t> residuals(indices.size());
  for (size_t start = 0; start < indices.size(); start += block)
    for (size_t j = 0; j < block; ++j)
      residuals[start + j] =
          checked_residual(indices[start + j] - lpc_prediction(weights, indices.data() + start, int64_t(j)));
  return residuals;
}

std::vector<int64_t> signal_indices_unpredicted(const int32_t* residuals, size_t count) {
  return std::vector<int64_t>(residuals, residuals + count);
}

std::vector<int64_t> lpc_indices(const std::vector<double>& weights, const int32_t* residuals, size_t count,
                                 size_t block, ByteReader& context) {
  // Weights are bounded and indices stay within kMaxSignalIndex, so the prediction is far inside int64.
  return indices_from_residuals(residuals, count, block, context, [&](const int64_t* samples, int64_t j) {
    return lpc_prediction(weights, samples, j);
  });
}

std::vector<int64_t> signal_indices(int order, const int32_t* residuals, size_t count, size_t block,
                                    ByteReader& context) {
  return indices_from_residuals(residuals, count, block, context, [&](const int64_t* samples, int64_t j) {
    return physical_prediction(order, samples, j);
  });
}

}  // namespace cobra
