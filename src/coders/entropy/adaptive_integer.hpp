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
