#include "analysis/basis_refit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "analysis/blocked_products.hpp"
#include "analysis/dense_product.hpp"
#include "common/parallel.hpp"

namespace cobra {

CoefficientProducts coefficient_products(const Eigen::MatrixXd& pca_coefficients, const int32_t* indices,
                                         uint32_t bases, double step, int threads) {
  const Eigen::Index k = pca_coefficients.rows(), v = pca_coefficients.cols(), n = bases, rows = k + n;
  // [P; C] C^T in one pass: the left operand's rows are P's, then C's.
  Eigen::MatrixXd stacked(rows, n);
  const Eigen::Index row_blocks = (rows + kRowTile - 1) / kRowTile;
  parallel_for(row_blocks, threads, [&](int64_t b) {
    const Eigen::Index first = Eigen::Index(b) * kRowTile, count = std::min(kRowTile, rows - first);
    Eigen::MatrixXd left(count, kColumnTile), right(n, kColumnTile), sum = Eigen::MatrixXd::Zero(count, n);
    for (Eigen::Index c0 = 0; c0 < v; c0 += kColumnTile) {
      const Eigen::Index width = std::min(kColumnTile, v - c0);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index c = 0; c < width; ++c) right(i, c) = indices[size_t(i) * size_t(v) + size_t(c0 + c)] * step;
      for (Eigen::Index r = 0; r < count; ++r) {
        const Eigen::Index row = first + r;
        if (row < k) {
          left.row(r).head(width) = pca_coefficients.row(row).segment(c0, width);
        } else {
          left.row(r).head(width) = right.row(row - k).head(width);
        }
      }
      multiply(left.leftCols(width), Op::kPlain, right.leftCols(width), Op::kTransposed, sum, 1.0);
    }
    stacked.middleRows(first, count) = sum;
  });
  CoefficientProducts p;
  p.projected = stacked.topRows(k);
  // Summed in another order on each side of the diagonal: made exactly symmetric.
  p.gram = 0.5 * (stacked.bottomRows(n) + stacked.bottomRows(n).transpose());
  p.sums.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    int64_t total = 0;
    for (Eigen::Index c = 0; c < v; ++c) total += indices[size_t(i) * size_t(v) + size_t(c)];
    p.sums(i) = double(total) * step;
  }
  return p;
}

FittedBasis refit_basis(const Eigen::MatrixXd& pca_basis, const Eigen::VectorXd& row_means, uint32_t vertices,
                        const CoefficientProducts& products) {
  const Eigen::Index n = products.gram.rows(), rows = pca_basis.rows();
  Eigen::MatrixXd normal(n + 1, n + 1);
  normal.topLeftCorner(n, n) = products.gram;
  normal.topRightCorner(n, 1) = products.sums;
  normal.bottomLeftCorner(1, n) = products.sums.transpose();
  normal(n, n) = double(vertices);
  // A ridge relative to each entry: the means' V and the coefficients' C C^T differ by the square of the positions'
  // scale (1e60 at coordinates of 1e30), so one ridge for all would swamp the means. An all-zero coefficient row
  // stays a zero pivot, which Eigen's LDLT solves as zero (its basis vector).
  normal.diagonal() *= 1.0 + 1e-12;
  Eigen::MatrixXd right(rows, n + 1);
  right.leftCols(n) = pca_basis * products.projected + row_means * products.sums.transpose();
  right.col(n) = row_means * double(vertices);
  const Eigen::MatrixXd solved = normal.ldlt().solve(right.transpose()).transpose();
  return {solved.leftCols(n), solved.col(n)};
}

double factorisation_error(const Eigen::MatrixXd& pca_basis, double energy, const Eigen::VectorXd& row_means,
                           uint32_t vertices, const Eigen::MatrixXd& coded_basis, const Eigen::VectorXd& coded_means,
                           const CoefficientProducts& products) {
  const Eigen::VectorXd shift = row_means - coded_means;
  const Eigen::MatrixXd onto_pca = coded_basis.transpose() * pca_basis;  // N x K
  const double cross = (onto_pca.array() * products.projected.transpose().array()).sum() +
                       (coded_basis.transpose() * shift).dot(products.sums);
  const double quadratic = ((coded_basis.transpose() * coded_basis).array() * products.gram.array()).sum();
  return energy + double(vertices) * shift.squaredNorm() - 2 * cross + quadratic;
}

}  // namespace cobra
