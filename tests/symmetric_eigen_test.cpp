#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "analysis/symmetric_eigen.hpp"

namespace cobra {
namespace {

Eigen::MatrixXd gram_of_random(Eigen::Index n) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, 2 * n);
  return x * x.transpose();
}

TEST(SymmetricEigen, ValuesAreEigensAndDecreasing) {
  const Eigen::MatrixXd m = gram_of_random(120);
  const Eigen::VectorXd values = symmetric_eigenvalues(m);
  const Eigen::VectorXd reference =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().reverse();
  ASSERT_EQ(values.size(), 120);
  EXPECT_LT((values - reference).norm(), 1e-10 * reference.norm());
  for (Eigen::Index i = 1; i < values.size(); ++i) EXPECT_LE(values(i), values(i - 1));
}

TEST(SymmetricEigen, LeadingPairsOnlyTheLowerTriangleRead) {
  Eigen::MatrixXd m = gram_of_random(90);
  const Eigen::VectorXd all = symmetric_eigenvalues(m);
  m.triangularView<Eigen::StrictlyUpper>().setConstant(1e6);  // must not be read
  for (Eigen::Index count : {Eigen::Index(0), Eigen::Index(1), Eigen::Index(17), Eigen::Index(90)}) {
    const SymmetricEigenpairs pairs = leading_symmetric_eigenpairs(m, count);
    ASSERT_EQ(pairs.values.size(), count);
    ASSERT_EQ(pairs.vectors.cols(), count);
    const Eigen::MatrixXd symmetric = m.selfadjointView<Eigen::Lower>();
    for (Eigen::Index i = 0; i < count; ++i) {
      EXPECT_NEAR(pairs.values(i), all(i), 1e-10 * all(0));
      EXPECT_LT((symmetric * pairs.vectors.col(i) - pairs.values(i) * pairs.vectors.col(i)).norm(), 1e-9 * all(0));
    }
    EXPECT_LT((pairs.vectors.transpose() * pairs.vectors - Eigen::MatrixXd::Identity(count, count)).norm(), 1e-10);
  }
  EXPECT_THROW(leading_symmetric_eigenpairs(m, 91), std::invalid_argument);
}

}  // namespace
}  // namespace cobra
