// The basis refit's products, fit and error measure against plain dense algebra on a trajectory matrix that its PCA
// vectors span exactly (so that going through U P leaves nothing out).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/basis_refit.hpp"

namespace cobra {
namespace {

struct Factorisation {
  Eigen::MatrixXd pca_basis;         // U, 3F x K, orthonormal
  Eigen::MatrixXd pca_coefficients;  // P = U^T X, K x V
  Eigen::MatrixXd centred;           // X = U P, rows summing to zero
  Eigen::VectorXd row_means;         // m_0
  std::vector<int32_t> indices;      // N x V, index-major
  double step = 0.25;
  uint32_t bases = 0;
  Eigen::MatrixXd coefficients() const {  // C = indices * step, N x V
    Eigen::MatrixXd c(bases, centred.cols());
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      for (Eigen::Index v = 0; v < c.cols(); ++v) c(i, v) = indices[size_t(i) * size_t(c.cols()) + size_t(v)] * step;
    return c;
  }
};

// Sizes past one row block (kRowTile = 192 rows of K + N) and one column tile (512 vertices).
Factorisation make_factorisation(Eigen::Index rows, Eigen::Index k, uint32_t n, Eigen::Index vertices) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  Factorisation f;
  f.bases = n;
  Eigen::MatrixXd g(rows, k);
  for (Eigen::Index i = 0; i < g.size(); ++i) g(i) = normal(random);
  f.pca_basis = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ() * Eigen::MatrixXd::Identity(rows, k);
  Eigen::MatrixXd p(k, vertices);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (Eigen::Index v = 0; v < p.cols(); ++v) p(i, v) = normal(random) * 40.0 / double(i + 1);
  f.centred = f.pca_basis * p;
  f.centred.colwise() -= f.centred.rowwise().mean();  // X 1 = 0, still in U's span
  f.pca_coefficients = f.pca_basis.transpose() * f.centred;
  f.row_means = Eigen::VectorXd::LinSpaced(rows, -3.0, 5.0);
  // Quantised coefficients of the first N directions, plus a rounding offset so that C 1 is not zero.
  f.indices.resize(size_t(n) * size_t(vertices));
  for (uint32_t i = 0; i < n; ++i)
    for (Eigen::Index v = 0; v < vertices; ++v)
      f.indices[size_t(i) * size_t(vertices) + size_t(v)] =
          int32_t(std::lround(f.pca_coefficients(i, v) / f.step + 0.3 * normal(random) + 0.2));
  return f;
}

TEST(BasisRefit, ProductsAreThePlainProductsOnAnyThreadCount) {
  const Factorisation f = make_factorisation(210, 150, 60, 1100);
  const Eigen::MatrixXd c = f.coefficients();
  const CoefficientProducts one = coefficient_products(f.pca_coefficients, f.indices.data(), f.bases, f.step, 1);
  const CoefficientProducts two = coefficient_products(f.pca_coefficients, f.indices.data(), f.bases, f.step, 2);
  EXPECT_LT((one.projected - f.pca_coefficients * c.transpose()).norm(), 1e-10 * one.projected.norm());
  EXPECT_LT((one.gram - c * c.transpose()).norm(), 1e-10 * one.gram.norm());
  EXPECT_LT((one.sums - c.rowwise().sum()).norm(), 1e-12 * one.sums.norm());
  EXPECT_EQ(one.gram, one.gram.transpose());
  EXPECT_EQ(one.projected, two.projected);
  EXPECT_EQ(one.gram, two.gram);
  EXPECT_EQ(one.sums, two.sums);
}

TEST(BasisRefit, FitIsTheLeastSquaresBasisAndMeans) {
  const Factorisation f = make_factorisation(60, 20, 12, 700);
  const auto vertices = uint32_t(f.centred.cols());
  const Eigen::MatrixXd c = f.coefficients();
  const CoefficientProducts products = coefficient_products(f.pca_coefficients, f.indices.data(), f.bases, f.step, 2);
  const FittedBasis fitted = refit_basis(f.pca_basis, f.row_means, vertices, products);
  // Least squares of M = X + m_0 1^T on [C; 1]: the normal equations solved directly.
  Eigen::MatrixXd design(f.bases + 1, vertices);
  design.topRows(f.bases) = c;
  design.row(f.bases).setOnes();
  const Eigen::MatrixXd m = f.centred.colwise() + f.row_means;
  const Eigen::MatrixXd expected = (design * design.transpose()).ldlt().solve(design * m.transpose()).transpose();
  EXPECT_LT((fitted.basis - expected.leftCols(f.bases)).norm(), 1e-8 * expected.norm());
  EXPECT_LT((fitted.means - expected.col(f.bases)).norm(), 1e-8 * expected.norm());
  // And it beats the PCA's own basis and means on these coefficients.
  const auto error = [&](const Eigen::MatrixXd& b, const Eigen::VectorXd& means) {
    return ((m - b * c).colwise() - means).squaredNorm();
  };
  EXPECT_LT(error(fitted.basis, fitted.means), error(f.pca_basis.leftCols(f.bases), f.row_means));
}

// The fit does not depend on the positions' scale (the means' row of the normal equations is V, the coefficients'
// the square of the scale), and an index quantised to all zeros gets a zero basis vector.
TEST(BasisRefit, FitIsScaleFreeAndLeavesAZeroRowsVectorZero) {
  Factorisation f = make_factorisation(60, 20, 12, 700);
  const auto vertices = uint32_t(f.centred.cols());
  for (Eigen::Index v = 0; v < f.centred.cols(); ++v) f.indices[size_t(5) * size_t(vertices) + size_t(v)] = 0;
  const FittedBasis unit = refit_basis(f.pca_basis, f.row_means, vertices,
                                       coefficient_products(f.pca_coefficients, f.indices.data(), f.bases, f.step, 1));
  const double scale = 1e30;
  const FittedBasis huge =
      refit_basis(f.pca_basis, scale * f.row_means, vertices,
                  coefficient_products(scale * f.pca_coefficients, f.indices.data(), f.bases, scale * f.step, 1));
  EXPECT_LT((huge.basis - unit.basis).norm(), 1e-9 * unit.basis.norm());
  EXPECT_LT((huge.means / scale - unit.means).norm(), 1e-9 * unit.means.norm());
  EXPECT_EQ(unit.basis.col(5).norm(), 0.0);
  EXPECT_TRUE(unit.basis.allFinite() && unit.means.allFinite());
}

TEST(BasisRefit, ErrorFromProductsIsTheReconstructionError) {
  const Factorisation f = make_factorisation(60, 20, 12, 700);
  const auto vertices = uint32_t(f.centred.cols());
  const Eigen::MatrixXd c = f.coefficients();
  const CoefficientProducts products = coefficient_products(f.pca_coefficients, f.indices.data(), f.bases, f.step, 1);
  // Any coded basis and means: here the fit, disturbed as quantisation would.
  FittedBasis coded = refit_basis(f.pca_basis, f.row_means, vertices, products);
  coded.basis = (coded.basis / 0.01).array().round() * 0.01;
  coded.means = (coded.means / 0.05).array().round() * 0.05;
  const Eigen::MatrixXd m = f.centred.colwise() + f.row_means;
  const double direct = ((m - coded.basis * c).colwise() - coded.means).squaredNorm();
  const double modelled = factorisation_error(f.pca_basis, f.centred.squaredNorm(), f.row_means, vertices,
                                              coded.basis, coded.means, products);
  EXPECT_NEAR(modelled, direct, 1e-8 * f.centred.squaredNorm());
  EXPECT_GT(direct, 1e-6 * f.centred.squaredNorm()) << "nothing left to measure: tests nothing";
}

}  // namespace
}  // namespace cobra
