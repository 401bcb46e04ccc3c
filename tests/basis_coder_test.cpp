#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/basis_quantisation.hpp"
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

TEST(BasisCoder, DecoderGetsWhatTheEncoderReconstructed) {
  const int frames = 25, bases = 4;
  Eigen::MatrixXd basis(3 * frames, bases);
  for (int i = 0; i < bases; ++i)
    for (int r = 0; r < 3 * frames; ++r) basis(r, i) = std::sin(0.2 * (i + 1) * r + i) / std::sqrt(1.5 * frames);
  Eigen::VectorXd means = Eigen::VectorXd::LinSpaced(3 * frames, -1, 2);
  PowerLaw law{1e-3, 1.5, 2e-4};
  ByteWriter out;
  CodedBasis coded = encode_basis(basis, means, law, 1e-4, out);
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

}  // namespace
}  // namespace cobra
