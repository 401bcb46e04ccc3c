#include "codec/segment_encoder.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "analysis/basis_refit.hpp"
#include "analysis/blocked_products.hpp"
#include "analysis/dense_product.hpp"
#include "cobra/error.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "common/byte_stream.hpp"
#include "common/parallel.hpp"
#include "metrics/frame_sums.hpp"

namespace cobra {
namespace {

// Steps never resolve values finer than 2^-26 of their magnitude: beyond float32's precision there is nothing to
// gain, and the integer indices stay far inside the coders' ranges.
constexpr double kFinestRelativeStep = 1.0 / (1 << 26);

// Least-squares coefficients against the decoded basis and means (closed loop): C = (B^T B)^-1 B^T (M - m^ 1^T),
// with M - m^ 1^T = X + (m - m^) 1^T for the centred X. B^T X is taken as (B^T U) (U^T X) over the K vectors U the
// PCA kept: K x V instead of 3F x V per trial. What that leaves out, E^T R with E = B^ - B (small: quantisation
// noise) and R the energy beyond K (small: K is well past what the target needs), is second order; the final exact
// measurement holds the result to its target anyway.
//
// Column tile by column tile, quantised as it goes: the N x V right-hand side and solution are never held whole
// (2 x 8 bytes per coefficient; at 35k vertices and N_B 150, 84 MB a trial). With `modelled_error`, also add
// to it, tile by tile in tile order (the same bits for any thread count), -2 <C^, B^T X'> + <C^, B^T B C^>: the
// data-dependent part of ||X' - B^ C^||^2.
// Also each value's offset from its nearest integer (rate_distortion_rounding.hpp), in `fractions`.
std::vector<int32_t> closed_loop_indices(const TrajectoryView& x, const Eigen::MatrixXd& pca_basis,
                                         const Eigen::MatrixXd& pca_coefficients, const CodedBasis& coded, double step,
                                         int threads, double* modelled_error, std::vector<int32_t>& fractions) {
  const Eigen::MatrixXd& b = coded.basis;
  const Eigen::Index n = b.cols(), v_count = pca_coefficients.cols();
  const Eigen::MatrixXd gram = b.transpose() * b;
  const Eigen::MatrixXd projected_basis = b.transpose() * pca_basis;
  const Eigen::VectorXd mean_shift = b.transpose() * (x.means() - coded.means);
  Eigen::MatrixXd normal = gram;
  // A basis vector quantised to all zeros makes B^T B singular; a tiny ridge keeps the solve defined.
  normal.diagonal().array() += 1e-12 * std::max(normal.trace(), 1e-300);
  // The solve folded into the projection once per trial, (B^T B)^-1 B^T U (N x K): per tile one product instead of a
  // product and two triangular solves.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  const Eigen::MatrixXd to_solution = ldlt.solve(projected_basis);
  const Eigen::VectorXd solution_shift = ldlt.solve(mean_shift);
  std::vector<int32_t> quantised(size_t(v_count) * size_t(n));
  fractions.assign(quantised.size(), 0);
  std::vector<double> tile_terms(size_t((v_count + kColumnTile - 1) / kColumnTile), 0.0);
  for_column_tiles(v_count, threads, [&](Eigen::Index first, Eigen::Index width) {
    Eigen::MatrixXd solution(n, width);
    multiply(to_solution, Op::kPlain, pca_coefficients.middleCols(first, width), Op::kPlain, solution);
    solution.colwise() += solution_shift;
    Eigen::MatrixXd dequantised(n, width);
    for (Eigen::Index v = 0; v < width; ++v)
      for (Eigen::Index i = 0; i < n; ++i) {
        const double unrounded = solution(i, v) / step, q = std::nearbyint(unrounded);
        if (!(std::fabs(q) < double(kMaxCoefficientIndex)))
          throw Error(ErrorCode::kInvalidArgument, "coefficient step too fine for the range of the animation");
        const size_t at = size_t(i) * size_t(v_count) + size_t(first + v);
        quantised[at] = int32_t(q);
        fractions[at] = int32_t(std::lround((unrounded - q) * (1 << kFractionBits)));
        dequantised(i, v) = q * step;
      }
    if (modelled_error) {
      // B^T X' is (B^T B) C, so -2 <C^, B^T X'> + <C^, B^T B C^> = <C^, B^T B (C^ - 2 C)> (the ridge is below the
      // rounding of the sums).
      solution = dequantised - 2 * solution;
      Eigen::MatrixXd g_times(n, width);
      multiply(gram, Op::kPlain, solution, Op::kPlain, g_times);
      tile_terms[size_t(first / kColumnTile)] = (dequantised.array() * g_times.array()).sum();
    }
  });
  if (modelled_error)
    for (double t : tile_terms) *modelled_error += t;
  return quantised;
}

// What rounding by rate added to ||X' - B^ C^||^2: with d = C - C^ in steps, d'^T G d' - d^T G d = (d' - d)^T G (d' +
// d) per vertex (G = B^T B), i.e. the sum of (nearest - coded) o G S with S = 2 f + (nearest - coded), f the
// fractions; in column tiles (added in tile order: the same bits on any thread count) with one product each.
double rounding_error_change(const Eigen::MatrixXd& gram, const std::vector<int32_t>& nearest,
                             const std::vector<int32_t>& coded, const std::vector<int32_t>& fractions, uint32_t bases,
                             uint32_t vertices, double step, int threads) {
  std::vector<double> tile_terms(size_t((vertices + kColumnTile - 1) / kColumnTile), 0.0);
  for_column_tiles(vertices, threads, [&](Eigen::Index first, Eigen::Index width) {
    Eigen::MatrixXd moved(bases, width), sum(bases, width);
    bool any = false;
    for (uint32_t i = 0; i < bases; ++i)
      for (Eigen::Index v = 0; v < width; ++v) {
        const size_t at = size_t(i) * vertices + size_t(first + v);
        const double m = double(nearest[at] - coded[at]);
        any |= m != 0;
        moved(i, v) = m;
        sum(i, v) = 2 * fractions[at] * kFractionUnit + m;
      }
    if (!any) return;
    Eigen::MatrixXd g_sum(bases, width);
    multiply(gram, Op::kPlain, sum, Op::kPlain, g_sum);
    tile_terms[size_t(first / kColumnTile)] = (moved.array() * g_sum.array()).sum();
  });
  double change = 0;
  for (double t : tile_terms) change += t;
  return change * step * step;
}

}  // namespace

SegmentEncoder::SegmentEncoder(const SegmentFrames& frames, TrajectoryView trajectories, const TrajectoryGram& gram,
                               const PcaRequest& request, const TraversalPlan& plan, int threads)
    : input_(frames), plan_(plan), threads_(threads), trajectories_(std::move(trajectories)) {
  pca_ = trajectory_pca(trajectories_, gram, request, threads);
  // The unquantised coefficients U^T X: Eq. 17's sums, their range, and the closed loop's projections.
  pca_coefficients_ = transposed_product(pca_.basis, trajectories_, threads);
  double peak = 1e-30;
  for (Eigen::Index i = 0; i < pca_coefficients_.rows(); ++i) {
    coefficient_sums_.push_back(pca_coefficients_.row(i).cwiseAbs().sum());
    coefficient_peaks_.push_back(peak = std::max(peak, pca_coefficients_.row(i).cwiseAbs().maxCoeff()));
  }
  position_magnitude_ = std::max(trajectories_.means().cwiseAbs().maxCoeff(), 1e-30);
}

BasisSteps SegmentEncoder::basis_steps(uint32_t n, double q, const BasisScheme& scheme) const {
  std::vector<double> sums(coefficient_sums_.begin(), coefficient_sums_.begin() + n);  // s_i of Eq. 17
  double total = 0;
  for (double s : sums) total += s;
  BasisSteps steps;
  steps.means = means_step(q, total, n, vertices());
  switch (scheme.quantiser) {
    case BasisQuantiser::kCobraPowerLaw:
      steps.law = fit_power_law(exact_basis_steps(sums, q));
      break;
    case BasisQuantiser::kCobraExact:
      steps.layout = StepLayout::kExplicit;
      steps.steps = exact_basis_steps(sums, q);
      break;
    case BasisQuantiser::kUniform:
      steps.layout = StepLayout::kUniform;
      steps.steps = {q};
      break;
    case BasisQuantiser::kInverseEigenvalue: {
      steps.layout = StepLayout::kExplicit;
      const double mean = n ? pca_.eigenvalues.head(n).mean() : 1.0;
      for (uint32_t i = 0; i < n; ++i) steps.steps.push_back(q * mean / std::max(pca_.eigenvalues(i), 1e-300 * mean));
      break;
    }
  }
  if (!scheme.step_factors.empty()) {
    std::vector<double> each;
    for (uint32_t i = 0; i < n; ++i)
      each.push_back(steps.step(i + 1) * (i < scheme.step_factors.size() ? scheme.step_factors[i] : 1.0));
    steps.layout = StepLayout::kExplicit;
    steps.steps = std::move(each);
  }
  return steps;
}

double SegmentEncoder::modelled_coefficient_error(uint32_t bases, double step) const {
  return double(vertices()) * bases * step * step / 12.0;
}

double SegmentEncoder::modelled_basis_error(uint32_t bases, double q, const BasisScheme& scheme) const {
  const BasisSteps steps = basis_steps(bases, q, scheme);
  const double rows = 3.0 * frames();
  double error = rows * vertices() * steps.means * steps.means / 12.0;
  for (uint32_t i = 0; i < bases; ++i) error += rows * std::pow(steps.step(i + 1), 2) / 12.0 * pca_.eigenvalues(i);
  return error;
}

double SegmentEncoder::finest_coefficient_step(uint32_t bases) const {
  // Against the positions too: the closed loop also fits the means' quantisation error, which a motionless animation
  // (all coefficients zero) leaves as the only thing to code, and nothing finer than float32 positions can matter.
  return std::max(bases ? coefficient_peaks_[bases - 1] : 0.0, position_magnitude_) * kFinestRelativeStep;
}

double SegmentEncoder::finest_basis_step(uint32_t n, const BasisScheme& scheme) const {
  const BasisSteps unit = basis_steps(n, 1.0, scheme);
  double smallest_unit = INFINITY;
  for (uint32_t i = 1; i <= n; ++i) smallest_unit = std::min(smallest_unit, unit.step(i));
  // Basis entries are at most 1 in magnitude; the means are positions.
  const double for_basis = kFinestRelativeStep / smallest_unit;
  return std::max(for_basis, position_magnitude_ * kFinestRelativeStep / unit.means);
}

CodedBasis SegmentEncoder::code_basis(const Knobs& knobs, const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                                      std::vector<uint8_t>& payload) const {
  const uint32_t n = knobs.bases;
  ByteWriter out;
  if (input_.cluster_part) {
    out.put_varint(n);
  } else {
    out.put_varint(input_.index);
    out.put_varint(n);
    out.put_varint(1);  // one cluster: no labels
  }
  CodedBasis coded;
  if (knobs.basis_method == BasisMethod::kCobra) {
    const BasisSteps steps = basis_steps(n, knobs.basis_step, knobs.scheme);
    coded = knobs.scheme.is_cobra()
                ? encode_basis(basis, means, steps.law, steps.means, out, threads_)
                : encode_basis_parametric(basis, means, steps, knobs.scheme.predictor, out);
  } else {
    coded = encode_basis_raw(basis, means, knobs.basis_method, out);
  }
  payload = out.take();
  return coded;
}

CodedBasis SegmentEncoder::quantise_basis_only(const Knobs& knobs, const Eigen::MatrixXd& basis,
                                               const Eigen::VectorXd& means) const {
  if (knobs.basis_method == BasisMethod::kCobra) {
    const BasisSteps steps = basis_steps(knobs.bases, knobs.basis_step, knobs.scheme);
    return knobs.scheme.is_cobra() ? quantise_basis(basis, means, steps.law, steps.means)
                                   : quantise_basis_parametric(basis, means, steps);
  }
  std::vector<uint8_t> unused;
  return code_basis(knobs, basis, means, unused);
}

SegmentEncoder::CoefficientPass SegmentEncoder::code_coefficients(const Knobs& knobs, const CodedBasis& coded,
                                                                  bool modelled) const {
  const uint32_t n = knobs.bases, v_count = vertices();
  CoefficientPass pass;
  // ||X' - B C||^2 = ||X'||^2 - 2 <C, B^T X'> + <C, B^T B C> with X' = M - m^ 1^T = X + (m - m^) 1^T and X 1 = 0:
  // O(N^2 V) instead of a reconstruction; exact but for the final rounding to float32.
  pass.modelled_error = pca_.energy + double(v_count) * (trajectories_.means() - coded.means).squaredNorm();
  std::vector<int32_t> fractions;
  pass.quantised = closed_loop_indices(trajectories_, pca_.basis, pca_coefficients_, coded, knobs.coefficient_step,
                                       threads_, modelled ? &pass.modelled_error : nullptr, fractions);
  const bool modelled_rounding = modelled && knobs.rounding.lambda > 0;
  const std::vector<int32_t> nearest = modelled_rounding ? pass.quantised : std::vector<int32_t>();
  ByteWriter out;
  if (!input_.cluster_part) out.put_varint(input_.index);
  out.put_f32(float(knobs.coefficient_step));  // (exactly: encode() rounded it to float32)
  const RoundingRequest rounding{&fractions, knobs.rounding};
  encode_coefficients(plan_, pass.quantised, n, out, threads_, rounding);
  if (modelled_rounding)
    pass.modelled_error += rounding_error_change(coded.basis.transpose() * coded.basis, nearest, pass.quantised,
                                                 fractions, n, v_count, knobs.coefficient_step, threads_);
  pass.payload = out.take();
  return pass;
}

SegmentEncoding SegmentEncoder::encode(const Knobs& asked, Measure measure) const {
  // The coefficient step as COEF stores it (float32), so that the encoder quantises with the decoder's step.
  Knobs knobs = asked;
  knobs.coefficient_step = stored_step(asked.coefficient_step);
  const uint32_t n = knobs.bases, v_count = vertices();
  SegmentEncoding e;
  e.knobs = knobs;
  const bool modelled = measure == Measure::kModelled;
  // With refits, no coefficient pass measures a modelled error: the last refit's comes from its products.
  const bool refitting = knobs.basis_refits > 0 && n > 0;
  // A basis that is fitted again is only quantised: the last fit alone is coded.
  e.coded = refitting ? quantise_basis_only(knobs, pca_.basis.leftCols(n), trajectories_.means())
                      : code_basis(knobs, pca_.basis.leftCols(n), trajectories_.means(), e.basis_payload);
  CoefficientPass pass = code_coefficients(knobs, e.coded, modelled && !refitting);
  for (uint32_t refit = 1; refitting && refit <= knobs.basis_refits; ++refit) {
    const CoefficientProducts products =
        coefficient_products(pca_coefficients_, pass.quantised.data(), n, knobs.coefficient_step, threads_);
    const FittedBasis fitted = refit_basis(pca_.basis, trajectories_.means(), v_count, products);
    if (refit < knobs.basis_refits) {
      e.coded = quantise_basis_only(knobs, fitted.basis, fitted.means);
      pass = code_coefficients(knobs, e.coded, false);
      continue;
    }
    e.coded = code_basis(knobs, fitted.basis, fitted.means, e.basis_payload);
    if (modelled) {
      pass.modelled_error = factorisation_error(pca_.basis, pca_.energy, trajectories_.means(), v_count,
                                                e.coded.basis, e.coded.means, products);
    }
  }
  e.coefficient_payload = std::move(pass.payload);
  const std::vector<int32_t>& quantised = pass.quantised;
  const double modelled_error = pass.modelled_error;

  if (measure == Measure::kModelled) {
    e.squared_error = std::max(modelled_error, 0.0);
    e.max_error = NAN;
    return e;
  }

  // The decoder's model, built from the same integers in the same way.
  e.model = make_segment_model(input_.first_frame, frames(), e.coded.basis, e.coded.means, quantised.data(), v_count,
                               knobs.coefficient_step);

  // Measure what the decoder will produce, frame by frame (no full copy of the animation); per-frame sums added in
  // frame order, as kg_error adds them, so the figures agree to the bit.
  e.frame_squared_errors.assign(frames(), 0.0);
  e.frame_max_errors.assign(frames(), 0.0);
  parallel_for(frames(), threads_, [&](int64_t f) {
    std::vector<float> frame(size_t(v_count) * 3);
    reconstruct_frames(e.model, uint32_t(f), 1, Eigen::Index(n), frame.data());
    const float* original = input_.positions + size_t(f) * v_count * 3;
    e.frame_squared_errors[size_t(f)] = frame_squared_error(original, frame.data(), v_count);
    e.frame_max_errors[size_t(f)] = frame_max_vertex_error(original, frame.data(), v_count);
  });
  for (uint32_t f = 0; f < frames(); ++f) {
    e.squared_error += e.frame_squared_errors[f];
    e.max_error = std::max(e.max_error, e.frame_max_errors[f]);
  }
  return e;
}

}  // namespace cobra
