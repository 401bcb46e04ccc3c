#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/trajectory_pca.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

Eigen::MatrixXd centred_matrix(const TrajectoryView& x) { return x.columns(0, x.cols()); }

TrajectoryPca full_rank_pca(const TrajectoryView& x, int threads = 1) {
  PcaRequest request;
  request.max_bases = std::min(x.rows(), x.cols());
  return trajectory_pca(x, trajectory_gram(x, threads), request, threads);
}

void expect_exact_at_full_rank(const Animation& a) {
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  TrajectoryPca pca = full_rank_pca(x);
  Eigen::MatrixXd centred = centred_matrix(x);
  Eigen::MatrixXd coefficients = pca.basis.transpose() * centred;
  EXPECT_LT((pca.basis * coefficients - centred).norm(), 1e-9 * centred.norm());
  Eigen::MatrixXd gram = pca.basis.transpose() * pca.basis;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).norm(), 1e-9);
  for (Eigen::Index i = 1; i < pca.eigenvalues.size(); ++i) EXPECT_LE(pca.eigenvalues(i), pca.eigenvalues(i - 1));
  EXPECT_NEAR(pca.energy, centred.squaredNorm(), 1e-9 * pca.energy);
}

TEST(TrajectoryPca, ExactAtFullRankWhenFramesAreFew) { expect_exact_at_full_rank(procedural::make_sheet_animation({8, 8, 10})); }

TEST(TrajectoryPca, ExactAtFullRankThroughTheGramRoute) {
  // 3F = 120 > V = 25: the V x V route.
  expect_exact_at_full_rank(procedural::make_sheet_animation({5, 5, 40}));
}

TEST(TrajectoryPca, TruncationErrorIsTheSumOfDroppedEigenvalues) {
  Animation a = procedural::make_sheet_animation({10, 10, 20});
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  PcaRequest request;
  request.max_bases = 5;
  TrajectoryPca pca = trajectory_pca(x, trajectory_gram(x, 1), request, 1);
  ASSERT_EQ(pca.basis.cols(), 5);
  Eigen::MatrixXd centred = centred_matrix(x);
  Eigen::MatrixXd residual = centred - pca.basis * (pca.basis.transpose() * centred);
  EXPECT_NEAR(residual.squaredNorm(), pca.tail(5), 1e-8 * pca.energy);
}

TEST(TrajectoryPca, RequestKeepsJustEnoughVectorsForTheResidualEnergy) {
  Animation a = procedural::make_sheet_animation({10, 10, 20});
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  PcaRequest request;
  request.max_bases = 60;
  request.residual_energy = 1e-4 * full_rank_pca(x).energy;
  TrajectoryPca pca = trajectory_pca(x, trajectory_gram(x, 1), request, 1);
  const Eigen::Index n = pca.basis.cols();
  ASSERT_GT(n, 0);
  EXPECT_LE(pca.tail(n), request.residual_energy);
  EXPECT_GT(pca.tail(n - 1), request.residual_energy);
}

TEST(TrajectoryPca, LayoutIsXThenYThenZBlocksMinusTheRowMeans) {
  Animation a = procedural::make_sheet_animation({3, 3, 4});
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  EXPECT_DOUBLE_EQ(x.block(2 * 4 + 1, 1, 5, 1)(0, 0) + x.means()(2 * 4 + 1), double(a.vertex(1, 5)[2]));
  EXPECT_DOUBLE_EQ(x.block(0 * 4 + 3, 1, 7, 1)(0, 0) + x.means()(3), double(a.vertex(3, 7)[0]));
  EXPECT_NEAR(centred_matrix(x).rowwise().sum().norm(), 0.0, 1e-9);
}

TEST(TrajectoryPca, GramOfARunIsCutFromItsWindow) {
  Animation a = procedural::make_sheet_animation({20, 20, 30});  // 3F = 90 <= V = 400: row Grams
  TrajectoryView window(a.positions.data(), a.frames, a.vertices);
  TrajectoryGram whole = trajectory_gram(window, 1);
  TrajectoryView run(a.vertex(7, 0), 12, a.vertices);
  Eigen::MatrixXd own = trajectory_gram(run, 1).matrix;
  Eigen::MatrixXd cut = sub_gram(whole.matrix, 30, 7, 12);
  EXPECT_LT((own - cut).norm(), 1e-9 * own.norm());
  EXPECT_TRUE(own == own.transpose()) << "the eigensolvers read both triangles";
  EXPECT_TRUE(cut == cut.transpose());
}

// The planner's float32 Gram (GramPrecision::kSingle) stands for the double one in its model: entries and leading
// eigenvalues agree to float32's precision, over several vertex tiles (V > kColumnTile) and output tiles.
TEST(TrajectoryPca, SinglePrecisionGramIsTheDoubleOneToFloatPrecision) {
  Animation a = procedural::make_sheet_animation({36, 36, 150});  // 3F = 450 <= V = 1296: row Grams
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  const TrajectoryGram exact = trajectory_gram(x, 2), single = trajectory_gram(x, 2, GramPrecision::kSingle);
  ASSERT_TRUE(single.of_rows);
  EXPECT_TRUE(single.matrix == single.matrix.transpose());
  const double difference = (exact.matrix - single.matrix).norm() / exact.matrix.norm();
  EXPECT_LT(difference, 1e-5);
  EXPECT_GT(difference, 0.0) << "summed in float32, not in double";
  EXPECT_TRUE(trajectory_gram(x, 1, GramPrecision::kSingle).matrix == single.matrix) << "same bits on one thread";
  const Eigen::VectorXd leading = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(exact.matrix).eigenvalues().reverse();
  const Eigen::VectorXd approximate =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(single.matrix).eigenvalues().reverse();
  for (Eigen::Index i = 0; i < 10; ++i) EXPECT_NEAR(approximate(i), leading(i), 1e-5 * leading(0)) << i;
}

TEST(TrajectoryPca, SameBitsForAnyThreadCount) {
  Animation a = procedural::make_sheet_animation({30, 30, 40});
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  TrajectoryPca one = full_rank_pca(x, 1), two = full_rank_pca(x, 2), three = full_rank_pca(x, 3);
  EXPECT_TRUE(one.basis == two.basis);
  EXPECT_TRUE(one.basis == three.basis);
  EXPECT_TRUE(one.eigenvalues == two.eigenvalues);
}

// Above kFullSolveSize rows the leading vectors come from Lanczos: their reconstruction error must match the
// full solve's within 1% at every N_B asked.
// 3F = 930 > kFullSolveSize, V = 1024, with thirty extra rank-2 motions of decaying amplitude, so the spectrum has a
// tail worth comparing.
Animation animation_for_lanczos() {
  Animation a = procedural::make_sheet_animation({32, 32, 310});
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v)
      for (int k = 1; k <= 30; ++k) a.vertex(f, v)[k % 3] += float(0.05 * std::pow(0.8, k) * std::cos(0.37 * k * f + 1.3 * k * v));
  return a;
}

TEST(TrajectoryPca, PartialSolveMatchesTheFullSolve) {
  Animation a = animation_for_lanczos();
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  ASSERT_GT(x.rows(), kFullSolveSize);
  TrajectoryGram gram = trajectory_gram(x, 2);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> full(gram.matrix);
  const Eigen::VectorXd all = full.eigenvalues().reverse();
  const Eigen::MatrixXd centred = centred_matrix(x);
  for (Eigen::Index n : {3, 8, 16}) {
    PcaRequest request;
    request.max_bases = n;
    TrajectoryPca pca = trajectory_pca(x, gram, request, 2);
    ASSERT_EQ(pca.basis.cols(), n);
    const double partial_error = (centred - pca.basis * (pca.basis.transpose() * centred)).squaredNorm();
    const double full_error = all.tail(all.size() - n).sum();
    EXPECT_NEAR(partial_error, full_error, 0.01 * full_error + 1e-9 * pca.energy) << "N_B " << n;
    EXPECT_GT(full_error, 1e-7 * pca.energy) << "the test needs a residual to compare";
    EXPECT_NEAR(pca.tail(n), full_error, 0.01 * full_error + 1e-9 * pca.energy);
    // Lanczos's products are split over threads in fixed blocks: the same vectors on one thread.
    EXPECT_TRUE(trajectory_pca(x, gram, request, 1).basis == pca.basis) << "N_B " << n;
  }
}

// The planner's partial solve leaves its vectors in the Gram: the PCA takes them when they are enough, else solves.
TEST(TrajectoryPca, PlannersVectorsServeWhenEnoughOfThemWereFound) {
  Animation a = animation_for_lanczos();
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  TrajectoryGram gram = trajectory_gram(x, 2);
  find_leading_eigenvalues(gram, 12, 2);
  ASSERT_EQ(gram.leading_eigenvectors.cols(), gram.leading_eigenvalues.size());
  ASSERT_GE(gram.leading_eigenvectors.cols(), 12);
  PcaRequest request;
  request.max_bases = 10;
  const TrajectoryPca reused = trajectory_pca(x, gram, request, 2);
  ASSERT_EQ(reused.basis.cols(), 10);
  for (Eigen::Index i = 0; i < 10; ++i) {
    const Eigen::VectorXd found = gram.leading_eigenvectors.col(i);
    EXPECT_TRUE(reused.basis.col(i) == found || reused.basis.col(i) == -found) << "vector " << i;
  }
  // More than were found: a solve of its own, with every vector asked for.
  request.max_bases = 2 * gram.leading_eigenvectors.cols();
  const TrajectoryPca solved = trajectory_pca(x, gram, request, 2);
  EXPECT_EQ(solved.basis.cols(), request.max_bases);
  const Eigen::MatrixXd centred = centred_matrix(x);
  const Eigen::MatrixXd head = solved.basis.leftCols(10);
  const double solved_error = (centred - head * (head.transpose() * centred)).squaredNorm();
  const double reused_error = (centred - reused.basis * (reused.basis.transpose() * centred)).squaredNorm();
  EXPECT_NEAR(reused_error, solved_error, 1e-3 * solved_error);
}

// Rate control asks for twice the vectors its first guess needs but takes the planner's from least_headroom times on.
TEST(TrajectoryPca, PlannersVectorsServeFromTheLeastHeadroomOn) {
  Animation a = animation_for_lanczos();
  TrajectoryView x(a.positions.data(), a.frames, a.vertices);
  TrajectoryGram gram = trajectory_gram(x, 2);
  find_leading_eigenvalues(gram, 15, 2);
  const Eigen::Index found = gram.leading_eigenvectors.cols();
  ASSERT_GE(found, 15);
  // A residual energy that takes 10 vectors: found / 10 >= 1.5, short of the headroom of 2.
  const Eigen::Index needed = 10;
  ASSERT_LT(found, 2 * needed);
  const double energy = gram.matrix.diagonal().sum();
  PcaRequest request;
  request.max_bases = 3 * found;
  request.residual_energy = energy - gram.leading_eigenvalues.head(needed).sum() + 1e-12 * energy;
  ASSERT_GT(energy - gram.leading_eigenvalues.head(needed - 1).sum(), request.residual_energy);
  request.headroom = 2.0;
  request.least_headroom = 1.4;
  const TrajectoryPca reused = trajectory_pca(x, gram, request, 2);
  ASSERT_EQ(reused.basis.cols(), found);
  for (Eigen::Index i = 0; i < found; ++i) {
    const Eigen::VectorXd v = gram.leading_eigenvectors.col(i);
    EXPECT_TRUE(reused.basis.col(i) == v || reused.basis.col(i) == -v) << "vector " << i;
  }
  request.least_headroom = 2.0;  // now the vectors found are too few: a solve for all 2 x 10
  EXPECT_EQ(trajectory_pca(x, gram, request, 2).basis.cols(), 2 * needed);
}

}  // namespace
}  // namespace cobra
