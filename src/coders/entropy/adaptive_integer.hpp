// Integers as binary decisions in adaptive contexts, for the range coder (range_coder.hpp). One template serves
// encoder and decoder (with a RangeEncoder it codes the value given, with a RangeDecoder it returns the one read), so
// the two cannot drift apart.
//   zero?  -> [sign, if signed: a raw bit or a decision] -> magnitude above 1? -> magnitude - 1 as Elias-gamma: its
//   bit length in unary, each position a context, the bit below the leading one a context per length, the rest raw.
// Small values cost what their learnt probabilities say; large ones about 2 log2 of their magnitude, and no table is
// sent (on a stream of a few thousand values a static coder's tables are 10-15% of it).
#pragma once
#include <array>
#include <cstdint>

#include "coders/entropy/range_coder.hpp"

namespace cobra {

constexpr int kLengthContexts = 20;  // bit lengths from 20 on share the last context

// The adaptive contexts of one kind of integer.
struct IntegerContexts {
  AdaptiveBit nonzero, above_one;
  std::array<AdaptiveBit, kLengthContexts> length, below_leading;
};

// Primes `k` for magnitudes distributed geometrically with mean `mean` (P(m) proportional to t^m, t = mean / (1 +
// mean)), as if `seen` decisions had been made in each context: what a class of contexts is expected to hold before
// it has learnt (a short clip's contexts see a few hundred decisions each). Basic arithmetic only, so that every
// platform computes the same probabilities.
inline void prime_geometric(IntegerContexts& k, double mean, uint16_t seen) {
  const double t = mean / (1 + mean);
  auto set = [&](AdaptiveBit& bit, double p_zero) { bit.prime(uint32_t(p_zero * 65536 + 0.5), seen); };
  set(k.nonzero, 1 - t);
  set(k.above_one, 1 - t);
  // Magnitude m >= 2: rest = m - 1 has P(rest >= x) = t^(x - 1), so its bit length n is reached with
  // P(rest >= 2^n) and stops there with 1 - t^(2^n); the bit below the leading one is 0 with 1 / (1 + t^(2^(n-1))).
  double t_half = t, t_power = t * t;  // t^(2^(n-1)), t^(2^n) for n = 1
  set(k.length[0], 1 - t);
  for (int n = 1; n < kLengthContexts; ++n) {
    set(k.length[size_t(n)], 1 - t_power);
    set(k.below_leading[size_t(n)], 1 / (1 + t_half));
    t_half = t_power;
    t_power *= t_power;
  }
}

// What a class of residual contexts expects before it has learnt: magnitudes of mean base + slope x activity,
// as if `seen` decisions had been made.
struct ActivityPrior {
  double base, slope;
  uint16_t seen;
};
// Both the coefficients' and the basis's activities are about 3.3-4x the magnitudes they were summed from, so
// slope 0.3 is near what stationary residuals give; base, slope and seen were swept (0.05-0.2, 0.2-0.6, 14-32) on the
// twelve shared animations at KG 0.3 through rate control: this coded them smallest (-0.46%; fox_walk -1.1%,
// oa_sorceress_lower +0.4%, whose long basis vectors learn anyway).
constexpr ActivityPrior kResidualPrior{0.2, 0.3, 16};

// Primes contexts[c] for class c of an activity that counts the bounds at most it (class 0: below bounds[0]):
// the mean magnitude prior.base + prior.slope x the middle of the class's activities (the last class: 4/3 of its
// bound). Classes after those (a caller's own, such as a block's first sample) are left fresh.
template <size_t Classes, size_t Bounds>
void prime_by_activity(std::array<IntegerContexts, Classes>& contexts, const uint32_t (&bounds)[Bounds],
                       const ActivityPrior& prior) {
  static_assert(Classes >= Bounds + 1, "a class per bound and one below them");
  for (size_t c = 0; c <= Bounds; ++c) {
    const double low = c == 0 ? 0 : bounds[c - 1];
    const double high = c == Bounds ? low * 4 / 3 : bounds[c] - 1;
    prime_geometric(contexts[c], prior.base + prior.slope * (low + high) / 2, prior.seen);
  }
}

// Largest magnitude coded (e.g. a prediction and a value both within +-2^30).
constexpr uint32_t kMaxCodedMagnitude = 1u << 31;

namespace detail {
// A magnitude known to be at least 1, from the above-one decision on.
template <class Coder>
uint32_t code_magnitude_from_one(Coder& coder, IntegerContexts& k, uint32_t magnitude) {
  if (!coder.code(k.above_one, magnitude > 1)) return 1;
  // magnitude - 1 >= 1: its bit length - 1 in unary, then the bits below the leading one.
  const uint32_t rest = magnitude - 1;
  const int length = rest ? 31 - __builtin_clz(rest) : 0;
  int n = 0;
  while (n < 30 && coder.code(k.length[size_t(n < kLengthContexts ? n : kLengthContexts - 1)], n < length)) ++n;
  uint32_t value = 1u << n;
  if (n > 0) {
    const int next =
        coder.code(k.below_leading[size_t(n < kLengthContexts ? n : kLengthContexts - 1)], (rest >> (n - 1)) & 1);
    value |= uint32_t(next) << (n - 1);
    if (n > 1) value |= coder.bypass(rest & ((1u << (n - 1)) - 1), n - 1);
  }
  return value + 1;
}

// A signed value, its sign coded by code_sign(negative) -> negative.
template <class Coder, class CodeSign>
int64_t code_signed_by(Coder& coder, IntegerContexts& k, int64_t value, CodeSign code_sign) {
  const uint32_t magnitude = uint32_t(value < 0 ? -value : value);
  if (!coder.code(k.nonzero, magnitude != 0)) return 0;
  const bool negative = code_sign(value < 0);
  const int64_t decoded = code_magnitude_from_one(coder, k, magnitude);
  return negative ? -decoded : decoded;
}
}  // namespace detail

// Codes `value` (ignored by a decoder) in contexts `k`; returns it (the decoded one for a decoder). A decoder fed
// garbage gets some value of magnitude at most kMaxCodedMagnitude. The sign is a raw bit.
template <class Coder>
int64_t code_signed(Coder& coder, IntegerContexts& k, int64_t value) {
  return detail::code_signed_by(coder, k, value, [&](bool negative) { return coder.bypass(negative, 1) != 0; });
}

// The same with the sign a decision in context `sign` (1 = negative), for residuals whose sign the caller can
// guess from its neighbours'.
template <class Coder>
int64_t code_signed(Coder& coder, IntegerContexts& k, AdaptiveBit& sign, int64_t value) {
  return detail::code_signed_by(coder, k, value, [&](bool negative) { return coder.code(sign, negative) != 0; });
}

// The same for a value >= 0, without the sign.
template <class Coder>
uint32_t code_unsigned(Coder& coder, IntegerContexts& k, uint32_t value) {
  if (!coder.code(k.nonzero, value != 0)) return 0;
  return detail::code_magnitude_from_one(coder, k, value);
}

}  // namespace cobra
