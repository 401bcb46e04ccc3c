#include "coders/coefficients/neighbour_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/multiversion.hpp"
#include "common/parallel.hpp"

// Loops over the neighbours fully unrolled natively (index arithmetic was most of the instructions); not in
// WebAssembly, where unrolling made the module 4% larger and opened streams no faster. It changes no result.
#if defined(__EMSCRIPTEN__)
#define COBRA_UNROLL
#else
#define COBRA_UNROLL _Pragma("GCC unroll 8")
#endif

namespace cobra {
namespace {

// Ridge towards the mean weights, against indices scaled to about unit RMS: 3e-4 coded the literature sets smallest
// of 1e-5..1e-2 (within 0.5% of double precision in float).
constexpr float kRidge = 3e-4f;
constexpr int kGramEntries = kFitNeighbours * (kFitNeighbours + 1) / 2;

constexpr int lower(int i, int j) { return i * (i + 1) / 2 + j; }  // j <= i

// take ? a : b on the bits, so that loops over lanes vectorise: GCC keeps a float ?: as a compare and branch per
// lane (IEEE exceptions), which took most of solve_lanes' time.
inline float select(bool take, float a, float b) {
  uint32_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  const uint32_t mask = 0u - uint32_t(take);
  const uint32_t bits = (ia & mask) | (ib & ~mask);
  float out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}

COBRA_MULTIVERSIONED
void accumulate(float (&gram)[kGramEntries][kFitLanes], float (&right)[kFitNeighbours][kFitLanes],
                const float (&x)[kFitNeighbours][kFitLanes], const float (&y)[kFitLanes]) {
COBRA_UNROLL
  for (int i = 0; i < kFitNeighbours; ++i) {
COBRA_UNROLL
    for (int j = 0; j <= i; ++j)
      for (int l = 0; l < kFitLanes; ++l) gram[lower(i, j)][l] += x[i][l] * x[j][l];
    for (int l = 0; l < kFitLanes; ++l) right[i][l] += x[i][l] * y[l];
  }
}

// Solves gram w = right by LDL^T, lane by lane side by side, and rounds the weights.
COBRA_MULTIVERSIONED
void solve_lanes(const float (&gram)[kGramEntries][kFitLanes], const float (&right)[kFitNeighbours][kFitLanes],
                 int32_t (&weights)[kFitNeighbours][kFitLanes]) {
  // Unit lower L; LD holds L * D (column by column) to spare multiplications, R = 1 / D (one division a pivot).
  float L[kGramEntries][kFitLanes], LD[kGramEntries][kFitLanes], R[kFitNeighbours][kFitLanes];
COBRA_UNROLL
  for (int j = 0; j < kFitNeighbours; ++j) {
    float d[kFitLanes];
    for (int l = 0; l < kFitLanes; ++l) d[l] = gram[lower(j, j)][l];
COBRA_UNROLL
    for (int k = 0; k < j; ++k)
      for (int l = 0; l < kFitLanes; ++l) d[l] -= L[lower(j, k)][l] * LD[lower(j, k)][l];
    // The pivots are at least the ridge in exact arithmetic; rounding must not make them smaller.
    for (int l = 0; l < kFitLanes; ++l) R[j][l] = 1.0f / select(d[l] >= kRidge, d[l], kRidge);
COBRA_UNROLL
    for (int i = j + 1; i < kFitNeighbours; ++i) {
      float t[kFitLanes];
      for (int l = 0; l < kFitLanes; ++l) t[l] = gram[lower(i, j)][l];
COBRA_UNROLL
      for (int k = 0; k < j; ++k)
        for (int l = 0; l < kFitLanes; ++l) t[l] -= L[lower(i, k)][l] * LD[lower(j, k)][l];
      for (int l = 0; l < kFitLanes; ++l) {
        LD[lower(i, j)][l] = t[l];
        L[lower(i, j)][l] = t[l] * R[j][l];
      }
    }
  }
  float z[kFitNeighbours][kFitLanes];
COBRA_UNROLL
  for (int i = 0; i < kFitNeighbours; ++i) {
    for (int l = 0; l < kFitLanes; ++l) z[i][l] = right[i][l];
COBRA_UNROLL
    for (int k = 0; k < i; ++k)
      for (int l = 0; l < kFitLanes; ++l) z[i][l] -= L[lower(i, k)][l] * z[k][l];
  }
  float w[kFitNeighbours][kFitLanes];
COBRA_UNROLL
  for (int i = kFitNeighbours - 1; i >= 0; --i) {
    for (int l = 0; l < kFitLanes; ++l) w[i][l] = z[i][l] * R[i][l];
COBRA_UNROLL
    for (int k = i + 1; k < kFitNeighbours; ++k)
      for (int l = 0; l < kFitLanes; ++l) w[i][l] -= L[lower(k, i)][l] * w[k][l];
  }
  // In units of 2^-kWeightFractionBits, rounded half away from zero, within +-2^15 (NaN, which a pathological
  // input could make, becomes the lower bound).
  for (int a = 0; a < kFitNeighbours; ++a)
    for (int l = 0; l < kFitLanes; ++l) {
      float t = w[a][l] * float(1 << kWeightFractionBits);
      t = select(t > -32767.0f, t, -32767.0f);
      t = select(t < 32767.0f, t, 32767.0f);
      weights[a][l] = int32_t(t + select(t >= 0, 0.5f, -0.5f));
    }
}

// The traversal step at which each input vertex is coded.
std::vector<uint32_t> steps_of_vertices(const TraversalPlan& plan) {
  std::vector<uint32_t> step_of(plan.order.size());
  for (size_t s = 0; s < plan.order.size(); ++s) step_of[plan.order[s]] = uint32_t(s);
  return step_of;
}

}  // namespace

FitNeighbourhoods fit_neighbourhoods(const TraversalPlan& plan) {
  FitNeighbourhoods n;
  n.steps = uint32_t(plan.order.size());
  const std::vector<uint32_t> step_of = steps_of_vertices(plan);
  n.step.resize(size_t(n.steps) * kFitNeighbours);
  n.count.resize(n.steps);
  for (size_t s = 0; s < n.steps; ++s) {
    uint32_t* out = n.step.data() + s * kFitNeighbours;
    int k = 0;
    for (uint32_t r = plan.ref_begin[s]; r < plan.ref_begin[s + 1] && k < kFitNeighbours; ++r) {
      const uint32_t u = step_of[plan.refs[r]];
      if (std::find(out, out + k, u) == out + k) out[k++] = u;
    }
    n.count[s] = uint8_t(k);
    for (int a = k; a < kFitNeighbours; ++a) out[a] = n.steps;
  }
  return n;
}

namespace {
constexpr size_t kTransposeSteps = 64;

// copy(s, i) for every step and index, a block of kTransposeSteps steps per piece, all indices within it.
template <class Copy>
void for_step_blocks(size_t steps, uint32_t bases, int threads, Copy copy) {
  parallel_for(int64_t((steps + kTransposeSteps - 1) / kTransposeSteps), threads, [&](int64_t block) {
    const size_t first = size_t(block) * kTransposeSteps, end = std::min(steps, first + kTransposeSteps);
    for (uint32_t i = 0; i < bases; ++i)
      for (size_t s = first; s < end; ++s) copy(s, i);
  });
}
}  // namespace

void to_step_major(const TraversalPlan& plan, const int32_t* quantised, uint32_t bases, int32_t* values, size_t stride,
                   int threads) {
  const size_t steps = plan.order.size();
  for_step_blocks(steps, bases, threads,
                  [&](size_t s, uint32_t i) { values[s * stride + i] = quantised[size_t(i) * steps + plan.order[s]]; });
}

void from_step_major(const TraversalPlan& plan, const int32_t* values, size_t stride, uint32_t bases,
                     int32_t* quantised, int threads) {
  const size_t steps = plan.order.size();
  for_step_blocks(steps, bases, threads,
                  [&](size_t s, uint32_t i) { quantised[size_t(i) * steps + plan.order[s]] = values[s * stride + i]; });
}

TraversalPlan plan_in_steps(const TraversalPlan& plan) {
  const std::vector<uint32_t> step_of = steps_of_vertices(plan);
  TraversalPlan p;  // the mesh is not needed in steps
  p.kind = plan.kind;
  p.ref_begin = plan.ref_begin;
  p.refs.reserve(plan.refs.size());
  for (uint32_t r : plan.refs) p.refs.push_back(step_of[r]);
  p.order.resize(plan.order.size());
  for (size_t s = 0; s < p.order.size(); ++s) p.order[s] = uint32_t(s);
  return p;
}

int fit_scale_exponent(const int32_t* values, size_t count, size_t stride) {
  double squares = 0;
  for (size_t k = 0; k < count; ++k) squares += double(values[k * stride]) * double(values[k * stride]);
  if (squares == 0) return 0;
  const double e = std::round(2.0 * std::log2(squares / double(count)));  // 4 log2 RMS
  return int(std::max(-double(kMaxScaleExponent), std::min(double(kMaxScaleExponent), e)));
}

float fit_scale(int exponent) {
  static const float kQuarterPowers[4] = {1.0f, 0.840896415f, 0.707106781f, 0.594603558f};  // 2^(-k/4)
  const int whole = exponent >= 0 ? exponent / 4 : -((-exponent + 3) / 4);  // floor(e / 4)
  return std::ldexp(kQuarterPowers[exponent - 4 * whole], -whole);
}

BlockFit::BlockFit(const FitNeighbourhoods& neighbourhoods, size_t block)
    : neighbourhoods_(neighbourhoods), first_(block * kFitLanes),
      count_(std::min<size_t>(kFitLanes, neighbourhoods.steps - block * kFitLanes)) {
  for (auto& entry : gram_) std::fill(std::begin(entry), std::end(entry), 0.0f);
  for (auto& entry : right_) std::fill(std::begin(entry), std::end(entry), 0.0f);
  for (size_t l = 0; l < kFitLanes; ++l) {
    for (int i = 0; i < kFitNeighbours; ++i) gram_[lower(i, i)][l] = kRidge;
    const int k = l < count_ ? neighbourhoods.count[first_ + l] : 0;
    for (int a = 0; a < k; ++a) right_[a][l] = kRidge / float(k);
  }
  for (auto& entry : weights_) std::fill(std::begin(entry), std::end(entry), 0);
}

void BlockFit::add_index(const int32_t* values, size_t stride, uint32_t i, float scale) {
  float x[kFitNeighbours][kFitLanes], y[kFitLanes];
  const uint32_t sentinel = neighbourhoods_.steps;
  for (size_t l = 0; l < kFitLanes; ++l) {
    const bool real = l < count_;
    const uint32_t* n = neighbourhoods_.step.data() + (first_ + (real ? l : 0)) * kFitNeighbours;
    for (int a = 0; a < kFitNeighbours; ++a) x[a][l] = float(values[(real ? n[a] : sentinel) * stride + i]) * scale;
    y[l] = float(values[(real ? first_ + l : sentinel) * stride + i]) * scale;
  }
  accumulate(gram_, right_, x, y);
}

void BlockFit::solve() {
  // Padding gets weight 0 by itself: its row and column of the normal matrix are the ridge alone and its
  // right-hand side 0, so every operation on it gives exactly 0.
  solve_lanes(gram_, right_, weights_);
}

}  // namespace cobra
