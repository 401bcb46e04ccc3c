// The physical predictors of COBRA (paper Eq. 11-15), integer weights so encoder and decoder agree exactly:
//   order 1: v1   order 2: 2v1 - v2   order 3: 3v1 - 3v2 + v3   order 4: 4v1 - 6v2 + 4v3 - v4
// (v1 is the previous sample). Shared by the basis encoder and decoder.
#pragma once
#include <cstdint>

namespace cobra {

constexpr int kMinPredictorOrder = 1;
constexpr int kMaxPredictorOrder = 4;

// Predicts sample j of `samples` from the up to Order samples before it; the first samples of a block use the
// highest order their history allows (sample 0 is predicted as 0).
template <int Order>
inline int64_t physical_prediction(const int64_t* samples, int64_t j) {
  static_assert(Order >= 1 && Order <= 4, "physical predictors have order 1 to 4");
  const int64_t available = j < Order ? j : Order;
  const int64_t* s = samples + j;
  switch (available) {
    case 0: return 0;
    case 1: return s[-1];
    case 2: return 2 * s[-1] - s[-2];
    case 3: return 3 * s[-1] - 3 * s[-2] + s[-3];
    default: return 4 * s[-1] - 6 * s[-2] + 4 * s[-3] - s[-4];
  }
}

inline int64_t physical_prediction(int order, const int64_t* samples, int64_t j) {
  switch (order) {
    case 1: return physical_prediction<1>(samples, j);
    case 2: return physical_prediction<2>(samples, j);
    case 3: return physical_prediction<3>(samples, j);
    default: return physical_prediction<4>(samples, j);
  }
}

}  // namespace cobra
