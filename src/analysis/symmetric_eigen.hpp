// Dense eigen-solves of symmetric matrices (the lower triangle is read), largest first. With OpenBLAS (see
// dense_product.hpp) LAPACK's MRRR solver (dsyevr) on one thread: 2x Eigen's solver for the eigenvalues of a
// 600-square Gram, and only the vectors asked for are computed (cobra_dense_bench). Otherwise Eigen's self-adjoint
// solver. Cost O(n^3).
#pragma once
#include <Eigen/Dense>
#include <functional>

namespace cobra {

// Every eigenvalue, decreasing.
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& m);

// The `count` largest eigenvalues (decreasing) and their unit eigenvectors as columns.
struct SymmetricEigenpairs {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
SymmetricEigenpairs leading_symmetric_eigenpairs(const Eigen::MatrixXd& m, Eigen::Index count);

// Every eigenvalue (decreasing) and the vectors of the `count(values)` largest: with LAPACK a values-only solve
// (skipped when `known_values` holds all of them, from symmetric_eigenvalues), then the vectors asked for; with Eigen
// one full solve.
SymmetricEigenpairs symmetric_eigenpairs(const Eigen::MatrixXd& m,
                                         const std::function<Eigen::Index(const Eigen::VectorXd&)>& count,
                                         const Eigen::VectorXd& known_values = Eigen::VectorXd());

}  // namespace cobra
