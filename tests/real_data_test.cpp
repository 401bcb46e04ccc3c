// Integration: every animation in COBRA_DATA round-trips through cobra_enc and cobra_dec, with every vertex in input
// order, every triangle with its orientation, and the KG error the encoder's --stats claimed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> data_set_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(data_directory(), ec)) {
    std::string name = entry.path().filename().string();
    if (fs::exists(entry.path() / (name + ".pc2"))) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) names.push_back("(no data)");
  return names;
}

int run(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class RealAnimation : public ::testing::TestWithParam<std::string> {};

TEST_P(RealAnimation, RoundTripsThroughTheTools) {
  const std::string name = GetParam();
  const fs::path dir = data_directory() / name;
  if (!fs::exists(dir / (name + ".pc2")))
    GTEST_SKIP() << "no animations in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  TempDir tmp;
  const std::string source = (dir / name).string();
  ASSERT_EQ(run(std::string(COBRA_ENC_PATH) + " -q '" + source + ".pc2' --mesh '" + source + ".obj' -o '" +
                (tmp / "a.cobra") + "' --stats '" + (tmp / "a.json") + "'"),
            0);
  ASSERT_EQ(run(std::string(COBRA_DEC_PATH) + " -q '" + (tmp / "a.cobra") + "' -o '" + (tmp / "a.pc2") +
                "' --mesh '" + (tmp / "a.obj") + "'"),
            0);
  nlohmann::json stats = nlohmann::json::parse(std::ifstream(tmp / "a.json"));
  Animation original = read_animation(source + ".pc2", source + ".obj");
  Animation decoded = read_animation(tmp / "a.pc2", tmp / "a.obj");
  ASSERT_EQ(decoded.frames, original.frames);
  ASSERT_EQ(decoded.vertices, original.vertices);
  EXPECT_EQ(canonical_triangles(decoded.triangles), canonical_triangles(original.triangles));
  const double kg = kg_error(original, decoded);
  EXPECT_NEAR(kg, stats["kg_error"].get<double>(), 1e-12 * kg) << "decoder differs from the encoder's reconstruction";
  EXPECT_LE(kg, stats["target_kg"].get<double>());
  EXPECT_NEAR(max_vertex_error(original, decoded), stats["max_error"].get<double>(), 1e-9);
  EXPECT_EQ(stats["total_bytes"].get<size_t>(), fs::file_size(tmp / "a.cobra"));
}

std::string data_set_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealAnimation, ::testing::ValuesIn(data_set_names()), data_set_test_name);

// A clip whose motion changes: the fox walking (played back and forth) for 200 frames, then surveying for 200, on
// one mesh. One PCA pays for both motions' bases over all 400 frames; the automatic choice must find the two
// segments and beat it clearly.
TEST(RealData, AutomaticSegmentsBeatOnePcaWhereTheMotionChanges) {
  const fs::path walk = data_directory() / "fox_walk" / "fox_walk", survey = data_directory() / "fox_survey" / "fox_survey";
  if (!fs::exists(walk.string() + ".pc2") || !fs::exists(survey.string() + ".pc2"))
    GTEST_SKIP() << "fox_walk / fox_survey not in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  const Animation clip = procedural::concatenated(
      procedural::played_back_and_forth(read_animation(walk.string() + ".pc2", walk.string() + ".obj"), 200),
      procedural::played_back_and_forth(read_animation(survey.string() + ".pc2", survey.string() + ".obj"), 200));
  EncodeOptions o;
  o.target_kg = 0.1;
  EncodeReport automatic, one;
  encode(clip, o, &automatic);
  o.segment_frames = clip.frames;
  encode(clip, o, &one);
  ASSERT_EQ(one.segments.size(), 1u);
  EXPECT_GE(automatic.segments.size(), 2u);
  EXPECT_LE(automatic.kg_error, 0.1);
  EXPECT_LT(double(automatic.total_bytes), 0.9 * double(one.total_bytes))
      << automatic.bpfv << " bpfv against one PCA's " << one.bpfv;
}

// Rounding the coefficients by rate (the default) against the nearest integers, at the same KG target: horse_gallop
// under one PCA measured 10% smaller (docs/results/rounding_by_rate.md).
TEST(RealData, RoundingByRateCostsLessAtTheSameTarget) {
  const fs::path horse = data_directory() / "horse_gallop" / "horse_gallop";
  if (!fs::exists(horse.string() + ".pc2"))
    GTEST_SKIP() << "horse_gallop not in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  const Animation a = read_animation(horse.string() + ".pc2", horse.string() + ".obj");
  size_t bytes[2] = {0, 0};
  for (CoefficientRounding rounding : {CoefficientRounding::kNearest, CoefficientRounding::kRateDistortion}) {
    EncodeOptions o;
    o.target_kg = 0.3;
    o.clusters = 1;
    o.coefficient_rounding = rounding;
    const std::vector<uint8_t> stream = encode(a, o);
    EXPECT_LE(kg_error(a, decode(stream)), 0.3);
    bytes[rounding == CoefficientRounding::kRateDistortion] = stream.size();
  }
  EXPECT_LT(double(bytes[1]), 0.95 * double(bytes[0])) << bytes[1] << " B against the nearest's " << bytes[0];
}

// Rate control weighs most N_B on one trial near the target and searches only the best to it: at most two trials per
// N_B tried, the final exact measurement included (searching each N_B to the target took 19 trials for 7), the target
// still met closely.
TEST(RealData, RateControlWeighsMostBasesOnOneTrial) {
  const fs::path chicken = data_directory() / "chickenCrossing" / "chickenCrossing";
  if (!fs::exists(chicken.string() + ".pc2"))
    GTEST_SKIP() << "chickenCrossing not in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  const Animation a = read_animation(chicken.string() + ".pc2", chicken.string() + ".obj");
  EncodeOptions o;
  o.target_kg = 0.3;
  EncodeReport r;
  const Animation back = decode(encode(a, o, &r));
  EXPECT_GE(r.bases_estimated, r.bases_tried / 2) << r.bases_estimated << " of " << r.bases_tried << " N_B";
  EXPECT_LE(r.trial_encodes, 2 * r.bases_tried) << r.trial_encodes << " trials for " << r.bases_tried << " N_B";
  EXPECT_LE(kg_error(a, back), 0.3);
  EXPECT_GE(kg_error(a, back), 0.97 * 0.3);
}

// cesiumman's seams: 935 of its 3,273 vertices are copies, and its mesh falls into 311 islands. The twin map over the
// mesh and the walk and predictions across the welded seams took it from 0.787 to 0.644 bpfv at KG 0.3 (format 4 to
// 5, the traversal order included); issue 14's goal for short clips is 1.5x under the 1.123 it started from, 0.749.
TEST(RealData, SeamHeavyCharacterMeetsTheShortClipGoal) {
  const fs::path cesiumman = data_directory() / "cesiumman" / "cesiumman";
  if (!fs::exists(cesiumman.string() + ".pc2"))
    GTEST_SKIP() << "cesiumman not in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  const Animation a = read_animation(cesiumman.string() + ".pc2", cesiumman.string() + ".obj");
  EncodeOptions o;
  o.target_kg = 0.3;
  const std::vector<uint8_t> stream = encode(a, o);
  EXPECT_LE(kg_error(a, decode(stream)), 0.3);
  const double bpfv = 8.0 * double(stream.size()) / (double(a.frames) * a.vertices);
  EXPECT_LT(bpfv, 1.123 / 1.5) << bpfv << " bpfv";
}

// Issue 14's goal for clips under 60 frames, 1.5x under 053fdf3's 1.488 bpfv at KG 0.3, met by clustered PCA:
// horse_gallop's legs, body and head each get a PCA of their own (one PCA: 1.040 bpfv).
TEST(RealData, ClusteredHorseMeetsTheShortClipGoal) {
  const fs::path horse = data_directory() / "horse_gallop" / "horse_gallop";
  if (!fs::exists(horse.string() + ".pc2"))
    GTEST_SKIP() << "horse_gallop not in " << data_directory() << ": set COBRA_DATA to the shared data folder";
  const Animation a = read_animation(horse.string() + ".pc2", horse.string() + ".obj");
  EncodeOptions o;
  o.target_kg = 0.3;
  EncodeReport report;
  const std::vector<uint8_t> stream = encode(a, o, &report);
  EXPECT_GT(report.clusters, 1u);
  EXPECT_LE(kg_error(a, decode(stream)), 0.3);
  const double bpfv = 8.0 * double(stream.size()) / (double(a.frames) * a.vertices);
  EXPECT_LT(bpfv, 1.488 / 1.5) << bpfv << " bpfv";
}

}  // namespace
}  // namespace cobra
