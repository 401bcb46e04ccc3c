// Rate control meets every kind of target on its own reconstruction, and what it reports is what decodes.
#include <gtest/gtest.h>

#include <cmath>

#include "cobra/cobra.hpp"
#include "codec/rate_control.hpp"
#include "codec/segment_encoder.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

Animation wave() {
  procedural::SheetOptions o;
  o.columns = 20, o.rows = 16, o.frames = 48, o.components = 2;
  return procedural::make_sheet_animation(o);
}

// What a SegmentEncoder of the whole animation as one segment is built from.
struct WholeSegment {
  explicit WholeSegment(const Animation& a)
      : plan(plan_of(a)),
        frames{a.positions.data(), 0, a.frames, a.vertices, 0},
        view(frames.positions, a.frames, a.vertices),
        gram(trajectory_gram(view, 1)) {}
  static TraversalPlan plan_of(const Animation& a) {
    ByteWriter connectivity_out;
    return plan_traversal(encode_connectivity(a.vertices, a.triangles, connectivity_out));
  }
  TraversalPlan plan;
  SegmentFrames frames;
  TrajectoryView view;
  TrajectoryGram gram;
};

TEST(RateControl, KgTargetIsMetAndNotOvershotByMuch) {
  Animation a = wave();
  for (double target : {0.5, 0.2, 0.05}) {
    EncodeOptions o;
    o.target_kg = target;
    EncodeReport r;
    Animation back = decode(encode(a, o, &r));
    EXPECT_TRUE(r.target_met);
    EXPECT_LE(kg_error(a, back), target);
    // On this 640-vertex sheet the error and the size move by up to 10% between neighbouring steps (many vertices
    // round alike), so the smallest stream that meets the target may lie that far under it (0.86 x at KG 0.2).
    EXPECT_GE(kg_error(a, back), 0.8 * target) << "a KG far under the target wastes bits";
    EXPECT_EQ(r.target.rfind("kg<=", 0), 0u) << r.target;
  }
}

TEST(RateControl, MaxErrorTargetIsMet) {
  Animation a = wave();
  const double diagonal = bounding_box_diagonal(a);
  for (double fraction : {1e-2, 1e-3}) {
    EncodeOptions o;
    o.target_max_error = fraction * diagonal;
    EncodeReport r;
    Animation back = decode(encode(a, o, &r));
    EXPECT_TRUE(r.target_met);
    EXPECT_LE(max_vertex_error(a, back), o.target_max_error);
    EXPECT_EQ(max_vertex_error(a, back), r.max_error);
  }
}

TEST(RateControl, SizeTargetsFitAndFinerBudgetsGiveLowerError) {
  Animation a = wave();
  double previous_kg = INFINITY;
  for (uint64_t bytes : {2000u, 3000u, 5000u}) {
    EncodeOptions o;
    o.target_bytes = bytes;
    EncodeReport r;
    std::vector<uint8_t> stream = encode(a, o, &r);
    EXPECT_TRUE(r.target_met);
    EXPECT_LE(stream.size(), bytes);
    EXPECT_GE(stream.size(), bytes * 8 / 10) << "most of the budget is used";
    EXPECT_LT(r.kg_error, previous_kg);
    previous_kg = r.kg_error;
  }
  EncodeOptions o;
  o.target_bpfv = 2.0;
  EncodeReport r;
  std::vector<uint8_t> stream = encode(a, o, &r);
  EXPECT_LE(8.0 * double(stream.size()) / (double(a.frames) * a.vertices), 2.0);
}

TEST(RateControl, ImpossibleSizeIsAnInvalidArgument) {
  EncodeOptions o;
  o.target_bytes = 40;
  EXPECT_THROW(encode(wave(), o), Error);
}

TEST(RateControl, FixedBasesAreKeptWhileStepsAreSearched) {
  EncodeOptions o;
  o.bases = 12;
  o.target_kg = 0.3;
  EncodeReport r;
  Animation a = wave();
  Animation back = decode(encode(a, o, &r));
  EXPECT_EQ(r.bases, 12u);
  EXPECT_TRUE(r.target_met);
  EXPECT_LE(kg_error(a, back), 0.3);
}

// The wave as one segment of up to 16 PCA vectors, and knobs at 12 of them (nearest rounding, no refits) that give
// the coefficients and the basis a thousandth of the energy each. Neither copied nor moved: the encoder points into
// the animation and the plan.
struct WaveAtFixedKnobs {
  WaveAtFixedKnobs()
      : animation(wave()), whole(animation), segment(whole.frames, whole.view, whole.gram, request(), whole.plan, 2) {
    knobs.bases = 12;
    knobs.coefficient_step =
        std::sqrt(1e-3 * segment.energy() / segment.modelled_coefficient_error(knobs.bases, 1.0));
    knobs.basis_step = std::sqrt(1e-3 * segment.energy() / segment.modelled_basis_error(knobs.bases, 1.0));
  }
  WaveAtFixedKnobs(const WaveAtFixedKnobs&) = delete;
  static PcaRequest request() {
    PcaRequest r;
    r.max_bases = 16;
    return r;
  }
  const Animation animation;
  const WholeSegment whole;
  const SegmentEncoder segment;
  Knobs knobs;
};

// The search trials' modelled error holds what rounding by rate adds (rate_distortion_rounding.hpp): it agrees with
// the decoder's reconstruction, with the rounding as without.
TEST(SegmentEncoder, ModelledErrorCountsTheRoundingByRate) {
  const WaveAtFixedKnobs w;
  const SegmentEncoder& segment = w.segment;
  Knobs k = w.knobs;
  const double nearest_error = segment.encode(k).squared_error;
  k.rounding = kRateDistortionRounding;
  const SegmentEncoding exact = segment.encode(k);
  const SegmentEncoding modelled = segment.encode(k, SegmentEncoder::Measure::kModelled);
  EXPECT_GT(exact.squared_error, 1.05 * nearest_error) << "the rounding moved too little to test anything";
  EXPECT_NEAR(modelled.squared_error / exact.squared_error, 1.0, 1e-3);
  EXPECT_EQ(modelled.coefficient_payload, exact.coefficient_payload);
}

// Fitting the basis again to the quantised coefficients lowers the error at the same knobs, and the trials' modelled
// error (from the refit's products) still agrees with the decoder's reconstruction.
TEST(SegmentEncoder, BasisRefitsLowerTheErrorAndTheModelledErrorHolds) {
  const WaveAtFixedKnobs w;
  const SegmentEncoder& segment = w.segment;
  Knobs k = w.knobs;
  k.rounding = kRateDistortionRounding;
  std::vector<double> errors;
  for (uint32_t refits : {0u, 1u, 3u}) {
    k.basis_refits = refits;
    const SegmentEncoding exact = segment.encode(k);
    const SegmentEncoding modelled = segment.encode(k, SegmentEncoder::Measure::kModelled);
    EXPECT_NEAR(modelled.squared_error / exact.squared_error, 1.0, 1e-3) << refits << " refits";
    EXPECT_EQ(modelled.basis_payload, exact.basis_payload);
    EXPECT_EQ(modelled.coefficient_payload, exact.coefficient_payload);
    errors.push_back(exact.squared_error);
  }
  EXPECT_LT(errors[1], 0.97 * errors[0]);
  EXPECT_LT(errors[2], errors[1]);
}

// N_B whose truncation error exceeds a squared-error goal are ruled out without a trial, and rightly: even with
// the finest steps their encodes miss the goal.
TEST(RateControl, BasesBeyondReachOfTheGoalAreNotTried) {
  Animation a = wave();
  const WholeSegment w(a);
  const double energy = w.gram.matrix.trace();  // of the centred trajectories
  RateGoal goal;
  goal.value = 1e-3 * energy;
  const RateControlFixed fixed;
  const SegmentEncoder segment(w.frames, w.view, w.gram, pca_request(goal, fixed, a.frames, a.vertices, energy),
                               w.plan, 2);
  RateControlStats stats;
  const SegmentEncoding e = rate_control(segment, goal, fixed, &stats);
  EXPECT_TRUE(stats.met);
  EXPECT_LE(e.squared_error, goal.value);
  EXPECT_GE(stats.bases_out_of_reach, 1) << "the search never came near N_B the bound rules out: test nothing";
  for (uint32_t n = 1; n <= segment.max_bases() && segment.truncation_error(n) > goal.value; ++n) {
    Knobs k;
    k.bases = n;
    k.coefficient_step = segment.finest_coefficient_step(n);
    k.basis_step = segment.finest_basis_step(n, k.scheme);
    EXPECT_GT(segment.encode(k).squared_error, goal.value) << n << " bases";
  }
}

// The report says where each segment's N_B search started and how high it went (what the PCA's vectors must cover);
// with N_B given there is no search.
TEST(RateControl, ReportsHowFarTheBasesSearchReached) {
  EncodeReport r;
  encode(wave(), EncodeOptions(), &r);
  ASSERT_FALSE(r.segments.empty());
  for (const SegmentReport& s : r.segments) {
    EXPECT_GT(s.search_start_bases, 0u);
    EXPECT_GE(s.highest_bases_weighed, s.search_start_bases);
    EXPECT_GE(s.highest_bases_weighed, s.bases) << "the N_B chosen was weighed";
  }
  EncodeOptions given;
  given.bases = 6;
  EncodeReport fixed;
  encode(wave(), given, &fixed);
  ASSERT_FALSE(fixed.segments.empty());
  for (const SegmentReport& s : fixed.segments) {
    EXPECT_EQ(s.search_start_bases, 0u);
    EXPECT_EQ(s.highest_bases_weighed, 0u);
  }
}

TEST(RateControl, SearchCostIsBounded) {
  EncodeReport r;
  encode(wave(), EncodeOptions(), &r);
  EXPECT_LE(r.trial_encodes, 30);
  EXPECT_GE(r.bases_tried, 2);
}

}  // namespace
}  // namespace cobra
