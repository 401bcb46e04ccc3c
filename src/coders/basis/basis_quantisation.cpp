#include "coders/basis/basis_quantisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace cobra {

std::vector<double> exact_basis_steps(const std::vector<double>& s, double q) {
  const double total = std::accumulate(s.begin(), s.end(), 0.0);
  const double n = double(s.size());
  std::vector<double> steps(s.size());
  // A vector whose coefficients all vanish contributes nothing: give it the coarsest step of the others.
  double smallest_nonzero = INFINITY;
  for (double v : s)
    if (v > 0) smallest_nonzero = std::min(smallest_nonzero, v);
  for (size_t i = 0; i < s.size(); ++i) {
    double si = s[i] > 0 ? s[i] : smallest_nonzero;
    steps[i] = std::isfinite(si) ? q * total / ((n + 1) * si) : q;
  }
  return steps;
}

double PowerLaw::step(uint32_t i) const { return k * std::pow(double(i), q) + a; }

bool power_law_is_valid(const PowerLaw& law, uint32_t count) {
  for (uint32_t i = 1; i <= count; ++i) {
    double s = law.step(i);
    if (!(s > 0) || !std::isfinite(s)) return false;
  }
  return true;
}

double stored_step(double step) {
  return double(std::clamp(float(step), std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max()));
}

namespace {

// One conversion per call: GCC 12.2 at -O2 vectorises two double(float(x)) side by side (k and q) into a pair that
// it then folds away, leaving them unrounded (the decoder's law differed from the encoder's).
[[gnu::noinline]] double rounded_to_float32(double x) { return double(float(x)); }

}  // namespace

PowerLaw stored_power_law(const PowerLaw& law, uint32_t count) {
  PowerLaw stored;
  stored.k = rounded_to_float32(law.k);
  stored.q = rounded_to_float32(law.q);
  stored.a = rounded_to_float32(law.a);
  if (power_law_is_valid(stored, count)) return stored;
  double finest = std::numeric_limits<double>::infinity();
  for (uint32_t i = 1; i <= count; ++i) finest = std::min(finest, law.step(i));
  return PowerLaw{0, 0, stored_step(finest)};
}

PowerLaw fit_power_law(const std::vector<double>& steps) {
  const uint32_t n = uint32_t(steps.size());
  PowerLaw law;
  if (n == 0) return law;
  if (n == 1) return {steps[0], 0.0, 0.0};
  // Least squares of log Q_i = log k + q log i.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (uint32_t i = 0; i < n; ++i) {
    double x = std::log(double(i + 1)), y = std::log(steps[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  double denominator = n * sxx - sx * sx;
  law.q = denominator > 0 ? (n * sxy - sx * sy) / denominator : 0.0;
  law.k = std::exp((sy - law.q * sx) / n);
  law.a = steps[0] - law.k;
  if (power_law_is_valid(law, n)) return law;
  // The shift pushed a step to zero or below: drop the shift, keep the fit.
  law.a = 0;
  if (power_law_is_valid(law, n)) return law;
  return {steps[0], 0.0, 0.0};
}

double means_step(double q, double abs_sum_total, uint32_t bases, uint32_t vertices) {
  double step = q * abs_sum_total / ((double(bases) + 1) * double(vertices));
  return step > 0 && std::isfinite(step) ? step : q;
}

double BasisSteps::step(uint32_t index_from_one) const {
  switch (layout) {
    case StepLayout::kPowerLaw: return law.step(index_from_one);
    case StepLayout::kUniform: return steps.at(0);
    case StepLayout::kExplicit: return steps.at(index_from_one - 1);
  }
  return 0;
}

}  // namespace cobra
