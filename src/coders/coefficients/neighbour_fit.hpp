// Prediction weights fitted on what is already coded (after Váša and Skala's geometry-driven neighbourhood
// predictors, 2010): a vertex's coefficient in basis index i is predicted as a weighted sum of its coded neighbours'
// (the plan's reference vertices, parallelograms' far vertices included, at most kFitNeighbours), with weights fitted
// per vertex by least squares on indices 0..i-1, each index scaled by 2^(-e/4) (e, sent per index, makes it about
// unit RMS), and a small ridge towards the plain mean. The decoder has indices 0..i-1 of a vertex and its neighbours
// before index i, so it fits the same weights: nothing is sent for them. Against the parallelogram mean this takes
// 15-30% off the coefficients of the literature sets.
//
// Everything here works in traversal-step space: values are held step-major (values[s * stride + i], one step's
// indices side by side), neighbours are earlier steps, and a sentinel step `steps` whose values are 0 pads short
// neighbourhoods. Steps are fitted kFitLanes at a time (a block) through every index before the next block, so a
// block's normal equations stay in L1; a block needs only earlier steps' values at the same and earlier indices.
//
// Determinism: encoder and decoder, native (any clone) and WebAssembly, must get the same weights to the bit. Every
// weight comes out of float arithmetic in one fixed order (lanes side by side, never a sum across lanes, no fused
// multiply-add: -ffp-contract=off, CMakeLists.txt) and is rounded to kWeightFractionBits before use; the prediction
// itself is integer arithmetic.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

constexpr int kFitNeighbours = 6;
constexpr int kWeightFractionBits = 8;
// Steps fitted side by side: four AVX2 registers a quantity, so that four independent chains of the factorisation's
// dependent operations overlap (one register's worth ran 3x slower, bound by latency). The grouping changes no
// result: each lane is computed on its own.
constexpr int kFitLanes = 32;

// Per step, the earlier steps whose values predict it.
struct FitNeighbourhoods {
  uint32_t steps = 0;
  std::vector<uint32_t> step;  // [s * kFitNeighbours + a]; padding: the sentinel step `steps`
  std::vector<uint8_t> count;  // real neighbours per step
  size_t blocks() const { return (size_t(steps) + kFitLanes - 1) / kFitLanes; }
};
// The plan's reference vertices of each step as steps, distinct, in order, at most kFitNeighbours.
FitNeighbourhoods fit_neighbourhoods(const TraversalPlan& plan);

// The scale exponent e of an index (its values in any order): round(4 log2 RMS), within +-kMaxScaleExponent, so
// that 2^(-e/4) scales it to about unit RMS (0 for an all-zero index, which adds nothing whatever its scale).
constexpr int kMaxScaleExponent = 160;
int fit_scale_exponent(const int32_t* values, size_t count, size_t stride);
// 2^(-e/4) in float, exactly the same everywhere.
float fit_scale(int exponent);

// Whether the weights are fitted anew at index i (on indices 0..i-1) or kept from the last index that was: at every
// index below 16, then at every second index in [16, 32), every fourth in [32, 64), and so on. Later indices change
// the weights little, and the solves were a fifth of pjump's open at one per index; this schedule makes 46 of its
// 231 and costs 0.2% of the coefficients' bytes (docs/results/scaling.md).
inline bool refits_at(uint32_t i) {
  int skip = 0;  // log2 of the spacing
  for (uint32_t m = i; m >= 16; m >>= 1) ++skip;
  return (i & ((1u << skip) - 1)) == 0;
}

// The normal equations of one block of steps, index by index. Memory: ~4 KB.
class BlockFit {
 public:
  BlockFit(const FitNeighbourhoods& neighbourhoods, size_t block);

  // Adds index i (values step-major with `stride`, the sentinel step's 0) at `scale`. Cost O(kFitNeighbours^2).
  void add_index(const int32_t* values, size_t stride, uint32_t i, float scale);
  // Weights from the indices added so far (at the indices refits_at() names). Cost O(kFitNeighbours^3 / 6) a step.
  void solve();
  size_t first_step() const { return first_; }
  size_t steps() const { return count_; }
  // Prediction of the block's step first_step() + lane at index i (neighbours' values at i), unclamped.
  int64_t predict(size_t lane, const int32_t* values, size_t stride, uint32_t i) const {
    const uint32_t* n = neighbourhoods_.step.data() + (first_ + lane) * kFitNeighbours;
    int64_t sum = 0;
    for (int a = 0; a < kFitNeighbours; ++a) sum += int64_t(weights_[a][lane]) * values[n[a] * stride + i];
    return (sum + (int64_t(1) << (kWeightFractionBits - 1))) >> kWeightFractionBits;
  }

 private:
  static constexpr int kGramEntries = kFitNeighbours * (kFitNeighbours + 1) / 2;
  const FitNeighbourhoods& neighbourhoods_;
  size_t first_, count_;
  // Structure of arrays, [entry][lane]: the lower triangle of the normal matrix and the right-hand side.
  float gram_[kGramEntries][kFitLanes];
  float right_[kFitNeighbours][kFitLanes];
  int32_t weights_[kFitNeighbours][kFitLanes];  // in 2^-kWeightFractionBits
};

// Between basis-major by input vertex (quantised[i * V + v], the coders' interface) and step-major (values[s * stride
// + i], stride >= N_B; the sentinel step is the caller's), kTransposeSteps steps at a time over every index: a block's
// values stay in cache, where a pass per index touched one value per cache line of the whole step-major array (5% of
// the 1000 x 35k clip's open). The encoder and decoder use the two directions; threads share the blocks.
void to_step_major(const TraversalPlan& plan, const int32_t* quantised, uint32_t bases, int32_t* values, size_t stride,
                   int threads);
void from_step_major(const TraversalPlan& plan, const int32_t* values, size_t stride, uint32_t bases,
                     int32_t* quantised, int threads);

// The plan with its references as steps instead of input vertices, for predictions over step-major values.
TraversalPlan plan_in_steps(const TraversalPlan& plan);

}  // namespace cobra
