// Trajectory PCA (paper section 3): the 3F x V matrix of vertex trajectories, its row means and leading eigenvectors.
#pragma once
#include <Eigen/Dense>

#include "cobra/animation.hpp"

namespace cobra {

// Column v is vertex v's trajectory [x_1..x_F, y_1..y_F, z_1..z_F]. Cost O(F*V), memory 3F*V doubles.
Eigen::MatrixXd trajectory_matrix(const Animation& animation);

struct TrajectoryPca {
  Eigen::VectorXd means;        // 3F row means
  Eigen::MatrixXd basis;        // 3F x N, orthonormal columns, by decreasing eigenvalue
  Eigen::VectorXd eigenvalues;  // all min(3F, V) eigenvalues of the centred autocorrelation, decreasing
};

// Eigen-decomposition of the centred M*M^T (3F x 3F) or, when V < 3F, of the smaller Gram matrix M^T*M; keeps
// max_bases vectors. Full self-adjoint solve: O(F^2 V + F^3).
TrajectoryPca trajectory_pca(const Eigen::MatrixXd& trajectories, Eigen::Index max_bases);

}  // namespace cobra
