// Prediction weights fitted on what is already coded (after Váša and Skala's geometry-driven neighbourhood
// predictors, 2010): a vertex's coefficient in basis index i is predicted as a weighted sum of its coded neighbours'
// (the plan's reference vertices, parallelograms' far vertices included, at most kFitNeighbours), with weights fitted
// per vertex by least squares on indices 0..i-1, each index scaled to unit RMS, and a small ridge towards the plain
// mean. Because the decoder has indices 0..i-1 before index i, it fits the same weights: nothing is sent for them.
// Against the parallelogram mean this takes 15-30% off the coefficients of the literature sets.
//
// Determinism: encoder and decoder, native (any clone) and WebAssembly, must get the same weights to the bit. Every
// weight comes out of float arithmetic in one fixed order (lanes of kFitLanes vertices side by side, never a sum
// across lanes, no FMA contraction under ISO C++) and is rounded to kWeightFractionBits before use; the prediction
// itself is integer arithmetic.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

constexpr int kFitNeighbours = 8;
constexpr int kFitLanes = 8;  // traversal steps fitted side by side (SIMD lanes)
constexpr int kWeightFractionBits = 8;

// Per traversal step, the vertices whose coefficients predict it: padded to kFitNeighbours (padding: weight 0).
struct FitNeighbourhoods {
  uint32_t steps = 0;
  std::vector<uint32_t> vertex;  // [step * kFitNeighbours + a]; padding repeats the step's own vertex
  std::vector<uint8_t> count;    // real neighbours per step
};
FitNeighbourhoods fit_neighbourhoods(const TraversalPlan& plan);

// The least-squares statistics of every step (kFitLanes steps per block) and the weights they give.
// Memory: steps x (36 + 8 floats + 8 int32).
class NeighbourFit {
 public:
  NeighbourFit(const TraversalPlan& plan, const FitNeighbourhoods& neighbourhoods);

  // Adds one coded basis index (its value per input vertex) to the statistics of every step, then refits every
  // step's weights. Cost O(V * kFitNeighbours^3 / 6) on up to `threads` threads (the result does not depend on
  // the count).
  void add_index(const int32_t* values, int threads);
  // True once an index was added: until then there are no weights.
  bool fitted() const { return indices_ > 0; }
  // Prediction of step s's vertex from its neighbours' values (same layout as add_index's), unclamped.
  int64_t predict(size_t s, const int32_t* values) const {
    const uint32_t* v = neighbourhoods_.vertex.data() + s * kFitNeighbours;
    const int32_t* w = weights_.data() + s * kFitNeighbours;
    int64_t sum = 0;
    for (int a = 0; a < kFitNeighbours; ++a) sum += int64_t(w[a]) * values[v[a]];
    return (sum + (int64_t(1) << (kWeightFractionBits - 1))) >> kWeightFractionBits;
  }

 private:
  void fit_block(size_t block, const int32_t* values, float scale);

  const TraversalPlan& plan_;
  const FitNeighbourhoods& neighbourhoods_;
  size_t blocks_ = 0;
  // Per block of kFitLanes steps, structure of arrays: [block][entry][lane].
  std::vector<float> gram_;   // lower triangle of the 8 x 8 normal matrix, 36 entries
  std::vector<float> right_;  // right-hand side, 8 entries
  std::vector<int32_t> weights_;  // [step * kFitNeighbours + a], in 2^-kWeightFractionBits
  uint32_t indices_ = 0;
};

}  // namespace cobra
