// Temporal segments, threads and streamed input: each must leave the decoder's output exactly the encoder's.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <set>

#include "cobra/cobra.hpp"
#include "codec/segment_planner.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

}  // namespace
// Two different motions back to back: the second half moves each vertex as the first half moved its mirror image
// across the sheet, so the two halves share no spatial modes and one PCA over both pays for the bases of each.
Animation changing_motion(uint32_t frames_each) {
  Animation a = procedural::make_sheet_animation({40, 30, frames_each});
  const uint32_t V = a.vertices;
  std::vector<float> second(a.positions.size());
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < V; ++v)
      for (int k = 0; k < 3; ++k) {
        const uint32_t mirror = V - 1 - v;
        second[(size_t(f) * V + v) * 3 + k] = a.vertex(0, v)[k] + (a.vertex(f, mirror)[k] - a.vertex(0, mirror)[k]);
      }
  a.positions.insert(a.positions.end(), second.begin(), second.end());
  a.frames *= 2;
  return a;
}

namespace {
TEST(Segments, FixedLengthSegmentsDecodeExactlyWithRandomAccess) {
  Animation a = procedural::make_sheet_animation({16, 12, 120});
  EncodeOptions o;
  o.segment_frames = 40;
  EncodeReport r;
  std::vector<uint8_t> stream = encode(a, o, &r);
  ASSERT_EQ(r.segments.size(), 3u);
  Decoder d(stream);
  ASSERT_EQ(d.segment_count(), 3u);
  Animation all = d.decode_all();
  EXPECT_EQ(kg_error(a, all), r.kg_error);
  EXPECT_EQ(max_vertex_error(a, all), r.max_error);
  EXPECT_LE(r.kg_error, o.target_kg);
  std::vector<float> frame(size_t(a.vertices) * 3);
  for (uint32_t f : {0u, 39u, 40u, 41u, 79u, 80u, 119u}) {
    d.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.vertex(f, 0))) << "frame " << f;
  }
  for (size_t i = 0; i < r.segments.size(); ++i) {
    const SegmentReport& s = r.segments[i];
    EXPECT_EQ(s.first_frame, 40 * i);
    EXPECT_EQ(d.segment(uint32_t(i)).first_frame, s.first_frame);
    EXPECT_LE(s.first_frame_max_error, s.max_error);
    EXPECT_LE(s.last_frame_max_error, s.max_error);
    if (i) {
      EXPECT_LE(s.seam_jump, s.first_frame_max_error + r.segments[i - 1].last_frame_max_error + 1e-7);
    }
  }
}

TEST(Segments, StreamIsTheSameForAnyThreadCount) {
  for (uint32_t segment_frames : {0u, 30u}) {
    Animation a = procedural::make_sheet_animation({20, 16, 90});
    EncodeOptions o;
    o.segment_frames = segment_frames;
    o.threads = 1;
    const std::vector<uint8_t> one = encode(a, o);
    o.threads = 2;
    EXPECT_EQ(encode(a, o), one) << "segment frames " << segment_frames;
    o.threads = 3;
    EXPECT_EQ(encode(a, o), one) << "segment frames " << segment_frames;
  }
}

TEST(Segments, StreamedPointCacheGivesTheSameStreamAsMemory) {
  Animation a = procedural::make_sheet_animation({12, 10, 70});
  const std::string path = (std::filesystem::temp_directory_path() / "cobra_segments_test.pc2").string();
  write_animation(path, a);
  EncodeOptions o;
  o.segment_frames = 35;
  std::unique_ptr<FrameSource> source = open_point_cache(path);
  EXPECT_EQ(source->frames(), a.frames);
  EXPECT_EQ(encode(*source, a.triangles, o), encode(a, o));
  std::filesystem::remove(path);
}

// The rate model's choice against real encodes of the alternatives: within 2% of the best of one PCA, halves and
// quarters.
TEST(Segments, AutomaticChoiceIsNearTheBestOfTheAlternatives) {
  Animation a = changing_motion(100);
  EncodeOptions o;
  o.target_kg = 0.1;
  EncodeReport automatic;
  encode(a, o, &automatic);
  EXPECT_LE(automatic.kg_error, 0.1);
  size_t best = SIZE_MAX;
  for (uint32_t frames : {a.frames, a.frames / 2, a.frames / 4}) {
    o.segment_frames = frames;
    EncodeReport r;
    encode(a, o, &r);
    EXPECT_EQ(r.segments.size(), a.frames / frames);
    best = std::min(best, r.total_bytes);
  }
  EXPECT_LE(double(automatic.total_bytes), 1.02 * double(best));
}

// With vertex clusters the planner's Gram only feeds its model, in float32: the plan must be the double one's, at
// budgets where it picks one PCA and where it cuts the motion change in two.
TEST(Segments, PlannerPlansTheSameFromASinglePrecisionGram) {
  // Each half its own eight random spatial modes: one PCA over both would pay for sixteen vectors over every frame.
  Animation a = procedural::make_sheet_animation({40, 30, 200});  // 3F = 600 <= V = 1200: the window's row Gram
  std::mt19937 random(5);
  std::normal_distribution<float> normal;
  for (uint32_t half = 0; half < 2; ++half)
    for (int k = 0; k < 8; ++k) {
      std::vector<float> mode(size_t(a.vertices) * 3);
      for (float& m : mode) m = 0.02f * normal(random);
      for (uint32_t f = half * 100; f < half * 100 + 100; ++f)
        for (uint32_t v = 0; v < a.vertices; ++v)
          for (int c = 0; c < 3; ++c)
            a.vertex(f, v)[c] += mode[size_t(v) * 3 + c] * float(std::cos(0.3 * (k + 1) * f + k));
    }
  const Window window{{0, a.frames}, {}};
  const double energy = trajectory_gram(TrajectoryView(a.positions.data(), a.frames, a.vertices), 1).matrix.trace();
  std::set<size_t> segment_counts;
  for (double share : {1e-1, 1e-3, 1e-6}) {  // one PCA, two halves, one PCA
    const std::vector<PlannedSegment> exact =
        plan_segments(a.positions.data(), window, a.vertices, share * energy, 0, 2);
    const std::vector<PlannedSegment> single = plan_segments(a.positions.data(), window, a.vertices, share * energy, 0,
                                                             2, ClipSharing::kAuto, GramPrecision::kSingle);
    ASSERT_EQ(single.size(), exact.size()) << share;
    segment_counts.insert(exact.size());
    for (size_t s = 0; s < exact.size(); ++s) {
      EXPECT_EQ(single[s].run.first_frame, exact[s].run.first_frame);
      EXPECT_EQ(single[s].run.frames, exact[s].run.frames);
      EXPECT_NEAR(single[s].error_share, exact[s].error_share, 1e-4) << share;
    }
  }
  EXPECT_GT(segment_counts.size(), 1u) << "the budgets should make different plans";
}

TEST(Segments, AutomaticChoiceKeepsOnePcaOverAUniformClip) {
  Animation a = procedural::make_sheet_animation({24, 20, 200});
  EncodeReport r;
  encode(a, EncodeOptions(), &r);
  EXPECT_EQ(r.segments.size(), 1u);
}

}  // namespace
}  // namespace cobra

namespace cobra {
namespace {

TEST(Progress, ReportsAShareThatOnlyGrowsToOne) {
  Animation a = procedural::make_sheet_animation({20, 15, 120});
  EncodeOptions o;
  o.segment_frames = 40;
  std::vector<double> seen;
  std::vector<std::string> stages;
  o.progress = [&](double done, const char* stage) {
    seen.push_back(done);
    stages.push_back(stage);
  };
  const std::vector<uint8_t> with = encode(a, o);
  ASSERT_GT(seen.size(), 10u);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_EQ(stages.front(), "scanning");
  EXPECT_EQ(stages.back(), "encoding");
  o.progress = nullptr;
  EXPECT_EQ(encode(a, o), with) << "watching changes nothing";
}

}  // namespace
}  // namespace cobra
