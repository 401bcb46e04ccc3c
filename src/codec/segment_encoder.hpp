// One temporal segment's encoder: PCA once, then any number of trial encodes at different knobs (N_B, coefficient
// step, basis step), each measured on the encoder's own reconstruction. Rate control drives it.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "analysis/trajectory_pca.hpp"
#include "cobra/animation.hpp"
#include "codec/segment_model.hpp"
#include "coders/basis/basis_coder.hpp"
#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

struct Knobs {
  uint32_t bases = 0;
  double coefficient_step = 0;
  double basis_step = 0;  // unused by the raw basis methods
  BasisMethod basis_method = BasisMethod::kCobra;
};

struct SegmentEncoding {
  Knobs knobs;
  std::vector<uint8_t> basis_payload, coefficient_payload;
  SegmentModel model;  // exactly what the decoder will hold
  CodedBasis coded;
  double squared_error = 0;  // ||A - A^||^2 over the segment
  double max_error = 0;      // largest vertex distance
  size_t bytes() const { return basis_payload.size() + coefficient_payload.size(); }
};

class SegmentEncoder {
 public:
  // frames [first_frame, first_frame + F) of `animation` (whose connectivity gave `plan`).
  SegmentEncoder(const Animation& animation, uint32_t first_frame, uint32_t frames, const TraversalPlan& plan,
                 uint32_t segment_index);

  uint32_t frames() const { return frames_; }
  uint32_t vertices() const { return uint32_t(trajectories_.cols()); }
  uint32_t max_bases() const { return uint32_t(pca_.basis.cols()); }
  const Eigen::VectorXd& eigenvalues() const { return pca_.eigenvalues; }
  double truncation_error(uint32_t bases) const;  // sum of the dropped eigenvalues

  // Modelled squared errors (uniform quantisation noise through an orthonormal basis), to place the first trial.
  double modelled_coefficient_error(uint32_t bases, double step) const;
  double modelled_basis_error(uint32_t bases, double basis_step) const;
  // Finest steps worth choosing (2^-26 of the values' magnitude).
  double finest_coefficient_step(uint32_t bases) const;
  double finest_basis_step(uint32_t bases) const;

  enum class Measure {
    kExact,     // reconstruct as the decoder will (float32), squared and max error to the bit
    kModelled,  // squared error from Gram matrices in double precision, no max error: for search trials
  };
  // Encodes at the knobs and measures the result. Throws kInvalidArgument if a step is too fine.
  SegmentEncoding encode(const Knobs& knobs, Measure measure = Measure::kExact) const;

 private:
  // COBRA's constants for the first n basis vectors at basis step q: the fitted power law (Eq. 17-22) and Q_m.
  struct CobraSteps {
    PowerLaw basis;
    double means;
  };
  CobraSteps cobra_steps(uint32_t n, double q) const;

  const Animation& animation_;
  uint32_t first_frame_, frames_;
  const TraversalPlan& plan_;
  uint32_t segment_index_;
  Eigen::MatrixXd trajectories_;   // 3F x V
  TrajectoryPca pca_;
  Eigen::MatrixXd coefficients_;   // all PCA coefficients, max_bases x V (Eq. 17's c, uncoded)
  double squared_norm_ = 0;        // ||M||^2
  Eigen::VectorXd row_sums_;       // M 1
};

}  // namespace cobra
