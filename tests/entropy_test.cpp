#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>

#include <cmath>

#include "coders/entropy/adaptive_integer.hpp"
#include "coders/entropy/range_coder.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {
namespace {

std::vector<int32_t> laplacian_residuals(size_t n, double scale, uint32_t seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> magnitude(1.0 / scale);
  std::vector<int32_t> r(n);
  for (size_t i = 0; i < n; ++i) r[i] = int32_t(std::lround(magnitude(rng))) * ((rng() & 1) ? 1 : -1);
  return r;
}

std::vector<int32_t> round_trip(const std::vector<int32_t>& r, size_t* bytes = nullptr) {
  ByteWriter out;
  encode_residuals(r, out);
  if (bytes) *bytes = out.size();
  std::vector<uint8_t> b = out.take();
  ByteReader in(b.data(), b.size(), "test");
  std::vector<int32_t> back = decode_residuals(in, r.size());
  EXPECT_TRUE(in.at_end());
  return back;
}

// What the decisions cost under the context's learnt probabilities, in bits.
double adaptive_cost(const std::vector<int>& bits) {
  AdaptiveBit context;
  double cost = 0;
  for (int bit : bits) {
    const double p0 = context.p0() / 32768.0;
    cost -= std::log2(bit ? 1 - p0 : p0);
    context.update(bit);
  }
  return cost;
}

// A fresh context learns about as fast as a running count: 64 zeros cost 2.6 bits (the fixed rates 1/16 and 1/128
// took 28.5), and a 1:9 source 300 decisions long 160 bits (170; its entropy is 141).
TEST(AdaptiveBit, FreshContextsLearnFast) {
  EXPECT_LT(adaptive_cost(std::vector<int>(64, 0)), 4.0);
  std::mt19937 rng(1);
  std::vector<int> skewed(300);
  for (int& bit : skewed) bit = rng() % 10 == 0;
  EXPECT_LT(adaptive_cost(skewed), 165.0);
}

// Long runs never drive the probability to 0 or 1, which the range coder cannot code.
TEST(AdaptiveBit, ProbabilityStaysWithinItsBounds) {
  for (int bit : {0, 1}) {
    AdaptiveBit context;
    for (int k = 0; k < 100000; ++k) context.update(bit);
    EXPECT_GE(context.p0(), 23u);
    EXPECT_LE(context.p0(), 32744u);
  }
}

// Decisions of every skew, some in contexts that drift, and raw bits: what the format-8 framing (no first byte, a
// one-byte flush) must give back exactly, at every length from nothing up, with the decoder reading no more zeros
// past the end than the flush leaves out; and a stream cut by a byte must be caught (or decode the same).
TEST(RangeCoder, RoundTripsAtEveryLengthAndCatchesACutStream) {
  std::mt19937 random(7);
  for (int decisions = 0; decisions < 400; decisions += decisions < 40 ? 1 : 23) {
    std::vector<int> bits, raw;
    std::vector<double> skews;
    for (int k = 0; k < decisions; ++k) {
      const double skew = std::array<double, 5>{0.5, 0.9, 0.99, 0.001, 0.3}[size_t(k) % 5];
      bits.push_back(std::uniform_real_distribution<double>(0, 1)(random) > skew);
      raw.push_back(int(random() & 0xFFF));
    }
    RangeEncoder encoder;
    std::array<AdaptiveBit, 5> contexts;
    for (int k = 0; k < decisions; ++k) {
      encoder.code(contexts[size_t(k) % 5], bits[size_t(k)]);
      if (k % 7 == 3) encoder.bypass(uint32_t(raw[size_t(k)]), 12);
    }
    const size_t predicted = encoder.size();
    const std::vector<uint8_t> bytes = encoder.finish();
    EXPECT_EQ(bytes.size(), predicted) << decisions;
    auto decode = [&](size_t size, bool* same) {
      RangeDecoder decoder(bytes.data(), size);
      std::array<AdaptiveBit, 5> decoded;
      *same = true;
      for (int k = 0; k < decisions; ++k) {
        *same = *same && decoder.code(decoded[size_t(k) % 5]) == bits[size_t(k)];
        if (k % 7 == 3) *same = *same && int(decoder.bypass(0, 12)) == raw[size_t(k)];
      }
      return !decoder.overran();
    };
    bool same = false;
    EXPECT_TRUE(decode(bytes.size(), &same)) << decisions;
    EXPECT_TRUE(same) << decisions;
    if (!bytes.empty() && bytes.back() != 0) {
      const bool accepted = decode(bytes.size() - 1, &same);
      EXPECT_FALSE(accepted && same) << decisions << ": a stream a byte short decoded as the whole";
    }
  }
}

TEST(AdaptiveBit, PrimedContextsStartThereAndKeepTheirBounds) {
  for (uint32_t p : {0u, 1u, 20000u, 65535u}) {
    for (int bit : {0, 1}) {
      AdaptiveBit context;
      context.prime(p, 14);
      EXPECT_NEAR(double(context.p0()), std::clamp(double(p), 64.0, 65472.0) / 2, 1.0) << p;
      for (int k = 0; k < 100000; ++k) context.update(bit);
      EXPECT_GE(context.p0(), 7u) << p;
      EXPECT_LE(context.p0(), 32760u) << p;
    }
  }
}

// Contexts primed for the distribution a short run comes from code it in fewer bytes than fresh ones, and primed
// for a distribution far from it, in more: the prior is what a context starts from, not a second guess.
TEST(AdaptiveInteger, GeometricPriorsPayOnAShortRunOfTheirDistribution) {
  std::mt19937 random(11);
  std::vector<int32_t> values(300);
  const double mean = 3.0, t = mean / (1 + mean);
  for (int32_t& v : values) {
    int32_t m = 0;
    while (std::uniform_real_distribution<double>(0, 1)(random) < t) ++m;
    v = (random() & 1) ? m : -m;
  }
  auto bytes_primed_at = [&](double prior_mean) {
    RangeEncoder coder;
    IntegerContexts contexts;
    if (prior_mean > 0) prime_geometric(contexts, prior_mean, 16);
    for (int32_t v : values) code_signed(coder, contexts, v);
    const std::vector<uint8_t> bytes = coder.finish();
    RangeDecoder decoder(bytes.data(), bytes.size());
    IntegerContexts decoded;
    if (prior_mean > 0) prime_geometric(decoded, prior_mean, 16);
    for (int32_t v : values) EXPECT_EQ(code_signed(decoder, decoded, 0), v);
    EXPECT_FALSE(decoder.overran());
    return bytes.size();
  };
  const size_t fresh = bytes_primed_at(0), matched = bytes_primed_at(mean), wrong = bytes_primed_at(0.05);
  EXPECT_LT(matched, fresh);
  EXPECT_GT(wrong, fresh);
}

TEST(SymbolCoder, RoundTripsEmptySmallAndExtremeValues) {
  EXPECT_EQ(round_trip({}), std::vector<int32_t>{});
  EXPECT_EQ(round_trip({0}), std::vector<int32_t>{0});
  std::vector<int32_t> extremes = {INT32_MAX, INT32_MIN, -1, 1, 0, 123456789};
  EXPECT_EQ(round_trip(extremes), extremes);
}

TEST(SymbolCoder, CloseToZeroOrderEntropy) {
  std::vector<int32_t> r = laplacian_residuals(200000, 6.0, 3);
  size_t bytes = 0;
  EXPECT_EQ(round_trip(r, &bytes), r);
  double ideal = zero_order_entropy_bits(r) / 8;
  EXPECT_LT(double(bytes), ideal * 1.01 + 64);
}

TEST(SymbolCoder, ZeroOrderEntropyByHandOverNarrowAndWideSpans) {
  EXPECT_EQ(zero_order_entropy_bits({}), 0.0);
  EXPECT_EQ(zero_order_entropy_bits({7, 7, 7}), 0.0);
  EXPECT_DOUBLE_EQ(zero_order_entropy_bits({1, 1, 2, 2}), 4.0);
  // 1/2, 1/4, 1/4: 1.5 bits a value, whether the values span a few units (counted in an array) or most of int32
  // (counted by sorting).
  EXPECT_DOUBLE_EQ(zero_order_entropy_bits({-3, 5, -3, 9}), 6.0);
  EXPECT_DOUBLE_EQ(zero_order_entropy_bits({-3, INT32_MAX, -3, INT32_MIN}), 6.0);
}

TEST(SymbolCoder, RefusesCountsAboveTheCallersBound) {
  ByteWriter out;
  encode_residuals(laplacian_residuals(100, 2.0, 1), out);
  std::vector<uint8_t> b = out.take();
  ByteReader in(b.data(), b.size(), "test");
  EXPECT_THROW(decode_residuals(in, 99), Error);
}

TEST(SymbolCoder, GarbageIsAnErrorNotACrash) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> b(1 + rng() % 64);
    for (uint8_t& x : b) x = uint8_t(rng());
    ByteReader in(b.data(), b.size(), "garbage");
    try {
      decode_residuals(in, 1000);
    } catch (const Error&) {
    }
  }
}

}  // namespace
}  // namespace cobra
