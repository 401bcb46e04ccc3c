// Error measures against values computed by hand on tiny animations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cobra/cobra.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

Animation make(uint32_t frames, uint32_t vertices, std::vector<float> positions, std::vector<Triangle> triangles = {}) {
  Animation a;
  a.frames = frames;
  a.vertices = vertices;
  a.positions = std::move(positions);
  a.triangles = std::move(triangles);
  return a;
}

TEST(Metrics, KgMaxAndRmsByHand) {
  // Centroid (1,0,0): ||A - E(A)||^2 = 2; one vertex off by 1: ||A - B||^2 = 1.
  Animation a = make(1, 2, {0, 0, 0, 2, 0, 0});
  Animation b = make(1, 2, {0, 0, 0, 2, 1, 0});
  EXPECT_NEAR(kg_error(a, b), 100 * std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(max_vertex_error(a, b), 1.0);
  EXPECT_NEAR(rms_vertex_error(a, b), std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(centroid_spread(a), 2.0);
  EXPECT_NEAR(bounding_box_diagonal(b), std::sqrt(5.0), 1e-12);
  EXPECT_EQ(kg_error(a, a), 0.0);
}

TEST(Metrics, StedSpatialByHand) {
  // Stretch one leg of a right triangle to twice its length: relative edge changes (|e| - |e'|) / |e| of -1, 0 and
  // 1 - sqrt(5/2), weighted by the original lengths 1, 1, sqrt(2). Every vertex's neighbourhood (its edges and its
  // 1-ring's) is all three edges, so each has the same weighted standard deviation, and so has their mean.
  Animation a = make(1, 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  Animation b = make(1, 3, {0, 0, 0, 2, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  const double w[3] = {1, 1, std::sqrt(2.0)}, x[3] = {-1, 0, 1 - std::sqrt(2.5)};
  const double total = w[0] + w[1] + w[2], mean = (w[0] * x[0] + w[1] * x[1] + w[2] * x[2]) / total;
  double variance = 0;
  for (int i = 0; i < 3; ++i) variance += w[i] * (x[i] - mean) * (x[i] - mean);
  const double expected = std::sqrt(variance / total);
  Sted s = sted(a, b);
  EXPECT_NEAR(s.spatial, expected, 1e-12);
  EXPECT_EQ(s.temporal, 0.0);
  EXPECT_NEAR(s.combined, expected, 1e-12);
  EXPECT_EQ(sted(a, a).spatial, 0.0);
}

TEST(Metrics, StedTemporalByHand) {
  // Vertex 0 moves 1 then 1 (decoded: 1 then 2); vertex 1 rests 10 away (so positions are divided by 10).
  Animation a = make(3, 2, {0, 0, 0, 0, 10, 0, 1, 0, 0, 0, 10, 0, 2, 0, 0, 0, 10, 0});
  Animation b = make(3, 2, {0, 0, 0, 0, 10, 0, 1, 0, 0, 0, 10, 0, 3, 0, 0, 0, 10, 0});
  const double dt = 0.0003;
  const double l = std::sqrt(0.01 + dt * dt), l2 = std::sqrt(0.04 + dt * dt);
  // |l' - l| over the original's local mean speed (the window covers both steps: l), summed over the V (F - 1)
  // temporal edges and averaged; vertex 1 rests in both.
  const double expected = ((l2 - l) / l) / 4;
  Sted s = sted(a, b);
  EXPECT_NEAR(s.temporal, expected, 1e-12);
  EXPECT_EQ(s.spatial, 0.0) << "no triangles, no spatial part";
  EXPECT_NEAR(s.combined, 0.3048 * dt * expected, 1e-15);
}

// The definition as the authors' tool computes it (../shared/paper/NOTES.md), against the reference values of
// ../shared/checks/sted.
TEST(Metrics, StedMatchesTheReferenceTool) {
  const std::filesystem::path checks = data_directory() / ".." / "checks" / "sted";
  const std::filesystem::path original = data_directory() / "fox_walk" / "fox_walk";
  if (!std::filesystem::exists(checks / "expected.json") || !std::filesystem::exists(original.string() + ".pc2"))
    GTEST_SKIP() << checks << " or " << original << ".pc2 is missing: set COBRA_DATA";
  const Animation a = read_animation(original.string() + ".pc2", original.string() + ".obj");
  const Animation b = read_animation((checks / "fox_walk_distorted.pc2").string(), original.string() + ".obj");
  std::ifstream in(checks / "expected.json");
  const nlohmann::json expected = nlohmann::json::parse(in);
  const Sted s = sted(a, b);
  EXPECT_NEAR(s.combined, expected["STED"].get<double>(), 1e-6);
  EXPECT_NEAR(s.spatial, expected["STED_spatial"].get<double>(), 1e-6);
  EXPECT_NEAR(s.temporal, expected["STED_temporal"].get<double>(), 1e-6);
  EXPECT_NEAR(kg_error(a, b), expected["KG"].get<double>(), 1e-5);
  std::printf("STED %.7f (spatial %.7f, temporal %.7f); the reference: %.7f (%.7f, %.7f)\n", s.combined, s.spatial,
              s.temporal, expected["STED"].get<double>(), expected["STED_spatial"].get<double>(),
              expected["STED_temporal"].get<double>());
}

TEST(Metrics, ShapesMustMatch) {
  Animation a = make(1, 2, {0, 0, 0, 2, 0, 0});
  Animation b = make(1, 1, {0, 0, 0});
  EXPECT_THROW(kg_error(a, b), Error);
  EXPECT_THROW(sted(a, b), Error);
  EXPECT_THROW(rms_vertex_error(a, b), Error);
}

}  // namespace
}  // namespace cobra
