// The basis and means fitted again to the coefficients as quantised: alternating least squares on the quantised
// factorisation M ~ B C^ + m 1^T. The PCA's basis is optimal for unquantised coefficients; once they are rounded
// (by rate, towards their predictions: rate_distortion_rounding.hpp), the B and m that minimise ||M - B C^ - m 1^T||^2
// take back part of the rounding error. At fixed knobs one refit took fox_walk's KG from 0.301 to 0.288 for 7 more
// bytes, three to 0.277 for 17 (docs/results/short_clip_levers.md). The decoder needs nothing: it decodes B^ and C^ as ever.
//
// X = M - m 1^T is the centred trajectory matrix (3F x V), U its K leading PCA vectors and P = U^T X (K x V); every
// product with X goes through U P, which leaves out only the energy beyond K, as the closed loop does
// (segment_encoder.cpp).
#pragma once
#include <Eigen/Dense>
#include <cstdint>

namespace cobra {

// What refitting to quantised coefficients C (N x V, the indices times the step) and measuring the result need.
struct CoefficientProducts {
  Eigen::MatrixXd projected;  // P C^T, K x N
  Eigen::MatrixXd gram;       // C C^T, N x N
  Eigen::VectorXd sums;       // C 1, N
};
// indices: N x V, index-major. Row blocks on up to `threads` threads, each summed over V in fixed tiles: the same
// bits for any thread count. Cost O((K + N) N V); memory O((K + N) N) besides a tile.
CoefficientProducts coefficient_products(const Eigen::MatrixXd& pca_coefficients, const int32_t* indices,
                                         uint32_t bases, double step, int threads);

struct FittedBasis {
  Eigen::MatrixXd basis;  // 3F x N
  Eigen::VectorXd means;  // 3F
};
// The B and m of least ||M - B C - m 1^T||^2: [B m] [C C^T, C 1; (C 1)^T, V] = [U P C^T + m_0 (C 1)^T, V m_0],
// m_0 the row means. A coefficient row of zeros leaves its basis vector zero.
// Cost O(3F K N + N^3).
FittedBasis refit_basis(const Eigen::MatrixXd& pca_basis, const Eigen::VectorXd& row_means, uint32_t vertices,
                        const CoefficientProducts& products);

// ||X' - B^ C||^2 with X' = M - m^ 1^T, of a coded basis B^ and means m^, from the products: ||X||^2 + V ||m_0 - m^||^2
// - 2 (<B^T U, (P C^T)^T> + (B^T (m_0 - m^)) . C 1) + <B^T B, C C^T>. energy: ||X||^2. Cost O(3F K N + 3F N^2).
double factorisation_error(const Eigen::MatrixXd& pca_basis, double energy, const Eigen::VectorXd& row_means,
                           uint32_t vertices, const Eigen::MatrixXd& coded_basis, const Eigen::VectorXd& coded_means,
                           const CoefficientProducts& products);

}  // namespace cobra
