#include "coders/basis/lpc_predictor.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace cobra {

std::vector<double> fit_lpc_weights(const double* samples, size_t count, size_t block, int order) {
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(order, order);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(order);
  for (size_t start = 0; start + block <= count; start += block)
    for (size_t j = size_t(order); j < block; ++j) {
      const double* x = samples + start + j;
      for (int a = 0; a < order; ++a) {
        rhs(a) += x[0] * x[-1 - a];
        for (int b = 0; b < order; ++b) normal(a, b) += x[-1 - a] * x[-1 - b];
      }
    }
  normal.diagonal().array() += 1e-12 * std::max(normal.trace(), 1e-300);  // constant signals
  Eigen::VectorXd w = normal.ldlt().solve(rhs);
  std::vector<double> weights(static_cast<size_t>(order));
  for (int t = 0; t < order; ++t)
    weights[size_t(t)] = std::isfinite(w(t)) ? std::clamp(w(t), -kMaxLpcWeight, kMaxLpcWeight) : 0.0;
  return weights;
}

}  // namespace cobra
