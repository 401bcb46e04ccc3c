#include <gtest/gtest.h>

#include "analysis/trajectory_pca.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

void expect_exact_at_full_rank(const Animation& a) {
  Eigen::MatrixXd m = trajectory_matrix(a);
  TrajectoryPca pca = trajectory_pca(m, std::min(m.rows(), m.cols()));
  Eigen::MatrixXd centred = m.colwise() - pca.means;
  Eigen::MatrixXd coefficients = pca.basis.transpose() * centred;
  Eigen::MatrixXd rebuilt = (pca.basis * coefficients).colwise() + pca.means;
  EXPECT_LT((rebuilt - m).norm(), 1e-9 * m.norm());
  Eigen::MatrixXd gram = pca.basis.transpose() * pca.basis;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).norm(), 1e-9);
  for (Eigen::Index i = 1; i < pca.eigenvalues.size(); ++i) EXPECT_LE(pca.eigenvalues(i), pca.eigenvalues(i - 1));
}

TEST(TrajectoryPca, ExactAtFullRankWhenFramesAreFew) { expect_exact_at_full_rank(procedural::make_sheet_animation({8, 8, 10})); }

TEST(TrajectoryPca, ExactAtFullRankThroughTheGramRoute) {
  // 3F = 120 > V = 25: the V x V route.
  expect_exact_at_full_rank(procedural::make_sheet_animation({5, 5, 40}));
}

TEST(TrajectoryPca, TruncationErrorIsTheSumOfDroppedEigenvalues) {
  Animation a = procedural::make_sheet_animation({10, 10, 20});
  Eigen::MatrixXd m = trajectory_matrix(a);
  TrajectoryPca pca = trajectory_pca(m, 5);
  ASSERT_EQ(pca.basis.cols(), 5);
  Eigen::MatrixXd centred = m.colwise() - pca.means;
  Eigen::MatrixXd residual = centred - pca.basis * (pca.basis.transpose() * centred);
  double dropped = pca.eigenvalues.tail(pca.eigenvalues.size() - 5).sum();
  EXPECT_NEAR(residual.squaredNorm(), dropped, 1e-8 * pca.eigenvalues.sum());
}

TEST(TrajectoryPca, LayoutIsXThenYThenZBlocks) {
  Animation a = procedural::make_sheet_animation({3, 3, 4});
  Eigen::MatrixXd m = trajectory_matrix(a);
  EXPECT_EQ(m(2 * 4 + 1, 5), double(a.vertex(1, 5)[2]));
  EXPECT_EQ(m(0 * 4 + 3, 7), double(a.vertex(3, 7)[0]));
}

}  // namespace
}  // namespace cobra
