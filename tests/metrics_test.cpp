// Error measures against values computed by hand on tiny animations.
#include <gtest/gtest.h>

#include <cmath>

#include "cobra/cobra.hpp"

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
  // Stretch one leg of a right triangle to twice its length: relative edge changes 1, 0 and sqrt(5/2) - 1; each
  // vertex sees two edges, the standard deviation of two values is half their distance, and the mean is 1/3.
  Animation a = make(1, 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  Animation b = make(1, 3, {0, 0, 0, 2, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  Sted s = sted(a, b);
  EXPECT_NEAR(s.spatial, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(s.temporal, 0.0);
  EXPECT_NEAR(s.combined, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(sted(a, a).spatial, 0.0);
}

TEST(Metrics, StedTemporalByHand) {
  // Vertex 0 moves 1 then 1 (decoded: 1 then 2); vertex 1 rests 10 away (so positions are divided by 10).
  Animation a = make(3, 2, {0, 0, 0, 0, 10, 0, 1, 0, 0, 0, 10, 0, 2, 0, 0, 0, 10, 0});
  Animation b = make(3, 2, {0, 0, 0, 0, 10, 0, 1, 0, 0, 0, 10, 0, 3, 0, 0, 0, 10, 0});
  const double dt = 0.0003;
  const double l = std::sqrt(0.01 + dt * dt), l2 = std::sqrt(0.04 + dt * dt);
  const double change = (l2 - l) / l;  // the window covers both steps; their mean length is l
  const double expected = (change / 2 * 2 + 0 + 0) / 4;  // std of {0, change} at both steps of vertex 0; vertex 1 still
  Sted s = sted(a, b);
  EXPECT_NEAR(s.temporal, expected, 1e-12);
  EXPECT_EQ(s.spatial, 0.0) << "no triangles, no spatial part";
  EXPECT_NEAR(s.combined, 0.3048 * dt * expected, 1e-15);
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
