#include "analysis/trajectory_pca.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>

namespace cobra {

Eigen::MatrixXd trajectory_matrix(const Animation& a) {
  const Eigen::Index F = a.frames;
  Eigen::MatrixXd m(3 * F, a.vertices);
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v) {
      const float* p = a.vertex(f, v);
      for (int k = 0; k < 3; ++k) m(k * F + f, v) = p[k];
    }
  return m;
}

TrajectoryPca trajectory_pca(const Eigen::MatrixXd& trajectories, Eigen::Index max_bases) {
  TrajectoryPca pca;
  pca.means = trajectories.rowwise().mean();
  Eigen::MatrixXd centred = trajectories.colwise() - pca.means;
  const Eigen::Index rows = centred.rows(), cols = centred.cols();
  const Eigen::Index rank_bound = std::min(rows, cols);
  const Eigen::Index keep = std::clamp<Eigen::Index>(max_bases, 0, rank_bound);
  if (rows <= cols) {
    Eigen::MatrixXd autocorrelation = Eigen::MatrixXd::Zero(rows, rows);
    autocorrelation.selfadjointView<Eigen::Lower>().rankUpdate(centred);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(autocorrelation.selfadjointView<Eigen::Lower>());
    // Eigen sorts ascending; the basis wants the largest first.
    pca.eigenvalues = solver.eigenvalues().reverse().cwiseMax(0.0);
    pca.basis = solver.eigenvectors().rowwise().reverse().leftCols(keep);
  } else {
    // Fewer vertices than trajectory samples: M^T M shares the non-zero eigenvalues, u = M w / sqrt(lambda).
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(cols, cols);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram.selfadjointView<Eigen::Lower>());
    pca.eigenvalues = solver.eigenvalues().reverse().cwiseMax(0.0);
    Eigen::MatrixXd w = solver.eigenvectors().rowwise().reverse().leftCols(keep);
    // M w has the right directions but loses orthogonality where eigenvalues are tiny (centring makes at least one
    // zero): re-orthonormalise in order, which keeps the leading directions and completes the rest to a basis.
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(centred * w);
    pca.basis = qr.householderQ() * Eigen::MatrixXd::Identity(rows, keep);
  }
  // Fix each vector's sign (largest-magnitude entry positive) so results do not depend on the solver's whims.
  for (Eigen::Index i = 0; i < keep; ++i) {
    Eigen::Index at;
    pca.basis.col(i).cwiseAbs().maxCoeff(&at);
    if (pca.basis(at, i) < 0) pca.basis.col(i) *= -1.0;
  }
  return pca;
}

}  // namespace cobra
