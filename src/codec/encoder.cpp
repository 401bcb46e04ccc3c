// The encoder pipeline: frames -> connectivity -> per window: segment plan -> PCA and rate control per segment ->
// container.
#include "cobra/encoder.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/vertex_clustering.hpp"
#include "cobra/error.hpp"
#include "cobra/metrics.hpp"
#include "codec/clip_table.hpp"
#include "codec/decoded_segment.hpp"
#include "codec/encode_progress.hpp"
#include "codec/mesh_parts.hpp"
#include "coders/attributes/attribute_coder.hpp"
#include "coders/clusters/cluster_labels.hpp"
#include "coders/clusters/cluster_layout.hpp"
#include "codec/rate_control.hpp"
#include "codec/segment_encoder.hpp"
#include "codec/segment_planner.hpp"
#include "codec/stream_header.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "common/parallel.hpp"
#include "container/container.hpp"
#include "io/animation_validation.hpp"
#include "metrics/frame_sums.hpp"

namespace cobra {
namespace {

constexpr uint32_t kScanFrames = 64;  // frames per read in the statistics pass

void check_options(const EncodeOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorCode::kInvalidArgument, what); };
  if (!(o.target_kg > 0) || !std::isfinite(o.target_kg)) bad("target KG error must be a positive number");
  if (!(o.target_max_error >= 0) || !std::isfinite(o.target_max_error)) bad("target max error must be >= 0");
  if (!(o.target_bpfv >= 0) || !std::isfinite(o.target_bpfv)) bad("target bpfv must be >= 0");
  if (!(o.coefficient_step >= 0) || !std::isfinite(o.coefficient_step)) bad("coefficient step must be >= 0");
  if (!(o.basis_step >= 0) || !std::isfinite(o.basis_step)) bad("basis step must be >= 0");
  if (o.threads < 0) bad("threads must be >= 0");
  if (o.clusters > kMaxClusters) bad("clusters must be at most " + std::to_string(kMaxClusters));
}

BasisScheme basis_scheme(const EncodeOptions& o) {
  BasisScheme s;
  switch (o.basis_quantisation) {
    case BasisQuantisation::kCobra: s.quantiser = BasisQuantiser::kCobraPowerLaw; break;
    case BasisQuantisation::kCobraExact: s.quantiser = BasisQuantiser::kCobraExact; break;
    case BasisQuantisation::kUniform: s.quantiser = BasisQuantiser::kUniform; break;
    case BasisQuantisation::kInverseEigenvalue: s.quantiser = BasisQuantiser::kInverseEigenvalue; break;
  }
  const int p = int(o.basis_prediction);
  if (o.basis_prediction == BasisPrediction::kNone) {
    s.predictor = {SignalPredictor::kNone, 0};
  } else if (p >= int(BasisPrediction::kLpc1)) {
    s.predictor = {SignalPredictor::kLpc, p - int(BasisPrediction::kLpc1) + 1};
  } else if (p >= int(BasisPrediction::kPhysical1)) {
    s.predictor = {SignalPredictor::kPhysical, p - int(BasisPrediction::kPhysical1) + 1};
  }
  return s;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Frames of the source in memory: in place when resident, else read into a buffer.
class FrameWindow {
 public:
  FrameWindow(FrameSource& source, uint32_t first, uint32_t count) {
    const size_t frame_values = size_t(source.vertices()) * 3;
    if (source.resident()) {
      data_ = source.resident() + first * frame_values;
    } else {
      buffer_.resize(count * frame_values);
      source.read(first, count, buffer_.data());
      data_ = buffer_.data();
    }
  }
  const float* data() const { return data_; }

 private:
  std::vector<float> buffer_;
  const float* data_ = nullptr;
};

// One pass over the frames: checks them, and the figures the targets are relative to.
struct SourceStatistics {
  double spread = 0;  // centroid_spread
  double diagonal = 0;
};

RangeStatistics scan_range(FrameSource& source, uint32_t first_frame, uint32_t frames, EncodeProgress* progress) {
  const uint32_t V = source.vertices();
  RangeStatistics s;
  s.first_frame = first_frame;
  s.spreads.reserve(frames);
  BoundingBox box;
  for (uint32_t first = first_frame; first < first_frame + frames; first += kScanFrames) {
    const uint32_t count = std::min(kScanFrames, first_frame + frames - first);
    FrameWindow w(source, first, count);
    validate_positions(w.data(), first, count, V);
    for (uint32_t f = 0; f < count; ++f) s.spreads.push_back(frame_centroid_spread(w.data() + size_t(f) * V * 3, V));
    box.extend(w.data(), size_t(count) * V);
    if (progress) progress->scanned(first + count - first_frame);
  }
  std::copy_n(box.lo, 3, s.box_min);
  std::copy_n(box.hi, 3, s.box_max);
  return s;
}

SourceStatistics source_statistics(const AnimationStatistics& whole) {
  BoundingBox box;
  std::copy_n(whole.box_min, 3, box.lo);
  std::copy_n(whole.box_max, 3, box.hi);
  return {whole.spread, box.diagonal()};
}

// Frames [first, first + count) of another source, as a source of their own.
class FrameRangeSource final : public FrameSource {
 public:
  FrameRangeSource(FrameSource& source, uint32_t first, uint32_t count) : source_(source), first_(first), count_(count) {}
  uint32_t frames() const override { return count_; }
  uint32_t vertices() const override { return source_.vertices(); }
  float start_frame() const override { return source_.start_frame(); }
  float sample_rate() const override { return source_.sample_rate(); }
  void read(uint32_t first, uint32_t count, float* out) override { source_.read(first_ + first, count, out); }
  const float* resident() const override {
    return source_.resident() ? source_.resident() + size_t(first_) * source_.vertices() * 3 : nullptr;
  }

 private:
  FrameSource& source_;
  uint32_t first_, count_;
};

// A single vertex, or all vertices of every frame at one point, has no spread: KG is undefined, so aim at a tiny
// absolute error instead (1e-6 of the bounding box per coordinate).
double squared_error_for_kg(const SourceStatistics& s, uint32_t frames, uint32_t vertices, double target_kg) {
  double budget = (target_kg / 100.0) * (target_kg / 100.0) * s.spread;
  if (budget > 0) return budget;
  double scale = 1e-6 * std::max(s.diagonal, 1.0);
  return 3.0 * frames * vertices * scale * scale;
}

// A segment as encoded, with what the report and the seam check need (its first and last frames, both ways).
struct EncodedSegment {
  SegmentEncoding encoding;
  RateControlStats stats;
  std::vector<float> first_decoded, last_decoded, first_original, last_original;
  uint32_t clusters = 1;
  size_t label_bytes = 0;  // of the basis payload, the cluster labels'
};

EncodedSegment encode_segment(const float* frames, const SegmentFrames& where, TrajectoryGram gram,
                              const RateGoal& goal, const RateControlFixed& fixed, const TraversalPlan& plan,
                              int threads, EncodeProgress& progress) {
  TrajectoryView view(frames, where.frame_count, where.vertices);
  const PcaRequest request = pca_request(goal, fixed, where.frame_count, where.vertices, gram.matrix.diagonal().sum());
  SegmentEncoder segment(where, std::move(view), gram, request, plan, threads);
  gram = TrajectoryGram();  // (3F)^2 doubles the search does not need
  progress.analysed(where.first_frame, where.frame_count);
  EncodedSegment out;
  out.encoding = rate_control(segment, goal, fixed, &out.stats,
                              [&](int trials) { progress.trial(where.first_frame, where.frame_count, trials); });
  progress.finished(where.first_frame, where.frame_count);
  if (where.cluster_part) return out;  // its model is kept: the segment's frames are measured whole (combined)
  const size_t frame_values = size_t(where.vertices) * 3;
  const uint32_t last = where.frame_count - 1;
  const Eigen::Index bases = out.encoding.model.bases();
  out.first_decoded.resize(frame_values);
  out.last_decoded.resize(frame_values);
  reconstruct_frames(out.encoding.model, 0, 1, bases, out.first_decoded.data());
  reconstruct_frames(out.encoding.model, last, 1, bases, out.last_decoded.data());
  out.first_original.assign(frames, frames + frame_values);
  out.last_original.assign(frames + last * frame_values, frames + (last + 1) * frame_values);
  out.encoding.model.release_coefficients();  // the rest of the model is not needed again
  return out;
}

// Clusters the encoder makes unless told: one per this many vertices. On the twelve shared animations at KG 0.3
// the smallest streams came at 480-1,180 vertices a cluster (docs/results/clusters.md), and the rate is flat near
// the best: 800 is within 2% of each one's best but g3d_thor_attacking's (1,003 vertices: 1 cluster, +7%) and
// pdance's (9 clusters, +5%).
constexpr double kVerticesPerCluster = 800;

uint32_t clusters_wanted(const EncodeOptions& o, uint32_t vertices) {
  if (o.clusters) return o.clusters;
  if (o.bases || o.coefficient_step > 0 || o.basis_step > 0) return 1;  // fixed knobs: as without clusters
  // A raw float basis costs 32 or 64 bits a value, not COBRA's 4-5: a basis per cluster seldom pays for itself.
  if (o.basis_coding != BasisCoding::kCobra) return 1;
  return uint32_t(std::clamp(std::lround(vertices / kVerticesPerCluster), 1l, long(kMaxClusters)));
}

// The frames of a segment (F x V x 3) at some of its vertices only.
std::vector<float> frames_at(const float* frames, uint32_t F, uint32_t V, const std::vector<uint32_t>& vertices) {
  std::vector<float> own(size_t(F) * vertices.size() * 3);
  float* to = own.data();
  for (uint32_t f = 0; f < F; ++f)
    for (uint32_t v : vertices) to = std::copy_n(frames + (size_t(f) * V + v) * 3, 3, to);
  return own;
}

// The segment's errors per frame as the decoder's frames give them: each frame put together from the clusters'
// models (reconstruct_segment, as the decoder does), then measured over the whole mesh in vertex order, as kg_error
// and max_vertex_error add, so the report agrees with them to the bit (the clusters' own sums, added cluster by
// cluster, differ in the last bits). Also the first and last frames, both ways, for the seam check.
void measure_whole_frames(const DecodedSegment& decoded, const SegmentFrames& where, int threads,
                          EncodedSegment& whole) {
  SegmentEncoding& e = whole.encoding;
  const size_t frame_values = size_t(where.vertices) * 3;
  const uint32_t last = where.frame_count - 1;
  e.frame_squared_errors.assign(where.frame_count, 0.0);
  e.frame_max_errors.assign(where.frame_count, 0.0);
  whole.first_decoded.resize(frame_values);
  whole.last_decoded.resize(frame_values);
  parallel_for(where.frame_count, threads, [&](int64_t f) {
    std::vector<float> scratch;
    float* frame = f == 0 ? whole.first_decoded.data() : f == last ? whole.last_decoded.data()
                                                                    : (scratch.resize(frame_values), scratch.data());
    reconstruct_segment(decoded, where.vertices, uint32_t(f), 1, UINT32_MAX, frame, 1);
    const float* original = where.positions + size_t(f) * frame_values;
    e.frame_squared_errors[size_t(f)] = frame_squared_error(original, frame, where.vertices);
    e.frame_max_errors[size_t(f)] = frame_max_vertex_error(original, frame, where.vertices);
  });
  e.squared_error = e.max_error = 0;
  for (uint32_t f = 0; f < where.frame_count; ++f) {
    e.squared_error += e.frame_squared_errors[f];
    e.max_error = std::max(e.max_error, e.frame_max_errors[f]);
  }
  if (last == 0) whole.last_decoded = whole.first_decoded;
  whole.first_original.assign(where.positions, where.positions + frame_values);
  whole.last_original.assign(where.positions + last * frame_values, where.positions + (last + 1) * frame_values);
}

// The clusters' encodes as the segment's: BASE holds the labels after the segment's index and basis count, then
// the clusters' payloads in order, as COEF does (docs/FORMAT.md); errors measured over the whole frames, sizes and
// rate-control figures added up, the first and last frames put together for the seam check.
EncodedSegment combined(std::vector<EncodedSegment>& parts, const SegmentFrames& where, ClusterLayout layout,
                        const TraversalPlan& mesh_plan, int threads) {
  EncodedSegment whole;
  whole.clusters = layout.count();
  ByteWriter basis, coefficients;
  uint32_t bases = 0;
  for (const EncodedSegment& p : parts) bases += p.encoding.knobs.bases;
  basis.put_varint(where.index);
  basis.put_varint(bases);
  coefficients.put_varint(where.index);  // (its basis count is BASE's)
  basis.put_varint(layout.count());
  const size_t prefix = basis.size();
  encode_cluster_labels(layout.label, layout.count(), mesh_plan, basis);
  whole.label_bytes = basis.size() - prefix;
  // The clusters' models (moved out: they are needed only to measure) as the decoder will hold them.
  DecodedSegment decoded;
  decoded.layout = std::move(layout);
  for (EncodedSegment& p : parts) decoded.clusters.push_back(std::move(p.encoding.model));
  whole.encoding = parts.front().encoding;  // the first cluster's knobs and constants stand for the report
  SegmentEncoding& e = whole.encoding;
  e.knobs.bases = bases;
  e.coded.means_residual_bytes = 0;
  measure_whole_frames(decoded, where, threads, whole);
  whole.stats = RateControlStats();
  whole.stats.met = true;
  for (const EncodedSegment& part : parts) {
    const SegmentEncoding& p = part.encoding;
    basis.put_bytes(p.basis_payload.data(), p.basis_payload.size());
    coefficients.put_bytes(p.coefficient_payload.data(), p.coefficient_payload.size());
    e.coded.means_residual_bytes += p.coded.means_residual_bytes;
    const RateControlStats& st = part.stats;
    whole.stats.trials += st.trials;
    whole.stats.bases_tried += st.bases_tried;
    whole.stats.bases_estimated += st.bases_estimated;
    whole.stats.bases_out_of_reach += st.bases_out_of_reach;
    whole.stats.start_bases += st.start_bases;
    whole.stats.highest_bases += st.highest_bases;
    whole.stats.met = whole.stats.met && st.met;
  }
  e.basis_payload = basis.take();
  e.coefficient_payload = coefficients.take();
  e.model.first_frame = where.first_frame;
  e.model.frames = where.frame_count;
  e.model.vertices = where.vertices;
  return whole;
}

// Clusters are encoded in two lanes of about equal vertex counts (largest cluster first, each to the lane with
// fewer vertices so far; in a lane, larger first). Balanced lanes run side by side on two or three threads, each
// cluster on one (a small cluster's encode gains little from a second thread: pjump's 20 clusters, `cobra_enc --kg
// 0.3` 1.55 -> 1.36 s); otherwise one after the other with every thread (nested OpenMP regions would run on one).
// Each lane has its share of the goal and passes its slack from cluster to cluster. The smallest cluster is kept back
// as the last one: encoded once both lanes are done, with what they left, so that no lane's slack is lost (with two
// lanes each ending on its own, cesiumman, whose one lane is a single cluster of 70% of its vertices, ended 1% under
// its goal and took 0.5-0.7% more bytes at KG 0.5 and 1). The lanes, not the thread count, fix every share: the
// stream is the same for any count.
constexpr size_t kClusterLanes = 2;

struct ClusterOrder {
  std::vector<std::vector<uint32_t>> lanes;
  std::vector<size_t> lane_vertices;
  uint32_t last = 0;  // encoded after the lanes
  // Whether the lanes are close enough in size to gain from running side by side, each cluster on one thread. With
  // per-cluster times in proportion to vertices, side by side takes max(A, B) against (A + B) / S one after the
  // other with S the gain of a second thread inside a cluster (1.3-2, the larger the cluster the more): a wash for
  // chickenCrossing's 1055 against 1467, a loss for cesiumman's 742 against 2308 (KG 0.3 encode 231 ms side by side,
  // 181 ms one after the other, in consecutive cobra_codec_bench runs).
  bool balanced() const {
    const size_t low = *std::min_element(lane_vertices.begin(), lane_vertices.end());
    const size_t high = *std::max_element(lane_vertices.begin(), lane_vertices.end());
    return low >= kBalancedLanes * double(high);
  }
  static constexpr double kBalancedLanes = 0.7;
};

ClusterOrder cluster_order(const ClusterLayout& layout) {
  std::vector<uint32_t> by_size(layout.count());
  for (uint32_t k = 0; k < layout.count(); ++k) by_size[k] = k;
  std::stable_sort(by_size.begin(), by_size.end(), [&](uint32_t a, uint32_t b) {
    return layout.vertices[a].size() > layout.vertices[b].size();
  });
  ClusterOrder order;
  order.last = by_size.back();
  by_size.pop_back();
  order.lanes.resize(kClusterLanes);
  order.lane_vertices.assign(kClusterLanes, 0);
  std::vector<size_t>& lane_vertices = order.lane_vertices;
  for (uint32_t k : by_size) {
    const size_t lane = size_t(std::min_element(lane_vertices.begin(), lane_vertices.end()) - lane_vertices.begin());
    order.lanes[lane].push_back(k);
    lane_vertices[lane] += layout.vertices[k].size();
  }
  return order;
}

// A segment as its vertex clusters' encodes, each over its own vertices and triangles with its share (by vertices)
// of what the clusters before it in its lane left of the lane's goal (a squared error or size; a maximum error as it
// is): a trial lands just under its goal, and the slack goes on to the next cluster instead of being lost.
EncodedSegment encode_clusters(const float* frames, const SegmentFrames& where, const RateGoal& goal,
                               const RateControlFixed& fixed, ClusterLayout layout,
                               const TraversalPlan& mesh_plan, int threads, EncodeProgress& progress) {
  std::vector<EncodedSegment> parts(layout.count());
  auto encode_cluster = [&](uint32_t k, double share_value, int cluster_threads) {
    const uint32_t n = uint32_t(layout.vertices[k].size());
    const std::vector<float> own = frames_at(frames, where.frame_count, where.vertices, layout.vertices[k]);
    RateGoal share = goal;
    if (goal.kind != RateGoal::Kind::kMaxError) share.value = share_value;
    const SegmentFrames part{own.data(), where.first_frame, where.frame_count, n, where.index, /*cluster_part=*/true};
    TrajectoryGram gram = trajectory_gram(TrajectoryView(own.data(), where.frame_count, n), cluster_threads);
    parts[k] = encode_segment(own.data(), part, std::move(gram), share, fixed, layout.plans[k], cluster_threads,
                              progress);
  };
  auto spent = [&](uint32_t k) {
    const SegmentEncoding& e = parts[k].encoding;
    return goal.kind == RateGoal::Kind::kSquaredError ? e.squared_error
           : goal.kind == RateGoal::Kind::kBytes      ? double(e.bytes())
                                                      : 0.0;
  };
  const ClusterOrder order = cluster_order(layout);
  const bool side_by_side = threads >= 2 && threads < 4 && order.balanced();
  parallel_for(int64_t(order.lanes.size()), side_by_side ? int(order.lanes.size()) : 1, [&](int64_t l) {
    const std::vector<uint32_t>& lane = order.lanes[size_t(l)];
    size_t vertices_left = order.lane_vertices[size_t(l)];
    double left = goal.value * vertices_left / where.vertices;
    for (uint32_t k : lane) {
      const uint32_t n = uint32_t(layout.vertices[k].size());
      encode_cluster(k, left * n / vertices_left, side_by_side ? 1 : threads);
      vertices_left -= n;
      left = std::max(0.0, left - spent(k));
    }
  });
  double left = goal.value;
  for (uint32_t k = 0; k < layout.count(); ++k)
    if (k != order.last) left -= spent(k);
  encode_cluster(order.last, std::max(0.0, left), threads);
  return combined(parts, where, std::move(layout), mesh_plan, threads);
}

// The largest change of error across a seam, per vertex: |(a^_f - a^_{f-1}) - (a_f - a_{f-1})|.
double seam_jump(const EncodedSegment& before, const EncodedSegment& after) {
  double worst = 0;
  for (size_t i = 0; i < before.last_decoded.size(); i += 3) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double decoded = double(after.first_decoded[i + k]) - double(before.last_decoded[i + k]);
      const double original = double(after.first_original[i + k]) - double(before.last_original[i + k]);
      d2 += (decoded - original) * (decoded - original);
    }
    worst = std::max(worst, d2);
  }
  return std::sqrt(worst);
}

// Corner texture coordinate indices follow the triangles: put them in the stream's triangle order. Each output
// triangle is an input one, rotated (orientation kept); equal triangles pair up in order.
std::vector<uint32_t> corners_in_output_order(const std::vector<Triangle>& input, const std::vector<uint32_t>& corners,
                                              const std::vector<Triangle>& output) {
  auto rotation = [](const Triangle& t) { return int(std::min_element(t.begin(), t.end()) - t.begin()); };
  auto canonical = [&](const Triangle& t) {
    const int r = rotation(t);
    return Triangle{t[size_t(r)], t[size_t((r + 1) % 3)], t[size_t((r + 2) % 3)]};
  };
  std::map<Triangle, std::vector<size_t>> unused;
  for (size_t t = input.size(); t-- > 0;) unused[canonical(input[t])].push_back(t);
  std::vector<uint32_t> out;
  out.reserve(corners.size());
  for (const Triangle& o : output) {
    std::vector<size_t>& candidates = unused[canonical(o)];
    if (candidates.empty()) throw Error(ErrorCode::kInternal, "an output triangle has no input triangle");
    const size_t t = candidates.back();
    candidates.pop_back();
    const int shift = rotation(input[t]) - rotation(o);
    for (int k = 0; k < 3; ++k) out.push_back(corners[3 * t + size_t((k + shift + 3) % 3)]);
  }
  return out;
}

// The optional sections of what stays the same in every frame: attributes, parts, materials.
std::vector<std::pair<SectionTag, std::vector<uint8_t>>> static_sections(const Animation& mesh, uint32_t vertices,
                                                                         const std::vector<Triangle>& output) {
  std::vector<std::pair<SectionTag, std::vector<uint8_t>>> sections;
  if (!mesh.attributes.empty()) {
    VertexAttributes attributes = mesh.attributes;
    if (!attributes.corner_texcoord_indices.empty())
      attributes.corner_texcoord_indices = corners_in_output_order(mesh.triangles, mesh.attributes.corner_texcoord_indices, output);
    ByteWriter out;
    encode_attributes(attributes, vertices, output.size(), out);
    sections.push_back({kAttributesTag, out.take()});
  }
  if (!mesh.parts.empty()) sections.push_back({kPartsTag, write_mesh_parts(mesh.parts)});
  if (!mesh.materials.empty())
    sections.push_back({kMaterialsTag, std::vector<uint8_t>(mesh.materials.begin(), mesh.materials.end())});
  return sections;
}

std::string static_section_name(const SectionTag& tag) {
  return tag == kAttributesTag ? "attributes" : tag == kPartsTag ? "parts" : "materials";
}

}  // namespace

std::unique_ptr<FrameSource> animation_frames(const Animation& animation) {
  class InMemory final : public FrameSource {
   public:
    explicit InMemory(const Animation& a) : a_(a) {}
    uint32_t frames() const override { return a_.frames; }
    uint32_t vertices() const override { return a_.vertices; }
    float start_frame() const override { return a_.start_frame; }
    float sample_rate() const override { return a_.sample_rate; }
    void read(uint32_t first, uint32_t count, float* out) override {
      std::copy_n(a_.vertex(first, 0), size_t(count) * a_.vertices * 3, out);
    }
    const float* resident() const override { return a_.positions.data(); }

   private:
    const Animation& a_;
  };
  return std::make_unique<InMemory>(animation);
}

std::vector<uint8_t> encode(const Animation& a, const EncodeOptions& options, EncodeReport* report) {
  validate_position_count(a);  // the rest of validate() runs on the frames as they are read
  return encode(*animation_frames(a), a, options, report);
}

std::vector<uint8_t> encode(FrameSource& source, const std::vector<Triangle>& triangles, const EncodeOptions& options,
                            EncodeReport* report) {
  Animation mesh;
  mesh.triangles = triangles;
  return encode(source, mesh, options, report);
}

RangeStatistics scan_frames(FrameSource& frames, uint32_t first, uint32_t count) {
  if (first > frames.frames())
    throw Error(ErrorCode::kInvalidArgument, "frame " + std::to_string(first) + " of " + std::to_string(frames.frames()));
  return scan_range(frames, first, std::min<uint32_t>(count, frames.frames() - first), nullptr);
}

AnimationStatistics whole_statistics(const std::vector<RangeStatistics>& ranges) {
  AnimationStatistics whole;
  for (const RangeStatistics& r : ranges) {
    if (r.first_frame != whole.frames)
      throw Error(ErrorCode::kInvalidArgument, "a range of statistics starts at frame " + std::to_string(r.first_frame) +
                                                   " where frame " + std::to_string(whole.frames) + " was expected");
    for (double spread : r.spreads) whole.spread += spread;  // in frame order, as one scan adds them
    whole.frames += uint32_t(r.spreads.size());
    for (int k = 0; k < 3; ++k) {
      whole.box_min[k] = std::min(whole.box_min[k], r.box_min[k]);
      whole.box_max[k] = std::max(whole.box_max[k], r.box_max[k]);
    }
  }
  return whole;
}

uint32_t basis_refits_for_size(uint32_t frames, uint32_t vertices) {
  constexpr double kSamplesAtTwoRefits = double(1u << 19);
  const double samples = std::max(3.0 * frames * vertices, 1.0);
  return uint32_t(std::clamp(std::floor(2 * kSamplesAtTwoRefits / samples), 2.0, double(kMaxBasisRefits)));
}

std::vector<FrameRange> encode_windows(uint32_t frames, uint32_t vertices, const std::vector<Clip>& clips) {
  validate_clips(clips, frames);
  std::vector<FrameRange> out;
  for (const Window& w : plan_windows(frames, clips, window_frame_limit(vertices)))
    out.push_back({w.run.first_frame, w.run.frames});
  return out;
}

std::vector<uint8_t> encode(FrameSource& source, const Animation& mesh, const EncodeOptions& options,
                            EncodeReport* report) {
  if (options.first_frame || options.frame_count) {
    const uint64_t end = options.frame_count ? uint64_t(options.first_frame) + options.frame_count : source.frames();
    if (options.first_frame >= source.frames() || end > source.frames())
      throw Error(ErrorCode::kInvalidArgument, "frames " + std::to_string(options.first_frame) + ".." +
                                                   std::to_string(end) + " of " + std::to_string(source.frames()));
    FrameRangeSource range(source, options.first_frame, uint32_t(end - options.first_frame));
    EncodeOptions whole_options = options;
    whole_options.first_frame = whole_options.frame_count = 0;
    return encode(range, mesh, whole_options, report);
  }
  check_options(options);
  const uint32_t F = source.frames(), V = source.vertices();
  const std::vector<Triangle>& triangles = mesh.triangles;
  validate_layout(F, V, triangles);
  validate_clips(mesh.clips, F);
  validate_static_data(mesh, V);
  const int threads = resolve_thread_count(options.threads);
  EncodeProgress progress(options.progress, F);
  // The frames are scanned (and checked) in any case; KG is relative to the whole animation when it is given.
  const RangeStatistics own = scan_range(source, 0, F, &progress);
  const SourceStatistics statistics = source_statistics(options.whole.frames ? options.whole : whole_statistics({own}));
  const uint32_t whole_frames = options.whole.frames ? options.whole.frames : F;

  ByteWriter connectivity_out;
  Connectivity connectivity = encode_connectivity(V, triangles, connectivity_out);
  const HalfEdgeMesh half_edges(connectivity);
  TraversalPlan plan = plan_traversal(connectivity, half_edges);
  const uint32_t clusters_asked = clusters_wanted(options, V);

  StreamHeader header;
  header.frames = F;
  header.vertices = V;
  header.triangles = uint32_t(connectivity.triangles.size());
  header.start_frame = source.start_frame();
  header.sample_rate = source.sample_rate();

  RateGoal goal;
  std::string target;
  const uint64_t bytes_target = options.target_bytes ? options.target_bytes
                                : options.target_bpfv > 0 ? uint64_t(options.target_bpfv * double(F) * V / 8.0)
                                                          : 0;
  if (options.target_max_error > 0) {
    goal = {RateGoal::Kind::kMaxError, options.target_max_error};
    target = "max_error<=" + number(options.target_max_error);
  } else if (bytes_target) {
    goal.kind = RateGoal::Kind::kBytes;
    target = "bytes<=" + std::to_string(bytes_target);
  } else {
    goal = {RateGoal::Kind::kSquaredError, squared_error_for_kg(statistics, whole_frames, V, options.target_kg)};
    target = "kg<=" + number(options.target_kg);
  }

  // With every knob given there is nothing to search and no target to meet.
  const bool knobs_fixed = options.bases && options.coefficient_step > 0 &&
                           (options.basis_step > 0 || options.basis_coding != BasisCoding::kCobra);
  if (knobs_fixed) target = "none (knobs fixed)";
  const BasisMethod basis_method = options.basis_coding == BasisCoding::kFloat32   ? BasisMethod::kFloat32
                                   : options.basis_coding == BasisCoding::kFloat64 ? BasisMethod::kFloat64
                                                                                   : BasisMethod::kCobra;
  const RateControlFixed fixed{options.bases, options.coefficient_step, options.basis_step, basis_method,
                               basis_scheme(options),
                               options.coefficient_rounding == CoefficientRounding::kNearest ? RoundingModel{}
                                                                                             : kRateDistortionRounding,
                               options.basis_refits};

  // Windows of frames, each planned into segments and encoded before the next is read.
  std::vector<EncodedSegment> segments;
  // Clips never share a segment but by sharing a window's one PCA.
  const std::vector<Window> windows = plan_windows(F, mesh.clips, window_frame_limit(V));
  const ClipSharing sharing = options.clip_basis == ClipBasis::kShared     ? ClipSharing::kShared
                              : options.clip_basis == ClipBasis::kSeparate ? ClipSharing::kSeparate
                                                                          : ClipSharing::kAuto;
  // Automatic segments need a model of the error goal; fixed knobs and size goals keep one segment per window (per
  // clip) unless the caller asks for a length.
  auto segment_frames_in = [&](const Window& window) {
    return options.segment_frames                                 ? options.segment_frames
           : fixed.bases || goal.kind == RateGoal::Kind::kBytes ? window.run.frames
                                                                 : 0u;
  };
  const std::vector<uint8_t> clip_table = mesh.clips.empty() ? std::vector<uint8_t>() : write_clip_table(mesh.clips);
  const std::vector<std::pair<SectionTag, std::vector<uint8_t>>> static_data =
      static_sections(mesh, V, connectivity.triangles);
  // A size goal is shared by the segments in proportion to their frames, after the sections every stream has.
  double payload_bytes = 0;
  if (goal.kind == RateGoal::Kind::kBytes) {
    size_t count = 0;
    for (const Window& w : windows)
      count += std::max<size_t>(1, size_t(std::lround(double(w.run.frames) / segment_frames_in(w)))) + w.cuts.size();
    size_t fixed_bytes = kContainerPrefixBytes + (2 + 2 * count) * kMaxSectionHeaderBytes + 16 + 16 * count +
                         connectivity_out.size() + (clip_table.empty() ? 0 : kMaxSectionHeaderBytes + clip_table.size());
    for (const auto& section : static_data) fixed_bytes += kMaxSectionHeaderBytes + section.second.size();
    payload_bytes = double(bytes_target) - double(fixed_bytes);
    if (payload_bytes <= 0)
      throw Error(ErrorCode::kInvalidArgument, "a stream of " + std::to_string(bytes_target) +
                                                   " bytes cannot hold even the connectivity (" +
                                                   std::to_string(fixed_bytes) + " bytes)");
  }
  // Vertex clusters make their own Grams, so the planner's only feed its model: in float32 then, about twice as fast.
  const GramPrecision planner_precision = clusters_asked > 1 && V > 1 ? GramPrecision::kSingle : GramPrecision::kDouble;
  for (const Window& planned_window : windows) {
    const FrameRun& window = planned_window.run;
    FrameWindow frames(source, window.first_frame, window.frames);
    const double window_share = double(window.frames) / whole_frames;
    const double window_budget = goal.kind == RateGoal::Kind::kSquaredError ? goal.value * window_share
                                 : goal.kind == RateGoal::Kind::kMaxError
                                     ? aimed_squared_error(goal, window.frames, V, 0)
                                     : 1e-5 * statistics.spread * window_share;  // plan a size goal near KG 0.3
    std::vector<PlannedSegment> plan_w =
        plan_segments(frames.data(), planned_window, V, window_budget, segment_frames_in(planned_window), threads,
                      sharing, planner_precision);
    std::vector<EncodedSegment> encoded(plan_w.size());
    // Segments side by side when there are enough of them, else threads inside each; the same bytes either way.
    const int outer = int(std::min<size_t>(size_t(threads), plan_w.size()));
    const int inner = std::max(1, threads / std::max(outer, 1));
    parallel_for(int64_t(plan_w.size()), outer, [&](int64_t s) {
      PlannedSegment& p = plan_w[size_t(s)];
      RateGoal segment_goal = goal;
      // (shares add up to one; the hair off keeps their rounding from overshooting the whole)
      if (goal.kind == RateGoal::Kind::kSquaredError) segment_goal.value = window_budget * p.error_share * (1 - 1e-12);
      if (goal.kind == RateGoal::Kind::kBytes) segment_goal.value = payload_bytes * double(p.run.frames) / F;
      SegmentFrames where{frames.data() + size_t(p.run.first_frame) * V * 3, window.first_frame + p.run.first_frame,
                          p.run.frames, V, uint32_t(segments.size() + size_t(s))};
      // By the whole segment's size, clusters or not: the extra work stays bounded on a large mesh too.
      RateControlFixed segment_fixed = fixed;
      if (fixed.basis_refits == kBasisRefitsBySize) segment_fixed.basis_refits = basis_refits_for_size(p.run.frames, V);
      // Vertex clusters by the segment's own frames, so that a range encoded on its own clusters as in the whole.
      uint32_t made = 1;
      std::vector<uint8_t> labels;
      if (clusters_asked > 1 && V > 1)
        labels = cluster_vertices(where.positions, where.frame_count, V, clusters_asked, &made);
      if (made == 1 && planner_precision == GramPrecision::kSingle)  // (rare: too few distinct positions)
        p.gram = trajectory_gram(TrajectoryView(where.positions, where.frame_count, V), inner);
      if (made > 1) p.gram = TrajectoryGram();  // the clusters make their own: (3F)^2 doubles less while they run
      encoded[size_t(s)] =
          made > 1 ? encode_clusters(where.positions, where, segment_goal, segment_fixed,
                                     cluster_layout(connectivity, half_edges, std::move(labels), made, inner), plan,
                                     inner, progress)
                   : encode_segment(where.positions, where, std::move(p.gram), segment_goal, segment_fixed, plan, inner,
                                    progress);
    });
    for (EncodedSegment& e : encoded) segments.push_back(std::move(e));
  }

  for (const EncodedSegment& s : segments)
    header.segments.push_back({s.encoding.model.first_frame, s.encoding.model.frames});
  const std::vector<uint8_t> head = write_stream_header(header);
  ContainerWriter container;
  container.add(kHeaderTag, head);
  container.add(kConnectivityTag, connectivity_out.bytes());
  if (!clip_table.empty()) container.add(kClipsTag, clip_table);
  for (const auto& [tag, payload] : static_data) container.add(tag, payload);
  for (const EncodedSegment& s : segments) {
    container.add(kBasisTag, s.encoding.basis_payload);
    container.add(kCoefficientsTag, s.encoding.coefficient_payload);
  }
  std::vector<uint8_t> stream = container.finish();

  if (report) {
    EncodeReport& r = *report;
    r = EncodeReport();
    r.frames = F;
    r.vertices = V;
    r.triangles = header.triangles;
    r.total_bytes = stream.size();
    size_t payloads = head.size() + connectivity_out.size() + clip_table.size();
    for (const auto& section : static_data) payloads += section.second.size();
    for (const EncodedSegment& s : segments) payloads += s.encoding.bytes();
    r.section_bytes["container"] = stream.size() - payloads;  // the prefix and the section headers
    if (!clip_table.empty()) r.section_bytes["clips"] = clip_table.size();
    for (const auto& [tag, payload] : static_data) r.section_bytes[static_section_name(tag)] = payload.size();
    r.section_bytes["header"] = head.size();
    r.section_bytes["connectivity"] = connectivity_out.size();
    r.bpfv = 8.0 * double(stream.size()) / (double(F) * V);
    auto kg = [&](double squared_error) {
      return statistics.spread > 0 ? 100.0 * std::sqrt(squared_error / statistics.spread)
                                   : (squared_error == 0 ? 0.0 : INFINITY);
    };
    double squared_error = 0;
    bool met = true;
    for (size_t i = 0; i < segments.size(); ++i) {
      const SegmentEncoding& e = segments[i].encoding;
      r.section_bytes["basis"] += e.basis_payload.size() - segments[i].label_bytes;  // the labels apart
      r.section_bytes["coefficients"] += e.coefficient_payload.size();
      r.means_bytes += e.coded.means_residual_bytes;
      double segment_error = 0;
      for (double f : e.frame_squared_errors) segment_error += f;
      for (double f : e.frame_squared_errors) squared_error += f;  // frame order, as kg_error adds
      r.max_error = std::max(r.max_error, e.max_error);
      r.bases = std::max(r.bases, e.knobs.bases);
      r.clusters = std::max(r.clusters, segments[i].clusters);
      if (segments[i].label_bytes) r.section_bytes["clusters"] += segments[i].label_bytes;
      r.trial_encodes += segments[i].stats.trials;
      r.bases_tried += segments[i].stats.bases_tried;
      r.bases_estimated += segments[i].stats.bases_estimated;
      r.bases_out_of_reach += segments[i].stats.bases_out_of_reach;
      met = met && segments[i].stats.met;
      SegmentReport sr;
      sr.first_frame = e.model.first_frame;
      sr.frames = e.model.frames;
      sr.bases = e.knobs.bases;
      sr.bytes = e.bytes();
      sr.kg_error = kg(segment_error);
      sr.max_error = e.max_error;
      sr.first_frame_max_error = e.frame_max_errors.front();
      sr.last_frame_max_error = e.frame_max_errors.back();
      sr.seam_jump = i ? seam_jump(segments[i - 1], segments[i]) : 0.0;
      sr.search_start_bases = segments[i].stats.start_bases;
      sr.highest_bases_weighed = segments[i].stats.highest_bases;
      sr.basis_refits = e.knobs.basis_refits;
      r.segments.push_back(sr);
    }
    r.kg_error = kg(squared_error);
    // Knobs and COBRA constants of the first segment (the only one, unless the animation was cut).
    const SegmentEncoding& first = segments.front().encoding;
    r.coefficient_step = first.knobs.coefficient_step;
    r.basis_step = first.knobs.basis_step;
    r.means_step = first.coded.means_step;
    r.power_law_k = first.coded.law.k;
    r.power_law_q = first.coded.law.q;
    r.power_law_a = first.coded.law.a;
    r.predictor_orders = first.coded.orders;
    r.means_predictor_order = first.coded.means_order;
    r.target = target;
    r.clips = mesh.clips;
    // Per-segment goals add up to the whole one (errors, sizes) or equal it (max error).
    r.target_met = knobs_fixed || met;
  }
  return stream;
}

}  // namespace cobra
