// One lane of the coefficient stream (coefficient_coder.hpp), coded by the same template both ways: with a
// RangeEncoder it writes the predictors and residuals given, with a RangeDecoder it reads them.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_twins.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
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
      : coder_(coder), plan_(plan), current_(plan.order.size()), previous_(plan.order.size()) {
    prime_by_activity(contexts_, kActivityBounds, kResidualPrior);  // (format 8)
  }

  // An index's predictor and fit scale exponent (neighbour_fit.hpp; as a difference from the lane's previous one).
  void code_index_header(CoefficientPredictor& predictor, int& scale_exponent) {
    if (!coder_.code(predictor_bits_[0], predictor != CoefficientPredictor::kFitted)) {
      predictor = CoefficientPredictor::kFitted;
    } else {
      predictor = coder_.code(predictor_bits_[1], predictor == CoefficientPredictor::kZero) ? CoefficientPredictor::kZero
                                                                                           : CoefficientPredictor::kPlan;
    }
    const int64_t change = code_signed(coder_, exponent_contexts_, int64_t(scale_exponent) - last_exponent_);
    const int64_t e = last_exponent_ + change;
    scale_exponent = int(e > kMaxScaleExponent ? kMaxScaleExponent : e < -kMaxScaleExponent ? -kMaxScaleExponent : e);
    last_exponent_ = scale_exponent;
  }

  // One basis index's residuals in traversal order: read from `residuals` by an encoder, written by a decoder.
  // Twin steps (copy_from[s] != kNoTwin, coefficient_twins.hpp) are not coded: their residual is 0, and for the
  // classes of the steps after them they count as the step they copy.
  void code_residuals(int32_t* residuals, const uint32_t* copy_from) {
    const int32_t* previous = has_previous_ ? previous_.data() : nullptr;
    for (size_t s = 0; s < plan_.order.size(); ++s) {
      const uint32_t v = plan_.order[s];
      if (copy_from[s] != kNoTwin) {
        residuals[s] = 0;
        current_[v] = current_[plan_.order[copy_from[s]]];
        continue;
      }
      const ResidualClasses k = residual_classes(plan_, s, current_.data(), previous);
      const int64_t r =
          code_signed(coder_, contexts_[size_t(k.activity)], sign_contexts_[size_t(k.sign)], residuals[s]);
      // Only a decoder's garbage reaches 2^31; held within +-INT32_MAX so that its magnitude fits too.
      residuals[s] = int32_t(r > INT32_MAX ? INT32_MAX : r < -INT32_MAX ? -INT32_MAX : r);
      current_[v] = residuals[s];
    }
    std::swap(current_, previous_);
    has_previous_ = true;
  }

 private:
  Coder& coder_;
  const TraversalPlan& plan_;
  std::array<IntegerContexts, kActivityClasses> contexts_;
  std::array<AdaptiveBit, kSignClasses> sign_contexts_;
  IntegerContexts exponent_contexts_;
  AdaptiveBit predictor_bits_[2];
  int last_exponent_ = 0;
  std::vector<int32_t> current_, previous_;  // residual per input vertex, this index and the previous
  bool has_previous_ = false;
};

}  // namespace cobra
