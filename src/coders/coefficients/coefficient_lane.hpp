// One lane of the coefficient stream (coefficient_coder.hpp), coded by the same template both ways: with a
// RangeEncoder it writes the predictors and residuals given, with a RangeDecoder it reads them.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/residual_model.hpp"

namespace cobra {

// Basis indices [first, end) of lane `lane` of `lanes`.
inline uint32_t lane_first_index(uint32_t lane, uint32_t lanes, uint32_t bases) {
  return uint32_t(uint64_t(lane) * bases / lanes);
}

template <class Coder>
class CoefficientLane {
 public:
  CoefficientLane(Coder& coder, const TraversalPlan& plan)
      : coder_(coder), plan_(plan), magnitudes_(plan.order.size()), previous_(plan.order.size()) {}

  CoefficientPredictor code_predictor(CoefficientPredictor p) {
    if (!coder_.code(predictor_bits_[0], p != CoefficientPredictor::kFitted)) return CoefficientPredictor::kFitted;
    return coder_.code(predictor_bits_[1], p == CoefficientPredictor::kZero) ? CoefficientPredictor::kZero
                                                                               : CoefficientPredictor::kPlan;
  }

  // One basis index's residuals in traversal order: read from `residuals` by an encoder, written by a decoder.
  void code_residuals(int32_t* residuals) {
    const uint32_t* previous = has_previous_ ? previous_.data() : nullptr;
    for (size_t s = 0; s < plan_.order.size(); ++s) {
      const int c = activity_class(plan_, s, magnitudes_.data(), previous);
      const int64_t r = code_residual(coder_, contexts_, c, residuals[s]);
      residuals[s] = int32_t(r > INT32_MAX ? INT32_MAX : r);  // only a decoder's garbage reaches 2^31
      magnitudes_[plan_.order[s]] = uint32_t(r < 0 ? -r : r);
    }
    std::swap(magnitudes_, previous_);
    has_previous_ = true;
  }

 private:
  Coder& coder_;
  const TraversalPlan& plan_;
  ResidualContexts contexts_;
  AdaptiveBit predictor_bits_[2];
  std::vector<uint32_t> magnitudes_, previous_;  // |residual| per input vertex, this index and the previous
  bool has_previous_ = false;
};

}  // namespace cobra
