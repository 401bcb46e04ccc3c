// COBRA's non-uniform quantisation constants (paper Eq. 17-23, means constant as corrected in NOTES.md).
#pragma once
#include <cstdint>
#include <vector>

namespace cobra {

// Q_i = Q * S / ((N_B + 1) * s_i), s_i = sum over vertices of |c_i|, S = sum of s_i (Eq. 17-19).
std::vector<double> exact_basis_steps(const std::vector<double>& coefficient_abs_sums, double q);

// Q_i ~ k * i^q + a (i from 1), fitted in log space and shifted so that Q_1 is exact (Eq. 20-22).
struct PowerLaw {
  double k = 0, q = 0, a = 0;
  double step(uint32_t index_from_one) const;
};
// Always returns a law whose steps are positive and finite for i = 1..count.
PowerLaw fit_power_law(const std::vector<double>& exact_steps);
bool power_law_is_valid(const PowerLaw& law, uint32_t count);

// The constants as COBRA's basis coding stores them, in float32 (format 8): the encoder quantises with these, so its
// steps are the decoder's. A law float32 rounding would leave with a step at or below zero (only when a is negative
// and nearly cancels k) becomes one uniform step, the finest of the law's.
PowerLaw stored_power_law(const PowerLaw& law, uint32_t count);
double stored_step(double step);  // positive and finite in, positive and finite float32 out

// A basis's N_B steps as they travel (the parametric basis method): the power law, one uniform step, or each one.
enum class StepLayout : uint8_t { kPowerLaw = 0, kUniform = 1, kExplicit = 2 };
struct BasisSteps {
  StepLayout layout = StepLayout::kPowerLaw;
  PowerLaw law;               // kPowerLaw
  std::vector<double> steps;  // kUniform: one; kExplicit: N_B
  double means = 0;           // Q_m
  double step(uint32_t index_from_one) const;
};

// Q_m = Q * S / ((N_B + 1) * V): the means enter every vertex with weight 1.
double means_step(double q, double abs_sum_total, uint32_t bases, uint32_t vertices);

}  // namespace cobra
