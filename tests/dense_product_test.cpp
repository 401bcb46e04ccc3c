#include <gtest/gtest.h>

#include "analysis/dense_product.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

Eigen::MatrixXd reference(const Eigen::MatrixXd& a, Op op_a, const Eigen::MatrixXd& b, Op op_b) {
  const Eigen::MatrixXd left = op_a == Op::kPlain ? a : Eigen::MatrixXd(a.transpose());
  const Eigen::MatrixXd right = op_b == Op::kPlain ? b : Eigen::MatrixXd(b.transpose());
  return left * right;
}

TEST(DenseProduct, EveryTransposeAndBetaOnStridedBlocks) {
  const Eigen::MatrixXd big_a = Eigen::MatrixXd::Random(70, 60), big_b = Eigen::MatrixXd::Random(65, 55);
  for (Op op_a : {Op::kPlain, Op::kTransposed})
    for (Op op_b : {Op::kPlain, Op::kTransposed})
      for (double beta : {0.0, 1.0, -0.5}) {
        // 37 x 23 times 23 x 29 through blocks whose outer stride is the parent's.
        const auto a = op_a == Op::kPlain ? big_a.block(3, 5, 37, 23) : big_a.block(3, 5, 23, 37);
        const auto b = op_b == Op::kPlain ? big_b.block(2, 1, 23, 29) : big_b.block(2, 1, 29, 23);
        Eigen::MatrixXd parent = Eigen::MatrixXd::Random(50, 40);
        const Eigen::MatrixXd before = parent.block(4, 6, 37, 29);
        multiply(a, op_a, b, op_b, parent.block(4, 6, 37, 29), beta);
        const Eigen::MatrixXd expected = reference(a, op_a, b, op_b) + beta * before;
        EXPECT_LT((parent.block(4, 6, 37, 29) - expected).norm(), 1e-12 * expected.norm()) << beta;
      }
  Eigen::MatrixXd wrong(3, 3);
  EXPECT_THROW(multiply(big_a, Op::kPlain, big_b, Op::kPlain, wrong), std::invalid_argument);
}

TEST(DenseProduct, SinglePrecisionProductsAndGrams) {
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(37, 23), b = Eigen::MatrixXf::Random(29, 23);
  Eigen::MatrixXf c = Eigen::MatrixXf::Random(37, 29);
  const Eigen::MatrixXf before = c;
  multiply(a, Op::kPlain, b, Op::kTransposed, c, 0.5f);
  const Eigen::MatrixXd expected = a.cast<double>() * b.cast<double>().transpose() + 0.5 * before.cast<double>();
  EXPECT_LT((c.cast<double>() - expected).norm(), 1e-5 * expected.norm());
  // add_lower_row_gram: the lower triangle gains a a^T, the strict upper one is left alone.
  Eigen::MatrixXf gram = Eigen::MatrixXf::Constant(37, 37, 2.0f);
  add_lower_row_gram(a, gram);
  const Eigen::MatrixXd full = a.cast<double>() * a.cast<double>().transpose();
  for (Eigen::Index j = 0; j < 37; ++j)
    for (Eigen::Index i = 0; i < 37; ++i)
      if (i >= j) {
        EXPECT_NEAR(gram(i, j), full(i, j) + 2.0, 1e-4) << i << " " << j;
      } else {
        EXPECT_EQ(gram(i, j), 2.0f);
      }
}

TEST(DenseProduct, MatrixTimesVector) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(41, 33);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(33), z = Eigen::VectorXd::Random(41);
  Eigen::VectorXd y(41), w(33);
  multiply(a, Op::kPlain, x, y);
  multiply(a, Op::kTransposed, z, w);
  EXPECT_LT((y - a * x).norm(), 1e-12 * y.norm());
  EXPECT_LT((w - a.transpose() * z).norm(), 1e-12 * w.norm());
}

// The encoder's tiles are computed on whichever thread is free, or on the caller's alone: a product must give the
// same bits either way, which a BLAS threading its own calls would not.
TEST(DenseProduct, SameBitsInsideAndOutsideParallelWork) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(600, 300), b = Eigen::MatrixXd::Random(300, 500);
  Eigen::MatrixXd alone(600, 500);
  multiply(a, Op::kPlain, b, Op::kPlain, alone);
  std::vector<Eigen::MatrixXd> shared(4, Eigen::MatrixXd(600, 500));
  parallel_for(4, 2, [&](int64_t i) { multiply(a, Op::kPlain, b, Op::kPlain, shared[size_t(i)]); });
  for (const Eigen::MatrixXd& m : shared) EXPECT_TRUE(m == alone) << (using_openblas() ? "OpenBLAS" : "Eigen");
}

}  // namespace
}  // namespace cobra
