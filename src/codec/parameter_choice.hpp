// First guesses of the three knobs for a target KG error, from a closed-form error model (squared Frobenius norms over
// the 3F x V trajectory matrix):
//   truncation  sum of the dropped eigenvalues
//   coefficients  V * N_B * step^2 / 12          (uniform quantisation noise, orthonormal basis)
//   basis        sum_i 3F * Q_i^2 / 12 * lambda_i  (+ means: 3F * V * Q_m^2 / 12), Q_i proportional to Q
// The encoder then checks its own reconstruction and tightens what it chose if the target is missed.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace cobra {

// Shares of the squared-error budget (the rest goes to the basis and means).
constexpr double kTruncationShare = 0.45;
constexpr double kCoefficientShare = 0.40;

// Smallest N_B whose truncation error is within share * budget (at least 1, at most eigenvalues.size()).
uint32_t bases_for_budget(const Eigen::VectorXd& eigenvalues, double budget);
double truncation_error(const Eigen::VectorXd& eigenvalues, uint32_t bases);
double coefficient_step_for_error(double error, uint32_t vertices, uint32_t bases);
// Q such that the modelled basis + means error equals `error`, given the steps at Q = 1.
double basis_step_for_error(double error, const std::vector<double>& unit_steps, double unit_means_step,
                            const Eigen::VectorXd& eigenvalues, uint32_t frames, uint32_t vertices);

}  // namespace cobra
