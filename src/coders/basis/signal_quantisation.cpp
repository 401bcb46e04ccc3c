#include "coders/basis/signal_quantisation.hpp"

namespace cobra {

std::vector<int32_t> signal_residuals(int order, const std::vector<int64_t>& indices, size_t block) {
  switch (order) {
    case 1: return signal_residuals<1>(indices, block);
    case 2: return signal_residuals<2>(indices, block);
    case 3: return signal_residuals<3>(indices, block);
    default: return signal_residuals<4>(indices, block);
  }
}

std::vector<int64_t> signal_indices(int order, const int32_t* residuals, size_t count, size_t block,
                                    ByteReader& context) {
  std::vector<int64_t> indices(count);
  for (size_t start = 0; start < count; start += block)
    for (size_t j = 0; j < block; ++j) {
      int64_t v = physical_prediction(order, indices.data() + start, int64_t(j)) + residuals[start + j];
      if (v > kMaxSignalIndex || v < -kMaxSignalIndex) context.fail("basis sample out of range");
      indices[start + j] = v;
    }
  return indices;
}

}  // namespace cobra
