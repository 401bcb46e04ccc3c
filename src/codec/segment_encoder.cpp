#include "codec/segment_encoder.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "common/byte_stream.hpp"

namespace cobra {
namespace {

// Steps never resolve values finer than 2^-26 of their magnitude: beyond float32's precision there is nothing to
// gain, and the integer indices stay far inside the coders' ranges.
constexpr double kFinestRelativeStep = 1.0 / (1 << 26);

Eigen::MatrixXd segment_trajectories(const Animation& a, uint32_t first, uint32_t frames) {
  Eigen::MatrixXd m(3 * Eigen::Index(frames), a.vertices);
  for (uint32_t f = 0; f < frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v) {
      const float* p = a.vertex(first + f, v);
      for (int k = 0; k < 3; ++k) m(k * Eigen::Index(frames) + f, v) = p[k];
    }
  return m;
}

// Least-squares coefficients against the decoded basis and means (closed loop): C = (B^T B)^-1 B^T (M - m^).
struct ClosedLoop {
  Eigen::MatrixXd gram;  // B^T B
  Eigen::MatrixXd rhs;   // B^T (M - m^ 1^T)
  Eigen::MatrixXd coefficients;
};

ClosedLoop closed_loop_coefficients(const Eigen::MatrixXd& trajectories, const CodedBasis& coded) {
  const Eigen::MatrixXd& b = coded.basis;
  ClosedLoop c;
  c.gram = b.transpose() * b;
  // B^T (M - m 1^T) = B^T M - (B^T m) 1^T, without a 3F x V temporary.
  c.rhs = b.transpose() * trajectories;
  c.rhs.colwise() -= b.transpose() * coded.means;
  Eigen::MatrixXd normal = c.gram;
  // A basis vector quantised to all zeros makes B^T B singular; a tiny ridge keeps the solve defined.
  normal.diagonal().array() += 1e-12 * std::max(normal.trace(), 1e-300);
  c.coefficients = normal.ldlt().solve(c.rhs);
  return c;
}

}  // namespace

SegmentEncoder::SegmentEncoder(const Animation& animation, uint32_t first_frame, uint32_t frames,
                               const TraversalPlan& plan, uint32_t segment_index)
    : animation_(animation),
      first_frame_(first_frame),
      frames_(frames),
      plan_(plan),
      segment_index_(segment_index),
      trajectories_(segment_trajectories(animation, first_frame, frames)) {
  pca_ = trajectory_pca(trajectories_, std::min(trajectories_.rows(), trajectories_.cols()));
  coefficients_ = pca_.basis.transpose() * (trajectories_.colwise() - pca_.means);
  squared_norm_ = trajectories_.squaredNorm();
  row_sums_ = trajectories_.rowwise().sum();
}

double SegmentEncoder::truncation_error(uint32_t bases) const {
  double tail = 0;
  for (Eigen::Index i = bases; i < pca_.eigenvalues.size(); ++i) tail += pca_.eigenvalues(i);
  return tail;
}

SegmentEncoder::CobraSteps SegmentEncoder::cobra_steps(uint32_t n, double q) const {
  std::vector<double> sums(n);  // s_i of Eq. 17
  double total = 0;
  for (uint32_t i = 0; i < n; ++i) total += sums[i] = coefficients_.row(i).cwiseAbs().sum();
  return {fit_power_law(exact_basis_steps(sums, q)), means_step(q, total, n, vertices())};
}

double SegmentEncoder::modelled_coefficient_error(uint32_t bases, double step) const {
  return double(vertices()) * bases * step * step / 12.0;
}

double SegmentEncoder::modelled_basis_error(uint32_t bases, double q) const {
  const CobraSteps steps = cobra_steps(bases, q);
  const double rows = 3.0 * frames_;
  double error = rows * vertices() * steps.means * steps.means / 12.0;
  for (uint32_t i = 0; i < bases; ++i) error += rows * std::pow(steps.basis.step(i + 1), 2) / 12.0 * pca_.eigenvalues(i);
  return error;
}

double SegmentEncoder::finest_coefficient_step(uint32_t bases) const {
  return std::max(coefficients_.topRows(bases).cwiseAbs().maxCoeff(), 1e-30) * kFinestRelativeStep;
}

double SegmentEncoder::finest_basis_step(uint32_t n) const {
  const CobraSteps unit = cobra_steps(n, 1.0);
  double smallest_unit = INFINITY;
  for (uint32_t i = 1; i <= n; ++i) smallest_unit = std::min(smallest_unit, unit.basis.step(i));
  // Basis entries are at most 1 in magnitude; the means are positions.
  const double for_basis = kFinestRelativeStep / smallest_unit;
  const double means_magnitude = std::max(pca_.means.cwiseAbs().maxCoeff(), 1e-30);
  return std::max(for_basis, means_magnitude * kFinestRelativeStep / unit.means);
}

SegmentEncoding SegmentEncoder::encode(const Knobs& knobs, Measure measure) const {
  const uint32_t n = knobs.bases, v_count = vertices();
  SegmentEncoding e;
  e.knobs = knobs;
  ByteWriter basis_out;
  basis_out.put_varint(segment_index_);
  basis_out.put_varint(n);
  if (knobs.basis_method == BasisMethod::kCobra) {
    const CobraSteps steps = cobra_steps(n, knobs.basis_step);
    e.coded = encode_basis(pca_.basis.leftCols(n), pca_.means, steps.basis, steps.means, basis_out);
  } else {
    e.coded = encode_basis_raw(pca_.basis.leftCols(n), pca_.means, knobs.basis_method, basis_out);
  }
  e.basis_payload = basis_out.take();

  ClosedLoop loop = closed_loop_coefficients(trajectories_, e.coded);
  std::vector<int32_t> quantised(size_t(v_count) * n);
  for (uint32_t v = 0; v < v_count; ++v)
    for (uint32_t i = 0; i < n; ++i) {
      double q = std::nearbyint(loop.coefficients(i, v) / knobs.coefficient_step);
      if (!(std::fabs(q) < double(kMaxCoefficientIndex)))
        throw Error(ErrorCode::kInvalidArgument, "coefficient step too fine for the range of the animation");
      quantised[size_t(v) * n + i] = int32_t(q);
    }
  ByteWriter coefficient_out;
  coefficient_out.put_varint(segment_index_);
  coefficient_out.put_varint(n);
  coefficient_out.put_f64(knobs.coefficient_step);
  encode_coefficients(plan_, quantised, n, coefficient_out);
  e.coefficient_payload = coefficient_out.take();

  // The decoder's model, built from the same integers in the same way.
  e.model.first_frame = first_frame_;
  e.model.frames = frames_;
  e.model.basis = e.coded.basis;
  e.model.means = e.coded.means;
  e.model.coefficients.resize(n, v_count);
  for (uint32_t v = 0; v < v_count; ++v)
    for (uint32_t i = 0; i < n; ++i) e.model.coefficients(i, v) = double(quantised[size_t(v) * n + i]) * knobs.coefficient_step;

  if (measure == Measure::kModelled) {
    // ||X - B C||^2 = ||X||^2 - 2 <C, B^T X> + <C, B^T B C> with X = M - m 1^T: O(N^2 V) instead of a
    // reconstruction; exact but for the final rounding to float32.
    const Eigen::VectorXd& m = e.coded.means;
    const double x_norm = squared_norm_ - 2 * m.dot(row_sums_) + double(v_count) * m.squaredNorm();
    const Eigen::MatrixXd& c = e.model.coefficients;
    const double cross = (c.array() * loop.rhs.array()).sum();
    const double quadratic = (c.array() * (loop.gram * c).array()).sum();
    e.squared_error = std::max(x_norm - 2 * cross + quadratic, 0.0);
    e.max_error = NAN;
    return e;
  }

  // Measure what the decoder will produce, frame by frame (no full copy of the animation).
  std::vector<float> frame(size_t(v_count) * 3);
  for (uint32_t f = 0; f < frames_; ++f) {
    reconstruct_frames(e.model, f, 1, Eigen::Index(n), frame.data());
    const float* original = animation_.vertex(first_frame_ + f, 0);
    for (uint32_t v = 0; v < v_count; ++v) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = double(original[v * 3 + k]) - double(frame[v * 3 + k]);
        d2 += d * d;
        e.squared_error += d * d;  // summed in kg_error's order, so the figures agree to the bit
      }
      e.max_error = std::max(e.max_error, d2);
    }
  }
  e.max_error = std::sqrt(e.max_error);
  return e;
}

}  // namespace cobra
