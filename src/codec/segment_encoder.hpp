// One temporal segment's encoder: PCA once, then any number of trial encodes at different knobs (N_B, coefficient
// step, basis step), each measured on the encoder's own reconstruction. Rate control drives it.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "analysis/trajectory_pca.hpp"
#include "codec/segment_model.hpp"
#include "coders/basis/basis_coder.hpp"
#include "coders/coefficients/rate_distortion_rounding.hpp"
#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

// How a quantised basis is coded: COBRA (the default) or one of the paper's comparison coders.
enum class BasisQuantiser {
  kCobraPowerLaw,      // Eq. 19's steps through the fitted power law (sent as k, q, a)
  kCobraExact,         // Eq. 19's steps, each sent
  kUniform,            // one step for every basis vector (Amjoun 2007)
  kInverseEigenvalue,  // steps in proportion to 1 / lambda_i (Heu et al. 2006)
};
struct BasisScheme {
  BasisQuantiser quantiser = BasisQuantiser::kCobraPowerLaw;
  PredictorChoice predictor;                // default: per vector the best physical predictor
  std::vector<double> step_factors;         // per basis vector, multiplies its step (studies; empty: none)
  bool is_cobra() const {
    return quantiser == BasisQuantiser::kCobraPowerLaw && predictor.kind == SignalPredictor::kBestPhysical &&
           step_factors.empty();
  }
};

struct Knobs {
  uint32_t bases = 0;
  double coefficient_step = 0;
  double basis_step = 0;  // Q; unused by the raw basis methods
  BasisMethod basis_method = BasisMethod::kCobra;  // kCobra: quantised as `scheme` says; or raw floats
  BasisScheme scheme;
  RoundingModel rounding;  // the coefficients' rate-distortion rounding (lambda 0: to the nearest)
  // Times the basis and means are fitted again, by least squares, to the coefficients as quantised (0: the PCA's, as
  // the paper codes them). Each refit but the last quantises the coefficients again against the new basis.
  uint32_t basis_refits = 0;
};

struct SegmentEncoding {
  Knobs knobs;
  std::vector<uint8_t> basis_payload, coefficient_payload;
  SegmentModel model;  // exactly what the decoder will hold (exact measure only)
  CodedBasis coded;
  double squared_error = 0;  // ||A - A^||^2 over the segment (exact: the per-frame sums added in frame order)
  double max_error = 0;      // largest vertex distance
  std::vector<double> frame_squared_errors, frame_max_errors;  // exact measure only, per frame of the segment
  size_t bytes() const { return basis_payload.size() + coefficient_payload.size(); }
};

// A run of frames of the input: frame_count x V x 3 floats, frame-major, kept alive by the caller while encoding.
struct SegmentFrames {
  const float* positions = nullptr;
  uint32_t first_frame = 0;  // in the whole animation
  uint32_t frame_count = 0;
  uint32_t vertices = 0;
  uint32_t index = 0;  // segment number in the stream
  // A vertex cluster's share of a segment (the vertices are the cluster's): the payloads leave out what the
  // segment's sections start with (BASE: the segment index, then after the basis count the cluster count; COEF: the
  // index and the basis count), which the encoder writes once for all its clusters.
  bool cluster_part = false;
};

class SegmentEncoder {
 public:
  // `trajectories` (over frames.positions) and `gram` are the segment's; the PCA keeps what `request` asks. plan
  // comes from the animation's connectivity.
  SegmentEncoder(const SegmentFrames& frames, TrajectoryView trajectories, const TrajectoryGram& gram,
                 const PcaRequest& request, const TraversalPlan& plan, int threads);

  uint32_t frames() const { return input_.frame_count; }
  uint32_t vertices() const { return input_.vertices; }
  uint32_t max_bases() const { return uint32_t(pca_.basis.cols()); }
  int threads() const { return threads_; }  // what each encode may use
  double energy() const { return pca_.energy; }
  double truncation_error(uint32_t bases) const { return pca_.tail(bases); }

  // Modelled squared errors (uniform quantisation noise through an orthonormal basis), to place the first trial.
  double modelled_coefficient_error(uint32_t bases, double step) const;
  double modelled_basis_error(uint32_t bases, double basis_step, const BasisScheme& scheme = BasisScheme()) const;
  // Finest steps worth choosing (2^-26 of the values' magnitude).
  double finest_coefficient_step(uint32_t bases) const;
  double finest_basis_step(uint32_t bases, const BasisScheme& scheme = BasisScheme()) const;
  // The steps of the first n basis vectors and of the means at constant q under a scheme.
  BasisSteps basis_steps(uint32_t n, double q, const BasisScheme& scheme) const;

  enum class Measure {
    kExact,     // reconstruct as the decoder will (float32), squared and max error to the bit
    kModelled,  // squared error from Gram matrices in double precision, no max error: for search trials
  };
  // Encodes at the knobs and measures the result. Throws kInvalidArgument if a step is too fine.
  SegmentEncoding encode(const Knobs& knobs, Measure measure = Measure::kExact) const;

 private:
  struct CoefficientPass {
    std::vector<int32_t> quantised;  // index-major, N x V
    std::vector<uint8_t> payload;
    double modelled_error = 0;  // with `modelled`: ||X' - B^ C^||^2 from Gram matrices
  };
  // The basis section's payload for `basis` and `means` at the knobs, and what the decoder will hold.
  CodedBasis code_basis(const Knobs& knobs, const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                        std::vector<uint8_t>& payload) const;
  // What code_basis gives the decoder, without coding it where the method allows (COBRA's).
  CodedBasis quantise_basis_only(const Knobs& knobs, const Eigen::MatrixXd& basis, const Eigen::VectorXd& means) const;
  // The coefficients against a coded basis, closed loop, and their section's payload.
  CoefficientPass code_coefficients(const Knobs& knobs, const CodedBasis& coded, bool modelled) const;

  SegmentFrames input_;
  const TraversalPlan& plan_;
  int threads_;
  TrajectoryView trajectories_;       // centred 3F x V, built in tiles, and the row means
  TrajectoryPca pca_;
  Eigen::MatrixXd pca_coefficients_;      // U^T X, K x V, for the K vectors kept
  std::vector<double> coefficient_sums_;  // s_i of Eq. 17: sum over vertices of |c_i|, per kept basis vector
  std::vector<double> coefficient_peaks_; // running max of |c| over the first i + 1 basis vectors
  double position_magnitude_ = 0;         // largest |row mean|: what nothing finer than float32 can resolve
};

}  // namespace cobra
