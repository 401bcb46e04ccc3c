// The encoder pipeline: input -> connectivity -> PCA and rate control per segment -> container.
#include "cobra/encoder.hpp"

#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "cobra/metrics.hpp"
#include "codec/rate_control.hpp"
#include "codec/segment_encoder.hpp"
#include "codec/stream_header.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "container/container.hpp"

namespace cobra {
namespace {

void check_options(const EncodeOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorCode::kInvalidArgument, what); };
  if (!(o.target_kg > 0) || !std::isfinite(o.target_kg)) bad("target KG error must be a positive number");
  if (!(o.target_max_error >= 0) || !std::isfinite(o.target_max_error)) bad("target max error must be >= 0");
  if (!(o.target_bpfv >= 0) || !std::isfinite(o.target_bpfv)) bad("target bpfv must be >= 0");
  if (!(o.coefficient_step >= 0) || !std::isfinite(o.coefficient_step)) bad("coefficient step must be >= 0");
  if (!(o.basis_step >= 0) || !std::isfinite(o.basis_step)) bad("basis step must be >= 0");
}

// A single vertex, or all vertices of every frame at one point, has no spread: KG is undefined, so aim at a tiny
// absolute error instead (1e-6 of the bounding box per coordinate).
double squared_error_for_kg(const Animation& a, double target_kg) {
  double budget = (target_kg / 100.0) * (target_kg / 100.0) * centroid_spread(a);
  if (budget > 0) return budget;
  double scale = 1e-6 * std::max(bounding_box_diagonal(a), 1.0);
  return 3.0 * a.frames * a.vertices * scale * scale;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::vector<uint8_t> encode(const Animation& a, const EncodeOptions& options, EncodeReport* report) {
  validate(a);
  check_options(options);
  ByteWriter connectivity_out;
  Connectivity connectivity = encode_connectivity(a.vertices, a.triangles, connectivity_out);
  TraversalPlan plan = plan_traversal(connectivity);

  StreamHeader header;
  header.frames = a.frames;
  header.vertices = a.vertices;
  header.triangles = uint32_t(connectivity.triangles.size());
  header.start_frame = a.start_frame;
  header.sample_rate = a.sample_rate;
  header.segments.push_back({0, a.frames});
  const std::vector<uint8_t> head = write_stream_header(header);
  const size_t fixed_bytes = kMagic.size() + 4 + 4 * kSectionHeaderBytes + head.size() + connectivity_out.size();

  RateGoal goal;
  std::string target;
  const uint64_t bytes_target = options.target_bytes ? options.target_bytes
                                : options.target_bpfv > 0
                                    ? uint64_t(options.target_bpfv * double(a.frames) * a.vertices / 8.0)
                                    : 0;
  if (options.target_max_error > 0) {
    goal.kind = RateGoal::Kind::kMaxError;
    goal.value = options.target_max_error;
    target = "max_error<=" + number(options.target_max_error);
  } else if (bytes_target) {
    goal.kind = RateGoal::Kind::kBytes;
    goal.value = double(bytes_target) - double(fixed_bytes);
    target = "bytes<=" + std::to_string(bytes_target);
    if (goal.value <= 0)
      throw Error(ErrorCode::kInvalidArgument, "a stream of " + std::to_string(bytes_target) +
                                                   " bytes cannot hold even the connectivity (" +
                                                   std::to_string(fixed_bytes) + " bytes)");
  } else {
    goal.kind = RateGoal::Kind::kSquaredError;
    goal.value = squared_error_for_kg(a, options.target_kg);
    target = "kg<=" + number(options.target_kg);
  }

  // With every knob given there is nothing to search and no target to meet.
  const bool knobs_fixed = options.bases && options.coefficient_step > 0 &&
                           (options.basis_step > 0 || options.basis_coding != BasisCoding::kCobra);
  if (knobs_fixed) target = "none (knobs fixed)";

  SegmentEncoder segment(a, 0, a.frames, plan, 0);
  const BasisMethod basis_method = options.basis_coding == BasisCoding::kFloat32   ? BasisMethod::kFloat32
                                   : options.basis_coding == BasisCoding::kFloat64 ? BasisMethod::kFloat64
                                                                                   : BasisMethod::kCobra;
  RateControlFixed fixed{options.bases, options.coefficient_step, options.basis_step, basis_method};
  RateControlStats stats;
  SegmentEncoding encoded = rate_control(segment, goal, fixed, &stats);

  ContainerWriter container;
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
    const double spread = centroid_spread(a);
    r.kg_error = spread > 0 ? 100.0 * std::sqrt(encoded.squared_error / spread)
                            : (encoded.squared_error == 0 ? 0.0 : INFINITY);
    r.max_error = encoded.max_error;
    r.bases = encoded.knobs.bases;
    r.coefficient_step = encoded.knobs.coefficient_step;
    r.basis_step = encoded.knobs.basis_step;
    r.means_step = encoded.coded.means_step;
    r.power_law_k = encoded.coded.law.k;
    r.power_law_q = encoded.coded.law.q;
    r.power_law_a = encoded.coded.law.a;
    r.predictor_orders = encoded.coded.orders;
    r.means_predictor_order = encoded.coded.means_order;
    r.target = target;
    r.target_met = knobs_fixed || stats.met;
    r.trial_encodes = stats.trials;
    r.bases_tried = stats.bases_tried;
  }
  return stream;
}

}  // namespace cobra
