#include "coders/coefficients/neighbour_fit.hpp"

#include <algorithm>
#include <cmath>

#include "common/multiversion.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

constexpr int kGramEntries = kFitNeighbours * (kFitNeighbours + 1) / 2;
// Ridge towards the mean weights, against indices scaled to unit RMS: 3e-4 coded the literature sets smallest of
// 1e-5..1e-2 (within 0.5% of double precision in float).
constexpr float kRidge = 3e-4f;
constexpr int kBlocksPerPiece = 64;  // blocks per piece of parallel work

constexpr int lower(int i, int j) { return i * (i + 1) / 2 + j; }  // j <= i

// One block: adds the index (x: neighbours, y: the vertex, already scaled, zero where padded) to the normal
// equations, then solves them by LDL^T, lane by lane side by side, and rounds the weights.
COBRA_MULTIVERSIONED
void accumulate_and_solve(float* gram, float* right, const float (&x)[kFitNeighbours][kFitLanes],
                          const float (&y)[kFitLanes], float (&w)[kFitNeighbours][kFitLanes]) {
  for (int i = 0; i < kFitNeighbours; ++i) {
    for (int j = 0; j <= i; ++j) {
      float* g = gram + lower(i, j) * kFitLanes;
      for (int l = 0; l < kFitLanes; ++l) g[l] += x[i][l] * x[j][l];
    }
    float* r = right + i * kFitLanes;
    for (int l = 0; l < kFitLanes; ++l) r[l] += x[i][l] * y[l];
  }
  // A = L D L^T with unit lower L; LD holds L * D (column by column) to spare multiplications.
  float L[kGramEntries][kFitLanes], LD[kGramEntries][kFitLanes], D[kFitNeighbours][kFitLanes];
  for (int j = 0; j < kFitNeighbours; ++j) {
    float d[kFitLanes];
    for (int l = 0; l < kFitLanes; ++l) d[l] = gram[lower(j, j) * kFitLanes + l];
    for (int k = 0; k < j; ++k)
      for (int l = 0; l < kFitLanes; ++l) d[l] -= L[lower(j, k)][l] * LD[lower(j, k)][l];
    // The pivots are at least the ridge in exact arithmetic; rounding must not make them smaller.
    for (int l = 0; l < kFitLanes; ++l) D[j][l] = d[l] >= kRidge ? d[l] : kRidge;
    for (int i = j + 1; i < kFitNeighbours; ++i) {
      float t[kFitLanes];
      for (int l = 0; l < kFitLanes; ++l) t[l] = gram[lower(i, j) * kFitLanes + l];
      for (int k = 0; k < j; ++k)
        for (int l = 0; l < kFitLanes; ++l) t[l] -= L[lower(i, k)][l] * LD[lower(j, k)][l];
      for (int l = 0; l < kFitLanes; ++l) {
        LD[lower(i, j)][l] = t[l];
        L[lower(i, j)][l] = t[l] / D[j][l];
      }
    }
  }
  float z[kFitNeighbours][kFitLanes];
  for (int i = 0; i < kFitNeighbours; ++i) {
    for (int l = 0; l < kFitLanes; ++l) z[i][l] = right[i * kFitLanes + l];
    for (int k = 0; k < i; ++k)
      for (int l = 0; l < kFitLanes; ++l) z[i][l] -= L[lower(i, k)][l] * z[k][l];
  }
  for (int i = kFitNeighbours - 1; i >= 0; --i) {
    for (int l = 0; l < kFitLanes; ++l) w[i][l] = z[i][l] / D[i][l];
    for (int k = i + 1; k < kFitNeighbours; ++k)
      for (int l = 0; l < kFitLanes; ++l) w[i][l] -= L[lower(k, i)][l] * w[k][l];
  }
}

// w in units of 2^-kWeightFractionBits, rounded half away from zero, within +-2^15 (NaN, which a pathological
// input could make, becomes the lower bound).
int32_t rounded_weight(float w) {
  float t = w * float(1 << kWeightFractionBits);
  if (!(t > -32767.0f)) t = -32767.0f;
  if (!(t < 32767.0f)) t = 32767.0f;
  return int32_t(t + (t >= 0 ? 0.5f : -0.5f));
}

}  // namespace

FitNeighbourhoods fit_neighbourhoods(const TraversalPlan& plan) {
  FitNeighbourhoods n;
  n.steps = uint32_t(plan.order.size());
  n.vertex.resize(size_t(n.steps) * kFitNeighbours);
  n.count.resize(n.steps);
  for (size_t s = 0; s < n.steps; ++s) {
    uint32_t* out = n.vertex.data() + s * kFitNeighbours;
    int k = 0;
    for (uint32_t r = plan.ref_begin[s]; r < plan.ref_begin[s + 1] && k < kFitNeighbours; ++r) {
      const uint32_t u = plan.refs[r];
      if (std::find(out, out + k, u) == out + k) out[k++] = u;
    }
    n.count[s] = uint8_t(k);
    for (int a = k; a < kFitNeighbours; ++a) out[a] = plan.order[s];
  }
  return n;
}

NeighbourFit::NeighbourFit(const TraversalPlan& plan, const FitNeighbourhoods& neighbourhoods)
    : plan_(plan), neighbourhoods_(neighbourhoods) {
  blocks_ = (size_t(neighbourhoods.steps) + kFitLanes - 1) / kFitLanes;
  gram_.assign(blocks_ * kGramEntries * kFitLanes, 0.0f);
  right_.assign(blocks_ * kFitNeighbours * kFitLanes, 0.0f);
  weights_.assign(size_t(neighbourhoods.steps) * kFitNeighbours, 0);
  for (size_t b = 0; b < blocks_; ++b)
    for (int l = 0; l < kFitLanes; ++l) {
      const size_t s = b * kFitLanes + size_t(l);
      for (int i = 0; i < kFitNeighbours; ++i) gram_[(b * kGramEntries + size_t(lower(i, i))) * kFitLanes + l] = kRidge;
      const int k = s < neighbourhoods.steps ? neighbourhoods.count[s] : 0;
      for (int a = 0; a < k; ++a) right_[(b * kFitNeighbours + size_t(a)) * kFitLanes + l] = kRidge / float(k);
    }
}

void NeighbourFit::fit_block(size_t block, const int32_t* values, float scale) {
  float x[kFitNeighbours][kFitLanes], y[kFitLanes], w[kFitNeighbours][kFitLanes];
  for (int l = 0; l < kFitLanes; ++l) {
    const size_t s = block * kFitLanes + size_t(l);
    const bool real = s < neighbourhoods_.steps;
    const int k = real ? neighbourhoods_.count[s] : 0;
    const uint32_t* v = neighbourhoods_.vertex.data() + (real ? s : 0) * kFitNeighbours;
    for (int a = 0; a < kFitNeighbours; ++a) x[a][l] = a < k ? float(values[v[a]]) * scale : 0.0f;
    y[l] = real ? float(values[plan_.order[s]]) * scale : 0.0f;
  }
  accumulate_and_solve(gram_.data() + block * kGramEntries * kFitLanes, right_.data() + block * kFitNeighbours * kFitLanes,
                       x, y, w);
  for (int l = 0; l < kFitLanes; ++l) {
    const size_t s = block * kFitLanes + size_t(l);
    if (s >= neighbourhoods_.steps) break;
    int32_t* out = weights_.data() + s * kFitNeighbours;
    const int k = neighbourhoods_.count[s];
    for (int a = 0; a < kFitNeighbours; ++a) out[a] = a < k ? rounded_weight(w[a][l]) : 0;
  }
}

void NeighbourFit::add_index(const int32_t* values, int threads) {
  // Unit RMS over the index's values (a sum in one fixed order); an all-zero index adds nothing.
  const uint32_t vertices = uint32_t(plan_.order.size());
  double squares = 0;
  for (uint32_t v = 0; v < vertices; ++v) squares += double(values[v]) * double(values[v]);
  const float scale = squares > 0 ? float(1.0 / std::sqrt(squares / vertices)) : 0.0f;
  const int64_t pieces = int64_t((blocks_ + kBlocksPerPiece - 1) / kBlocksPerPiece);
  parallel_for(pieces, threads, [&](int64_t piece) {
    const size_t end = std::min(blocks_, size_t(piece + 1) * kBlocksPerPiece);
    for (size_t b = size_t(piece) * kBlocksPerPiece; b < end; ++b) fit_block(b, values, scale);
  });
  ++indices_;
}

}  // namespace cobra
