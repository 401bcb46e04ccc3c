#include "analysis/segmentation.hpp"

#include <algorithm>
#include <cmath>

namespace cobra {
namespace {

constexpr double kGaussianOffsetBits = 0.254;  // 1/2 log2(2 pi e / 12): a quantised Gaussian's entropy over log2(sigma/step)
constexpr int kBisectionSteps = 60;

struct AtTheta {
  double error = 0, bits = 0;
  std::vector<double> run_errors;
  std::vector<uint32_t> run_bases;
  bool needs_more = false;  // some run's known eigenvalues all sit above the water level
  std::vector<Eigen::Index> short_runs;
};

AtTheta evaluate(const std::vector<FrameRun>& runs, const std::vector<RunModel>& models,
                 const std::vector<Eigen::VectorXd>& values, const std::vector<Eigen::Index>& ranks, uint32_t vertices,
                 double theta) {
  AtTheta out;
  const double slope = 1.0 / (2.0 * std::log(2.0) * theta);  // bits per unit of squared error
  for (size_t s = 0; s < runs.size(); ++s) {
    double kept_energy = 0, bits = 0;
    uint32_t kept = 0;
    const Eigen::VectorXd& lambda = values[s];
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
      const double sigma2 = lambda(i) / vertices;
      if (sigma2 <= theta) break;
      const double coefficient_bits = vertices * std::max(0.0, 0.5 * std::log2(sigma2 / theta) + kGaussianOffsetBits);
      const double basis_bits = 3.0 * runs[s].frames * kBasisValueBits;
      if ((lambda(i) - vertices * theta) * slope <= coefficient_bits + basis_bits) break;
      kept_energy += lambda(i);
      bits += coefficient_bits + basis_bits;
      ++kept;
    }
    if (kept == lambda.size() && kept < ranks[s]) {
      out.needs_more = true;
      out.short_runs.push_back(Eigen::Index(s));
    }
    if (kept) bits += 3.0 * runs[s].frames * kBasisValueBits;  // the means
    const double error = double(kept) * vertices * theta + std::max(0.0, models[s].energy - kept_energy);
    out.error += error;
    out.bits += bits;
    out.run_errors.push_back(error);
    out.run_bases.push_back(kept);
  }
  return out;
}

}  // namespace

std::vector<FrameRun> split_evenly(uint32_t frames, uint32_t parts) {
  parts = std::max(1u, std::min(parts, frames));
  std::vector<FrameRun> runs;
  for (uint32_t p = 0; p < parts; ++p) {
    const uint32_t begin = uint32_t(uint64_t(frames) * p / parts), end = uint32_t(uint64_t(frames) * (p + 1) / parts);
    runs.push_back({begin, end - begin});
  }
  return runs;
}

SegmentationModel model_segmentation(const std::vector<FrameRun>& runs, const std::vector<RunModel>& models,
                                     const RunEigenvalues& eigenvalues, uint32_t vertices, double budget) {
  std::vector<Eigen::VectorXd> values(runs.size());
  std::vector<Eigen::Index> ranks(runs.size());
  double energy = 0, largest = 0;
  for (size_t s = 0; s < runs.size(); ++s) {
    ranks[s] = models[s].rank;
    values[s] = eigenvalues(s, 0);
    energy += models[s].energy;
    if (values[s].size()) largest = std::max(largest, values[s](0));
  }
  SegmentationModel model;
  if (budget >= energy || largest <= 0 || vertices == 0) {  // nothing need be kept
    model.run_errors.resize(runs.size());
    for (size_t s = 0; s < runs.size(); ++s) model.run_errors[s] = budget * models[s].energy / std::max(energy, 1e-300);
    model.run_bases.assign(runs.size(), 0);
    return model;
  }
  while (true) {
    // Error grows with theta: bisect log(theta) between a level that keeps everything and one that keeps nothing.
    double lo = std::log(std::max(budget, 1e-300) / (3.0 * vertices * std::max<size_t>(runs.size(), 1) * 4096.0));
    double hi = std::log(largest / vertices * 2.0);
    for (int step = 0; step < kBisectionSteps; ++step) {
      const double mid = 0.5 * (lo + hi);
      (evaluate(runs, models, values, ranks, vertices, std::exp(mid)).error > budget ? hi : lo) = mid;
    }
    AtTheta at = evaluate(runs, models, values, ranks, vertices, std::exp(lo));
    if (!at.needs_more) {
      model.bits = at.bits;
      // The model's errors add up to just under the budget; scale them to spend all of it.
      const double scale = at.error > 0 ? budget / at.error : 1.0;
      for (double& e : at.run_errors) e *= scale;
      model.run_errors = std::move(at.run_errors);
      model.run_bases = std::move(at.run_bases);
      return model;
    }
    for (Eigen::Index s : at.short_runs) {
      const Eigen::Index had = values[size_t(s)].size();
      values[size_t(s)] = eigenvalues(size_t(s), std::min(ranks[size_t(s)], 2 * had + 1));
      if (values[size_t(s)].size() <= had) ranks[size_t(s)] = had;  // no more to be had: treat the rest as tail
    }
  }
}

}  // namespace cobra
