// The encoder pipeline: input -> connectivity -> PCA -> basis (COBRA) -> coefficients -> container.
#include "cobra/encoder.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "analysis/trajectory_pca.hpp"
#include "cobra/error.hpp"
#include "cobra/metrics.hpp"
#include "codec/parameter_choice.hpp"
#include "codec/segment_model.hpp"
#include "codec/stream_header.hpp"
#include "coders/basis/basis_coder.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "container/container.hpp"

namespace cobra {
namespace {

constexpr int kMaxEncodePasses = 6;
// Steps the encoder chooses itself never resolve values finer than 2^-26 of their magnitude: beyond float32's
// precision there is nothing to gain, and integer indices stay far inside the coders' ranges.
constexpr double kFinestRelativeStep = 1.0 / (1 << 26);

struct Knobs {
  uint32_t bases = 0;
  double coefficient_step = 0;
  double basis_step = 0;
};

struct SegmentEncoding {
  std::vector<uint8_t> basis_payload, coefficient_payload;
  SegmentModel model;
  CodedBasis coded;
};

// Least-squares coefficients against the decoded basis and means (closed loop): C = (B^T B)^-1 B^T (M - m^).
Eigen::MatrixXd closed_loop_coefficients(const Eigen::MatrixXd& trajectories, const CodedBasis& coded) {
  const Eigen::MatrixXd& b = coded.basis;
  Eigen::MatrixXd normal = b.transpose() * b;
  // A basis vector quantised to all zeros makes B^T B singular; a tiny ridge keeps the solve defined.
  normal.diagonal().array() += 1e-12 * std::max(normal.trace(), 1e-300);
  Eigen::MatrixXd rhs = b.transpose() * (trajectories.colwise() - coded.means);
  return normal.ldlt().solve(rhs);
}

class SegmentEncoder {
 public:
  SegmentEncoder(const Eigen::MatrixXd& trajectories, const TraversalPlan& plan, uint32_t segment, uint32_t first_frame)
      : trajectories_(trajectories), plan_(plan), segment_(segment), first_frame_(first_frame) {
    const Eigen::Index rows = trajectories.rows(), cols = trajectories.cols();
    pca_ = trajectory_pca(trajectories, std::min(rows, cols));
  }

  const TrajectoryPca& pca() const { return pca_; }
  uint32_t max_bases() const { return uint32_t(pca_.basis.cols()); }

  // s_i of Eq. 17 for the first n vectors, from the uncoded PCA coefficients.
  std::vector<double> coefficient_abs_sums(uint32_t n) const {
    Eigen::MatrixXd c = pca_.basis.leftCols(n).transpose() * (trajectories_.colwise() - pca_.means);
    std::vector<double> sums(n);
    for (uint32_t i = 0; i < n; ++i) sums[i] = c.row(i).cwiseAbs().sum();
    return sums;
  }

  // The finest steps worth choosing for n basis vectors (see kFinestRelativeStep).
  double finest_coefficient_step(uint32_t n) const {
    Eigen::MatrixXd c = pca_.basis.leftCols(n).transpose() * (trajectories_.colwise() - pca_.means);
    return std::max(c.cwiseAbs().maxCoeff(), 1e-30) * kFinestRelativeStep;
  }
  double finest_basis_step(uint32_t n) const {
    std::vector<double> sums = coefficient_abs_sums(n);
    double total = 0;
    for (double s : sums) total += s;
    PowerLaw unit = fit_power_law(exact_basis_steps(sums, 1.0));
    double smallest_unit = INFINITY;
    for (uint32_t i = 1; i <= n; ++i) smallest_unit = std::min(smallest_unit, unit.step(i));
    // Basis entries are at most 1 in magnitude; the means are positions.
    double q = kFinestRelativeStep / smallest_unit;
    double means_magnitude = std::max(pca_.means.cwiseAbs().maxCoeff(), 1e-30);
    return std::max(q, means_magnitude * kFinestRelativeStep / means_step(1.0, total, n, uint32_t(trajectories_.cols())));
  }

  SegmentEncoding encode(const Knobs& knobs) const {
    const uint32_t n = knobs.bases, vertices = uint32_t(trajectories_.cols());
    const uint32_t frames = uint32_t(trajectories_.rows() / 3);
    std::vector<double> sums = coefficient_abs_sums(n);
    double total = 0;
    for (double s : sums) total += s;
    PowerLaw law = fit_power_law(exact_basis_steps(sums, knobs.basis_step));

    SegmentEncoding e;
    ByteWriter basis_out;
    basis_out.put_varint(segment_);
    basis_out.put_varint(n);
    e.coded = encode_basis(pca_.basis.leftCols(n), pca_.means, law,
                           means_step(knobs.basis_step, total, n, vertices), basis_out);
    e.basis_payload = basis_out.take();

    Eigen::MatrixXd coefficients = closed_loop_coefficients(trajectories_, e.coded);
    std::vector<int32_t> quantised(size_t(vertices) * n);
    for (uint32_t v = 0; v < vertices; ++v)
      for (uint32_t i = 0; i < n; ++i) {
        double q = std::nearbyint(coefficients(i, v) / knobs.coefficient_step);
        if (!(std::fabs(q) < double(kMaxCoefficientIndex)))
          throw Error(ErrorCode::kInvalidArgument, "coefficient step too fine for the range of the animation");
        quantised[size_t(v) * n + i] = int32_t(q);
      }
    ByteWriter coefficient_out;
    coefficient_out.put_varint(segment_);
    coefficient_out.put_varint(n);
    coefficient_out.put_f64(knobs.coefficient_step);
    encode_coefficients(plan_, quantised, n, coefficient_out);
    e.coefficient_payload = coefficient_out.take();

    // The decoder's model, built from the same integers in the same way.
    e.model.first_frame = first_frame_;
    e.model.frames = frames;
    e.model.basis = e.coded.basis;
    e.model.means = e.coded.means;
    e.model.coefficients.resize(n, vertices);
    for (uint32_t v = 0; v < vertices; ++v)
      for (uint32_t i = 0; i < n; ++i)
        e.model.coefficients(i, v) = double(quantised[size_t(v) * n + i]) * knobs.coefficient_step;
    return e;
  }

 private:
  const Eigen::MatrixXd& trajectories_;
  const TraversalPlan& plan_;
  uint32_t segment_, first_frame_;
  TrajectoryPca pca_;
};

void check_options(const EncodeOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorCode::kInvalidArgument, what); };
  if (!(o.target_kg > 0) || !std::isfinite(o.target_kg)) bad("target KG error must be a positive number");
  if (!(o.coefficient_step >= 0) || !std::isfinite(o.coefficient_step)) bad("coefficient step must be >= 0");
  if (!(o.basis_step >= 0) || !std::isfinite(o.basis_step)) bad("basis step must be >= 0");
}

// Squared-error budget of the target: (KG / 100)^2 * ||A - E(A)||^2.
// A single vertex, or all vertices of every frame at one point, has no spread: KG is undefined, so aim at a tiny
// absolute error instead (1e-6 of the bounding box per coordinate).
double error_budget(const Animation& a, double target_kg) {
  double budget = (target_kg / 100.0) * (target_kg / 100.0) * centroid_spread(a);
  if (budget > 0) return budget;
  double scale = 1e-6 * std::max(bounding_box_diagonal(a), 1.0);
  return 3.0 * a.frames * a.vertices * scale * scale;
}

Knobs initial_knobs(const EncodeOptions& o, const SegmentEncoder& segment, double budget, uint32_t frames,
                    uint32_t vertices) {
  const Eigen::VectorXd& lambda = segment.pca().eigenvalues;
  Knobs k;
  k.bases = o.bases ? std::min(o.bases, segment.max_bases()) : std::min(bases_for_budget(lambda, budget),
                                                                          segment.max_bases());
  k.bases = std::max<uint32_t>(k.bases, 1);
  double rest = std::max(budget - truncation_error(lambda, k.bases), budget * (1 - kTruncationShare));
  double coefficient_share = kCoefficientShare / (1 - kTruncationShare);
  k.coefficient_step = o.coefficient_step > 0 ? o.coefficient_step
                                              : coefficient_step_for_error(coefficient_share * rest, vertices, k.bases);
  if (o.basis_step > 0) {
    k.basis_step = o.basis_step;
  } else {
    std::vector<double> sums = segment.coefficient_abs_sums(k.bases);
    double total = 0;
    for (double s : sums) total += s;
    PowerLaw unit = fit_power_law(exact_basis_steps(sums, 1.0));
    std::vector<double> unit_steps;
    for (uint32_t i = 1; i <= k.bases; ++i) unit_steps.push_back(unit.step(i));
    k.basis_step = basis_step_for_error((1 - coefficient_share) * rest, unit_steps,
                                        means_step(1.0, total, k.bases, vertices), lambda, frames, vertices);
  }
  return k;
}

Animation reconstruct(const Animation& original, const SegmentModel& model) {
  Animation out;
  out.frames = original.frames;
  out.vertices = original.vertices;
  out.positions.resize(original.positions.size());
  reconstruct_frames(model, 0, model.frames, model.basis.cols(),
                     out.positions.data() + size_t(model.first_frame) * out.vertices * 3);
  return out;
}

}  // namespace

std::vector<uint8_t> encode(const Animation& a, const EncodeOptions& options, EncodeReport* report) {
  validate(a);
  check_options(options);
  ByteWriter connectivity_out;
  Connectivity connectivity = encode_connectivity(a.vertices, a.triangles, connectivity_out);
  TraversalPlan plan = plan_traversal(connectivity);

  Eigen::MatrixXd trajectories = trajectory_matrix(a);
  SegmentEncoder segment(trajectories, plan, 0, 0);
  const double budget = error_budget(a, options.target_kg);
  Knobs knobs = initial_knobs(options, segment, budget, a.frames, a.vertices);
  const bool steps_free = options.coefficient_step == 0 || options.basis_step == 0;
  const double finest_coefficient = segment.finest_coefficient_step(knobs.bases);
  const double finest_basis = segment.finest_basis_step(knobs.bases);
  auto clamp_free_steps = [&] {
    if (options.coefficient_step == 0) knobs.coefficient_step = std::max(knobs.coefficient_step, finest_coefficient);
    if (options.basis_step == 0) knobs.basis_step = std::max(knobs.basis_step, finest_basis);
  };
  clamp_free_steps();

  SegmentEncoding encoded;
  double kg = 0;
  int passes = 0;
  Animation decoded;
  while (true) {
    encoded = segment.encode(knobs);
    decoded = reconstruct(a, encoded.model);
    kg = kg_error(a, decoded);
    ++passes;
    if (kg <= options.target_kg || !steps_free || passes >= kMaxEncodePasses) break;
    // Error grows about linearly with the steps: shrink the free ones by the overshoot, with a margin.
    double shrink = std::clamp(options.target_kg / kg * 0.97, 0.25, 0.99);
    if (options.coefficient_step == 0) knobs.coefficient_step *= shrink;
    if (options.basis_step == 0) knobs.basis_step *= shrink;
    clamp_free_steps();
  }

  StreamHeader header;
  header.frames = a.frames;
  header.vertices = a.vertices;
  header.triangles = uint32_t(connectivity.triangles.size());
  header.start_frame = a.start_frame;
  header.sample_rate = a.sample_rate;
  header.segments.push_back({0, a.frames});

  ContainerWriter container;
  std::vector<uint8_t> head = write_stream_header(header);
  container.add(kHeaderTag, head);
  container.add(kConnectivityTag, connectivity_out.bytes());
  container.add(kBasisTag, encoded.basis_payload);
  container.add(kCoefficientsTag, encoded.coefficient_payload);
  std::vector<uint8_t> stream = container.finish();

  if (report) {
    EncodeReport& r = *report;
    r = EncodeReport();
    r.frames = a.frames;
    r.vertices = a.vertices;
    r.triangles = header.triangles;
    r.total_bytes = stream.size();
    r.section_bytes["container"] = kMagic.size() + 4 + 4 * kSectionHeaderBytes;
    r.section_bytes["header"] = head.size();
    r.section_bytes["connectivity"] = connectivity_out.size();
    r.section_bytes["basis"] = encoded.basis_payload.size();
    r.section_bytes["coefficients"] = encoded.coefficient_payload.size();
    r.bpfv = 8.0 * double(stream.size()) / (double(a.frames) * a.vertices);
    r.kg_error = kg;
    r.max_error = max_vertex_error(a, decoded);
    r.bases = knobs.bases;
    r.coefficient_step = knobs.coefficient_step;
    r.basis_step = knobs.basis_step;
    r.means_step = encoded.coded.means_step;
    r.power_law_k = encoded.coded.law.k;
    r.power_law_q = encoded.coded.law.q;
    r.power_law_a = encoded.coded.law.a;
    r.predictor_orders = encoded.coded.orders;
    r.means_predictor_order = encoded.coded.means_order;
    r.encode_passes = passes;
  }
  return stream;
}

}  // namespace cobra
