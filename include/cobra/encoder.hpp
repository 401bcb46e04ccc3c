// Encoding an animation into a cobra stream.
#pragma once
#include "cobra/export.hpp"
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "cobra/frame_source.hpp"

namespace cobra {

// How the basis and means travel. COBRA (the default) is the paper's method; raw floats are what most PCA codecs ship,
// kept as a comparison point.
enum class BasisCoding { kCobra, kFloat32, kFloat64 };

// For BasisCoding::kCobra, how the basis vectors are quantised and predicted. The defaults are the paper's method;
// the others are its comparison coders (docs/paper-reproduction.md), for studies and tuning.
enum class BasisQuantisation {
  kCobra,              // Eq. 19's steps through the fitted power law (the default)
  kCobraExact,         // Eq. 19's steps, each sent
  kUniform,            // one step for every basis vector (Amjoun 2007)
  kInverseEigenvalue,  // steps in proportion to 1 / eigenvalue (Heu et al. 2006)
};
enum class BasisPrediction {
  kCobra,  // per basis vector the physical predictor (order 1-4) with the lowest trial entropy (the default)
  kPhysical1, kPhysical2, kPhysical3, kPhysical4,  // one physical predictor for all ("Cob1".."Cob4")
  kLpc1, kLpc2, kLpc3, kLpc4,                      // linear prediction, least-squares weights sent
  kNone,                                           // the quantised values as they are
};

// How the PCA coefficients are rounded to their quantisation step. The decoder reads either the same way.
enum class CoefficientRounding {
  kRateDistortion,  // each value moved towards the decoder's prediction where J = D + lambda R says so (default)
  kNearest,         // to the nearest integer step
};

// Whether clips share a PCA basis: a character's clips move the same joints, so one PCA over several whole clips can
// cost less than one each; segments never mix clips otherwise.
enum class ClipBasis {
  kAuto,      // per window of whole clips, whichever the segment planner's rate model prefers (the default)
  kShared,    // one PCA per window of whole clips
  kSeparate,  // each clip its own segments
};

// What KG targets are relative to, for encoding the ranges of one animation apart (on several machines) and joining
// them (join_streams): scan each range (scan_frames), combine the scans in frame order (whole_statistics), and give
// the whole to every range's encode (EncodeOptions::whole).
struct RangeStatistics {
  uint32_t first_frame = 0;
  std::vector<double> spreads;  // per frame: the sum of squared distances of its vertices from its centroid
  double box_min[3] = {INFINITY, INFINITY, INFINITY}, box_max[3] = {-INFINITY, -INFINITY, -INFINITY};
};
struct AnimationStatistics {
  uint32_t frames = 0;  // 0: none given
  double spread = 0;    // the frames' spreads summed in frame order
  double box_min[3] = {INFINITY, INFINITY, INFINITY}, box_max[3] = {-INFINITY, -INFINITY, -INFINITY};
};
// Frames [first, first + count) of `frames` (count clipped to the end); throws kInvalidArgument for a non-finite
// position, naming the vertex and frame.
COBRA_EXPORT RangeStatistics scan_frames(FrameSource& frames, uint32_t first = 0, uint32_t count = UINT32_MAX);
// Consecutive ranges' scans, in frame order, as the whole animation's; throws kInvalidArgument if they leave a gap.
COBRA_EXPORT AnimationStatistics whole_statistics(const std::vector<RangeStatistics>& ranges);

// The windows the encoder cuts an animation of this size (and clips) into: each is encoded on its own, so encoding
// each as a range (with the whole's statistics) and joining the streams gives the whole encode's stream.
COBRA_EXPORT std::vector<FrameRange> encode_windows(uint32_t frames, uint32_t vertices,
                                                    const std::vector<Clip>& clips = {});

// EncodeOptions::basis_refits: chosen by the segment's size (basis_refits_for_size), and the most it may be.
constexpr uint32_t kBasisRefitsBySize = 0xFFFFFFFFu;
constexpr uint32_t kMaxBasisRefits = 16;

// The refits kBasisRefitsBySize gives a segment of F frames and V vertices: 2 from 2^19 samples (3FV) up, more below
// in inverse proportion to the samples (their cost stays near that of 2 refits there), at most kMaxBasisRefits. On
// fox_walk (19,140 samples) 16 take 2.0% off the stream against 2 (docs/results/short_clip_framing.md).
COBRA_EXPORT uint32_t basis_refits_for_size(uint32_t frames, uint32_t vertices);

// One target, and the three knobs of the method. The encoder finds the lowest-rate knobs that meet the target (or,
// for a size target, the lowest error that fits); a knob set to non-zero is used as given.
struct EncodeOptions {
  // Targets: the first non-zero of target_max_error, target_bpfv, target_bytes wins; otherwise target_kg.
  // KG 0.15 (the default) keeps motion visually faithful on character animation.
  double target_kg = 0.15;
  double target_max_error = 0;  // no vertex in any frame further than this from its input position (scene units)
  double target_bpfv = 0;       // bits per frame per vertex, everything counted
  uint64_t target_bytes = 0;    // the whole stream
  uint32_t bases = 0;           // N_B, the number of PCA basis vectors kept
  double coefficient_step = 0;  // quantisation step of the PCA coefficients, scene units
  double basis_step = 0;        // COBRA's Q: the basis and means quantisation constant (Eq. 19)
  BasisCoding basis_coding = BasisCoding::kCobra;
  BasisQuantisation basis_quantisation = BasisQuantisation::kCobra;
  BasisPrediction basis_prediction = BasisPrediction::kCobra;
  CoefficientRounding coefficient_rounding = CoefficientRounding::kRateDistortion;
  // Times the basis and means are fitted again, by least squares, to the coefficients as quantised; each refit but
  // the last quantises the coefficients again against the new basis. The stream format is the same and the decoder
  // does nothing more. 0: the PCA's basis, as the paper codes it. kBasisRefitsBySize (the default): by each
  // segment's size, so that small clips, where a byte weighs most, get up to kMaxBasisRefits.
  uint32_t basis_refits = kBasisRefitsBySize;
  // Temporal segments, each with its own PCA and independently decodable. 0 (the default) lets the encoder choose:
  // within windows of up to 1024 frames it compares splits into 2^j equal segments on a rate model of their
  // eigenvalues. Any other value cuts segments of (about) that many frames.
  uint32_t segment_frames = 0;
  ClipBasis clip_basis = ClipBasis::kAuto;
  // Vertex clusters, each with a PCA of its own in every segment (clustered PCA): vertices grouped by position and
  // motion. 0 (the default): about one per 800 vertices (at most 64), or none when a knob is given or the basis is
  // stored raw; 1: none, one PCA over all vertices; any other value: up to that many (at most 64).
  uint32_t clusters = 0;
  // Only frames [first_frame, first_frame + frame_count) of the input (frame_count 0: to its end), as a stream of
  // their own; the clips given (Animation::clips) are then the range's. With `whole` the statistics of the whole
  // animation, KG is relative to it, and a range that is one of encode_windows() comes out as in the whole encode.
  uint32_t first_frame = 0, frame_count = 0;
  AnimationStatistics whole;
  // Threads to use (0: every core). The stream is identical for any count.
  int threads = 0;
  // Called as the work advances, from one thread at a time (not always the caller's): the share done so far
  // (0..1, never decreasing) and what is being done ("scanning", "analysing", "encoding"). Empty: none.
  std::function<void(double done, const char* stage)> progress;
};

// One temporal segment as encoded.
struct SegmentReport {
  uint32_t first_frame = 0, frames = 0, bases = 0;
  size_t bytes = 0;              // its basis and coefficient sections
  double kg_error = 0;           // over its frames, against the whole animation's spread
  double max_error = 0;
  double first_frame_max_error = 0, last_frame_max_error = 0;
  // Against the previous segment: the largest change of error between its last frame and this one's first, per
  // vertex (what shows as a jump at the seam; 0 for the first segment).
  double seam_jump = 0;
  // Rate control's N_B search: the N_B it started from (the truncation error's guess) and the highest it weighed;
  // 0 when N_B was given.
  uint32_t search_start_bases = 0, highest_bases_weighed = 0;
  uint32_t basis_refits = 0;  // as used (EncodeOptions::basis_refits resolved)
};

// What the encoder did and what its own reconstruction (bit-identical to the decoder's) measures.
struct EncodeReport {
  uint32_t frames = 0, vertices = 0, triangles = 0;
  size_t total_bytes = 0;
  std::map<std::string, size_t> section_bytes;
  double bpfv = 0;  // 8 * total_bytes / (F * V)
  double kg_error = 0;
  double max_error = 0;
  uint32_t bases = 0;     // the most of any segment (with clusters: the clusters' bases together)
  uint32_t clusters = 1;  // vertex clusters, each with its own PCA
  double coefficient_step = 0;
  double basis_step = 0;
  double means_step = 0;
  double power_law_k = 0, power_law_q = 0, power_law_a = 0;  // Q_i = k * i^q + a
  std::vector<int> predictor_orders;                          // per basis vector, 1..4
  int means_predictor_order = 0;
  size_t means_bytes = 0;  // of section_bytes["basis"], what the means' residuals take (all segments)
  std::string target;       // e.g. "kg<=0.15", "max_error<=0.01", "bytes<=100000"
  bool target_met = false;  // false only if no setting could reach it (e.g. a max error below float precision)
  int trial_encodes = 0;    // rate-control cost: trial encodes after the one PCA
  int bases_tried = 0;        // N_B values tried, over all segments
  int bases_estimated = 0;    // of those, weighed on one trial near the target (the best then searched to it)
  int bases_out_of_reach = 0; // N_B ruled out without a trial (their truncation error alone misses the target)
  std::vector<SegmentReport> segments;
  std::vector<Clip> clips;
};

// Encodes; throws cobra::Error on invalid input. report may be null.
COBRA_EXPORT std::vector<uint8_t> encode(const Animation& animation, const EncodeOptions& options, EncodeReport* report = nullptr);
// The same from frames read on demand (memory: one window of frames, not the animation); the same stream as
// encoding those frames from memory. `mesh` gives the triangles, clips and static attributes (not its positions).
COBRA_EXPORT std::vector<uint8_t> encode(FrameSource& frames, const Animation& mesh, const EncodeOptions& options,
                                         EncodeReport* report = nullptr);
COBRA_EXPORT std::vector<uint8_t> encode(FrameSource& frames, const std::vector<Triangle>& triangles,
                                         const EncodeOptions& options, EncodeReport* report = nullptr);

}  // namespace cobra
