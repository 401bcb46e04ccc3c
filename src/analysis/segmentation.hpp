// Temporal segments: one PCA over a long clip whose motion changes wastes bits, many short PCAs repeat the
// coefficients (V values per basis vector per segment). Within a window of frames the candidates split it into 2^j
// equal runs; each candidate's rate at the window's error budget is modelled from its runs' eigenvalues and the
// cheapest wins. The same model splits the budget between the runs at one rate-distortion slope.
//
// Model (high-rate, Gaussian coefficients, reverse water-filling): at a per-coefficient error theta, basis vector i
// of a run is kept when the error it removes, (lambda_i - V theta), is worth more at the slope 1 / (2 ln2 theta) bits
// per unit error than it costs: V (1/2 log2(lambda_i / (V theta)) + 0.25) coefficient bits plus kBasisValueBits for
// each of its 3F basis values. theta is set by bisection so the errors add up to the budget.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <vector>

namespace cobra {

struct FrameRun {
  uint32_t first_frame = 0;  // relative to the window
  uint32_t frames = 0;
};

// parts runs of (almost) equal length tiling [0, frames).
std::vector<FrameRun> split_evenly(uint32_t frames, uint32_t parts);

// The leading eigenvalues of a run's Gram, at least `count` of them (more if cheap), decreasing.
using RunEigenvalues = std::function<Eigen::VectorXd(size_t run, Eigen::Index count)>;

struct RunModel {
  double energy = 0;  // the run's centred energy ||X||^2 (sum of all its eigenvalues)
  Eigen::Index rank = 0;
};

struct SegmentationModel {
  double bits = 0;                    // modelled rate of all runs
  std::vector<double> run_errors;     // each run's share of the budget, at one slope
  std::vector<uint32_t> run_bases;    // modelled N_B per run
};

constexpr double kBasisValueBits = 4.0;  // measured on the shared data: 4-5 bits per COBRA basis value

// The model of one candidate (its runs) at a total squared error budget; eigenvalues are fetched as needed.
SegmentationModel model_segmentation(const std::vector<FrameRun>& runs, const std::vector<RunModel>& models,
                                     const RunEigenvalues& eigenvalues, uint32_t vertices, double budget);

}  // namespace cobra
