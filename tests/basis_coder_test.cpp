#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/basis_quantisation.hpp"
#include "coders/basis/basis_residuals.hpp"
#include "coders/entropy/symbol_coder.hpp"
#include "coders/basis/signal_quantisation.hpp"

namespace cobra {
namespace {

TEST(PhysicalPredictor, IntegerWeightsOfThePaper) {
  const int64_t s[] = {5, 7, 11, 13, 0};
  EXPECT_EQ(physical_prediction<1>(s, 4), 13);
  EXPECT_EQ(physical_prediction<2>(s, 4), 2 * 13 - 11);
  EXPECT_EQ(physical_prediction<3>(s, 4), 3 * 13 - 3 * 11 + 7);
  EXPECT_EQ(physical_prediction<4>(s, 4), 4 * 13 - 6 * 11 + 4 * 7 - 5);
  // Start of a block: the highest order the history allows.
  EXPECT_EQ(physical_prediction<4>(s, 0), 0);
  EXPECT_EQ(physical_prediction<4>(s, 1), 5);
  EXPECT_EQ(physical_prediction<4>(s, 2), 2 * 7 - 5);
}

class SignalRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(SignalRoundTrip, IndicesComeBackExactly) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> jitter(-50, 50);
  std::vector<int64_t> indices(3 * 40);
  for (size_t j = 0; j < indices.size(); ++j) indices[j] = int64_t(1000 * std::sin(0.1 * double(j))) + jitter(rng);
  std::vector<int32_t> residuals = signal_residuals(GetParam(), indices, 40);
  ByteReader context(nullptr, 0, "test");
  EXPECT_EQ(signal_indices(GetParam(), residuals.data(), residuals.size(), 40, context), indices);
}

INSTANTIATE_TEST_SUITE_P(AllOrders, SignalRoundTrip, ::testing::Values(1, 2, 3, 4));

TEST(BasisQuantisation, ExactStepsFollowEquation19) {
  std::vector<double> sums = {100, 50, 10};
  std::vector<double> q = exact_basis_steps(sums, 0.5);
  EXPECT_DOUBLE_EQ(q[0], 0.5 * 160 / (4 * 100.0));
  EXPECT_DOUBLE_EQ(q[2], 0.5 * 160 / (4 * 10.0));
  EXPECT_DOUBLE_EQ(means_step(0.5, 160, 3, 20), 0.5 * 160 / (4 * 20.0));
}

TEST(BasisQuantisation, PowerLawIsExactAtTheFirstIndexAndPositive) {
  std::vector<double> steps;
  for (int i = 1; i <= 30; ++i) steps.push_back(0.01 * std::pow(i, 1.7) * (1 + 0.1 * std::sin(i)));
  PowerLaw law = fit_power_law(steps);
  EXPECT_NEAR(law.step(1), steps[0], 1e-15);
  EXPECT_NEAR(law.q, 1.7, 0.1);
  EXPECT_TRUE(power_law_is_valid(law, 30));
}

TEST(BasisQuantisation, PowerLawGuardKeepsStepsPositive) {
  // A first constant far below the trend would shift the curve negative.
  std::vector<double> steps = {1e-6, 1.0, 1.1, 1.2, 1.3};
  PowerLaw law = fit_power_law(steps);
  EXPECT_TRUE(power_law_is_valid(law, 5));
}

// BASE stores the constants in float32 (format 8): the encoder must quantise with exactly those. GCC 12.2 once
// folded the rounding of k and q away, and the decoder's basis differed from the encoder's by a few ulps.
TEST(BasisQuantisation, StoredConstantsAreTheirFloat32Values) {
  const PowerLaw law{1.2345678901e-4, 1.61234567891, 6.3e-5};
  const PowerLaw stored = stored_power_law(law, 8);
  EXPECT_EQ(stored.k, double(float(law.k)));
  EXPECT_EQ(stored.q, double(float(law.q)));
  EXPECT_EQ(stored.a, double(float(law.a)));
  EXPECT_NE(stored.k, law.k);
  EXPECT_EQ(stored_step(0.1), double(0.1f));
  EXPECT_GT(stored_step(1e-60), 0.0);  // below float32's range: its smallest step, never zero
  // a that float32 rounding would leave cancelling k: one uniform step, the law's finest
  const PowerLaw cancelling{1.0, 0.0, -1.0 + 1e-12};
  const PowerLaw fallback = stored_power_law(cancelling, 3);
  EXPECT_TRUE(power_law_is_valid(fallback, 3));
  EXPECT_EQ(fallback.step(1), fallback.step(3));
}

constexpr int kFrames = 25, kBases = 4;

Eigen::MatrixXd smooth_basis() {
  Eigen::MatrixXd basis(3 * kFrames, kBases);
  for (int i = 0; i < kBases; ++i)
    for (int r = 0; r < 3 * kFrames; ++r) basis(r, i) = std::sin(0.2 * (i + 1) * r + i) / std::sqrt(1.5 * kFrames);
  return basis;
}

TEST(BasisCoder, DecoderGetsWhatTheEncoderReconstructed) {
  const int frames = kFrames, bases = kBases;
  Eigen::MatrixXd basis = smooth_basis();
  Eigen::VectorXd means = Eigen::VectorXd::LinSpaced(3 * frames, -1, 2);
  PowerLaw law{1.2345678901e-3, 1.53456789, 2.0123456789e-4};  // (none float32-exact)
  ByteWriter out;
  CodedBasis coded = encode_basis(basis, means, law, 1.0123456789e-4, out);
  EXPECT_LT((coded.basis - basis).cwiseAbs().maxCoeff(), law.step(bases) / 2 + 1e-12);
  std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "basis");
  CodedBasis decoded = decode_basis(in, frames, bases);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(decoded.basis, coded.basis);
  EXPECT_EQ(decoded.means, coded.means);
  EXPECT_EQ(decoded.orders, coded.orders);
  for (int order : coded.orders) {
    EXPECT_GE(order, 1);
    EXPECT_LE(order, 4);
  }
}

// Every step layout with every predictor kind: the decoder rebuilds the encoder's basis to the bit.
TEST(BasisCoder, ParametricCodersRoundTrip) {
  const Eigen::MatrixXd basis = smooth_basis();
  const Eigen::VectorXd means = Eigen::VectorXd::LinSpaced(3 * kFrames, -1, 2);
  std::vector<BasisSteps> layouts(3);
  layouts[0].law = PowerLaw{1e-3, 1.5, 2e-4};
  layouts[1].layout = StepLayout::kUniform;
  layouts[1].steps = {2e-3};
  layouts[2].layout = StepLayout::kExplicit;
  layouts[2].steps = {1e-3, 3e-3, 2e-3, 5e-3};
  const std::vector<PredictorChoice> predictors = {{SignalPredictor::kBestPhysical, 0},
                                                   {SignalPredictor::kPhysical, 3},
                                                   {SignalPredictor::kLpc, 1},
                                                   {SignalPredictor::kLpc, 4},
                                                   {SignalPredictor::kLpc, 2, true},
                                                   {SignalPredictor::kNone, 0}};
  for (BasisSteps steps : layouts)
    for (const PredictorChoice& p : predictors) {
      steps.means = 1e-4;
      ByteWriter out;
      CodedBasis coded = encode_basis_parametric(basis, means, steps, p, out);
      for (int i = 0; i < kBases; ++i)
        EXPECT_LE((coded.basis.col(i) - basis.col(i)).cwiseAbs().maxCoeff(), steps.step(uint32_t(i + 1)) / 2 + 1e-15);
      std::vector<uint8_t> bytes = out.take();
      ByteReader in(bytes.data(), bytes.size(), "basis");
      CodedBasis decoded = decode_basis(in, kFrames, kBases);
      EXPECT_TRUE(in.at_end());
      EXPECT_EQ(decoded.basis, coded.basis) << "layout " << int(steps.layout) << " predictor " << int(p.kind);
      EXPECT_EQ(decoded.means, coded.means);
      EXPECT_EQ(decoded.orders, coded.orders);
      if (p.kind == SignalPredictor::kPhysical || p.kind == SignalPredictor::kLpc) {
        for (int order : coded.orders) EXPECT_EQ(order, p.order);
      }
    }
}

// On a smooth signal prediction pays: the residual entropy falls well below that of the raw indices.
TEST(BasisCoder, PredictionLowersResidualEntropyOfSmoothVectors) {
  const int frames = 2000;  // enough samples that the zero-order entropy of the raw indices is not capped
  Eigen::MatrixXd basis(3 * frames, 2);
  for (int i = 0; i < 2; ++i)
    for (int r = 0; r < 3 * frames; ++r) basis(r, i) = std::sin(0.01 * (i + 1) * r) / std::sqrt(1.5 * frames);
  const Eigen::VectorXd means = Eigen::VectorXd::Zero(3 * frames);
  BasisSteps steps;
  steps.layout = StepLayout::kUniform;
  steps.steps = {1e-4};
  steps.means = 1e-4;
  auto bits = [&](PredictorChoice p) {
    ByteWriter out;
    return encode_basis_parametric(basis, means, steps, p, out).basis_entropy_bits;
  };
  const double none = bits({SignalPredictor::kNone, 0});
  EXPECT_LT(bits({SignalPredictor::kBestPhysical, 0}), 0.7 * none);
  EXPECT_LT(bits({SignalPredictor::kLpc, 2}), 0.7 * none);
}

TEST(BasisCoder, CorruptParametricHeadersAreRefused) {
  const Eigen::MatrixXd basis = smooth_basis();
  const Eigen::VectorXd means = Eigen::VectorXd::Zero(3 * kFrames);
  BasisSteps steps;
  steps.layout = StepLayout::kUniform;
  steps.steps = {1e-3};
  steps.means = 1e-3;
  ByteWriter out;
  encode_basis_parametric(basis, means, steps, {SignalPredictor::kLpc, 2}, out);
  const std::vector<uint8_t> good = out.take();
  auto refused = [&](std::vector<uint8_t> bytes) {
    ByteReader in(bytes.data(), bytes.size(), "basis");
    try {
      decode_basis(in, kFrames, kBases);
    } catch (const Error& e) {
      return e.code() == ErrorCode::kCorrupt;
    }
    return false;
  };
  std::vector<uint8_t> layout = good;
  layout.at(1) = 9;  // no such step layout
  EXPECT_TRUE(refused(layout));
  std::vector<uint8_t> step = good;
  for (size_t b = 2; b < 10; ++b) step.at(b) = 0xff;  // the uniform step: a NaN
  EXPECT_TRUE(refused(step));
  std::vector<uint8_t> predictor = good;
  predictor.at(18) = 7;  // after u8 method, u8 layout, f64 step, f64 means step: no such predictor kind
  EXPECT_TRUE(refused(predictor));
  std::vector<uint8_t> weight = good;
  for (size_t b = 20; b < 28; ++b) weight.at(b) = 0xff;  // the means' first LPC weight: a NaN
  EXPECT_TRUE(refused(weight));
}

// Residuals whose scale falls from vector to vector (as the basis's do: unit vectors over steps that grow with the
// index) and bursts along a block: the adaptive classes follow both, which one static table over all of them (what
// format 2 sent, Draco's rANS symbol coder) cannot.
TEST(BasisResiduals, ScaleThatChangesCostsLessThanOneTable) {
  constexpr size_t kBlock = 60, kVectors = 12;
  std::mt19937 rng(21);
  std::vector<int32_t> basis, means;
  for (size_t i = 0; i < kVectors; ++i)
    for (size_t r = 0; r < 3 * kBlock; ++r) {
      const double scale = 40.0 / double(i + 1) * (r % kBlock > 20 && r % kBlock < 30 ? 4.0 : 1.0);
      basis.push_back(int32_t(std::lround(std::normal_distribution<double>(0.0, scale)(rng))));
    }
  for (size_t r = 0; r < 3 * kBlock; ++r) means.push_back(int32_t(r % 7) - 3);
  ByteWriter out;
  encode_basis_residuals(basis, means, kBlock, out);
  ByteWriter one_table;
  encode_residuals(basis, one_table);
  encode_residuals(means, one_table);
  EXPECT_LT(double(out.size()), 0.9 * double(one_table.size())) << one_table.size();
  std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "BASE");
  const ByteReader blob = in.get_blob("basis residuals");
  EXPECT_TRUE(in.at_end());
  std::vector<int32_t> basis_back(basis.size()), means_back(means.size());
  decode_basis_residuals(blob, kBlock, basis_back, means_back);
  EXPECT_EQ(basis_back, basis);
  EXPECT_EQ(means_back, means);
  // Cut short: refused, not read past the end.
  for (size_t cut : {size_t(1), blob.remaining() / 2, blob.remaining() - 1}) {
    ByteReader truncated(blob.cursor(), cut, "basis residuals");
    EXPECT_THROW(decode_basis_residuals(truncated, kBlock, basis_back, means_back), Error) << cut;
  }
}

}  // namespace
}  // namespace cobra
