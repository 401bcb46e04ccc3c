#include "codec/parameter_choice.hpp"

#include <algorithm>
#include <cmath>

namespace cobra {

double truncation_error(const Eigen::VectorXd& eigenvalues, uint32_t bases) {
  double tail = 0;
  for (Eigen::Index i = bases; i < eigenvalues.size(); ++i) tail += eigenvalues(i);
  return tail;
}

uint32_t bases_for_budget(const Eigen::VectorXd& eigenvalues, double budget) {
  const uint32_t available = uint32_t(eigenvalues.size());
  double tail = eigenvalues.sum();
  for (uint32_t n = 0; n < available; ++n) {
    if (n >= 1 && tail <= kTruncationShare * budget) return n;
    tail -= eigenvalues(n);
  }
  return std::max<uint32_t>(available, 1);
}

double coefficient_step_for_error(double error, uint32_t vertices, uint32_t bases) {
  return std::sqrt(12.0 * error / (double(vertices) * std::max<uint32_t>(bases, 1)));
}

double basis_step_for_error(double error, const std::vector<double>& unit_steps, double unit_means_step,
                            const Eigen::VectorXd& eigenvalues, uint32_t frames, uint32_t vertices) {
  double unit_error = 3.0 * frames * vertices * unit_means_step * unit_means_step / 12.0;
  for (size_t i = 0; i < unit_steps.size(); ++i)
    unit_error += 3.0 * frames * unit_steps[i] * unit_steps[i] / 12.0 * eigenvalues(Eigen::Index(i));
  return unit_error > 0 ? std::sqrt(error / unit_error) : 1.0;
}

}  // namespace cobra
