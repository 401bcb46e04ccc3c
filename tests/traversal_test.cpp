#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include "cobra/error.hpp"

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/coefficient_twins.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "coders/coefficients/plan_across_seams.hpp"
#include "coders/coefficients/traversal_plan.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

Connectivity connectivity_of(const Animation& a) {
  ByteWriter out;
  return encode_connectivity(a.vertices, a.triangles, out);
}

// One frame of two sheets of columns x rows vertices in a shuffled input order: what the coefficient coder's tests
// fill with values of their own.
Animation shuffled_sheets(uint32_t columns, uint32_t rows) {
  procedural::SheetOptions o;
  o.columns = columns, o.rows = rows, o.frames = 1, o.components = 2, o.shuffle_vertices = true;
  return procedural::make_sheet_animation(o);
}

void expect_valid_plan(const TraversalPlan& plan, uint32_t vertices) {
  std::vector<uint32_t> sorted = plan.order;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted.size(), vertices);
  for (uint32_t v = 0; v < vertices; ++v) ASSERT_EQ(sorted[v], v) << "every vertex exactly once";
  std::vector<int> position(vertices);
  for (size_t s = 0; s < plan.order.size(); ++s) position[plan.order[s]] = int(s);
  for (size_t s = 0; s < plan.order.size(); ++s)
    for (uint32_t i = plan.ref_begin[s]; i < plan.ref_begin[s + 1]; ++i)
      ASSERT_LT(position[plan.refs[i]], int(s)) << "a prediction may only use vertices coded before";
}

class TraversalOnMessyMeshes : public ::testing::TestWithParam<procedural::SheetOptions> {};

TEST_P(TraversalOnMessyMeshes, CoversEveryVertexOnceAndIsDeterministic) {
  Animation a = procedural::make_sheet_animation(GetParam());
  Connectivity c = connectivity_of(a);
  TraversalPlan plan = plan_traversal(c);
  expect_valid_plan(plan, a.vertices);
  TraversalPlan again = plan_traversal(c);
  EXPECT_EQ(plan.order, again.order);
  EXPECT_EQ(plan.refs, again.refs);
  EXPECT_EQ(plan.kind, again.kind);
}

std::vector<procedural::SheetOptions> messy_meshes() {
  std::vector<procedural::SheetOptions> list(5);
  list[1].components = 4;
  list[2].unreferenced = 9;
  list[3].components = 2, list[3].bow_tie = true;
  list[4].shuffle_vertices = true, list[4].degenerate = 3, list[4].components = 3;
  return list;
}

std::string mesh_name(const ::testing::TestParamInfo<procedural::SheetOptions>& info) {
  static const char* const kNames[] = {"Plain", "Components", "Unreferenced", "BowTie", "Shuffled"};
  return kNames[info.index];
}

INSTANTIATE_TEST_SUITE_P(Meshes, TraversalOnMessyMeshes, ::testing::ValuesIn(messy_meshes()), mesh_name);

TEST(Traversal, InteriorVerticesUseParallelograms) {
  Animation a = procedural::make_sheet_animation({20, 20, 2});
  TraversalPlan plan = plan_traversal(connectivity_of(a));
  size_t parallelograms = std::count(plan.kind.begin(), plan.kind.end(), PredictionKind::kParallelogram);
  EXPECT_GT(parallelograms, plan.order.size() * 8 / 10);
}

// Most constrained first: on a grid whose cells are split along random diagonals (valences 4 to 8), a vertex is coded
// when it completes coded triangles, so most steps average two parallelograms or more: 756 of these 900, where a
// breadth-first walk, reaching many vertices from one coded triangle, made 619.
TEST(Traversal, MostConstrainedVerticesComeFirst) {
  const uint32_t n = 30;
  std::vector<Triangle> triangles;
  std::mt19937 rng(3);
  for (uint32_t r = 0; r + 1 < n; ++r)
    for (uint32_t c = 0; c + 1 < n; ++c) {
      const uint32_t a = r * n + c, b = a + 1, d = a + n, e = d + 1;
      if (rng() & 1) {
        triangles.push_back({a, b, e});
        triangles.push_back({a, e, d});
      } else {
        triangles.push_back({a, b, d});
        triangles.push_back({b, e, d});
      }
    }
  ByteWriter out;
  const TraversalPlan plan = plan_traversal(encode_connectivity(n * n, triangles, out));
  size_t two_or_more = 0;
  for (size_t s = 0; s < plan.order.size(); ++s)
    two_or_more += plan.kind[s] == PredictionKind::kParallelogram && plan.ref_begin[s + 1] - plan.ref_begin[s] >= 6;
  EXPECT_GT(two_or_more, plan.order.size() * 8 / 10) << two_or_more << " of " << plan.order.size();
}

TEST(Traversal, RoundedMeanIsExactAndRoundsHalfUp) {
  EXPECT_EQ(rounded_mean(7, 2), 4);
  EXPECT_EQ(rounded_mean(-7, 2), -3);
  EXPECT_EQ(rounded_mean(-8, 3), -3);
  EXPECT_EQ(rounded_mean(8, 3), 3);
  EXPECT_EQ(rounded_mean(0, 5), 0);
}

TEST(CoefficientCoder, IntegerRoundTripOnAMessyMesh) {
  procedural::SheetOptions o;
  o.components = 3, o.unreferenced = 4, o.bow_tie = true, o.shuffle_vertices = true;
  Animation a = procedural::make_sheet_animation(o);
  TraversalPlan plan = plan_traversal(connectivity_of(a));
  const uint32_t bases = 5;
  std::vector<int32_t> q(size_t(a.vertices) * bases);
  for (uint32_t v = 0; v < a.vertices; ++v)
    for (uint32_t i = 0; i < bases; ++i)
      q[size_t(i) * a.vertices + v] = int32_t(1000 * a.vertex(0, v)[i % 3]) / int32_t(i + 1);
  ByteWriter out;
  encode_coefficients(plan, q, bases, out);
  std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "COEF");
  EXPECT_EQ(decode_coefficients(in, plan, bases, a.vertices), q);
  EXPECT_TRUE(in.at_end());
}

// The weights are solved at every index below 16, then at every 2nd, 4th, ... one per octave: FORMAT.md's schedule.
TEST(CoefficientCoder, FitWeightsAreSolvedOnTheDocumentedSchedule) {
  std::vector<uint32_t> refits;
  for (uint32_t i = 1; i < 70; ++i)
    if (refits_at(i)) refits.push_back(i);
  const std::vector<uint32_t> expected = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 16, 18,
                                          20, 22, 24, 26, 28, 30, 32, 36, 40, 44, 48, 52, 56, 60, 64};
  EXPECT_EQ(refits, expected);
  uint32_t solves = 0;
  for (uint32_t i = 1; i < 232; ++i) solves += refits_at(i);
  EXPECT_EQ(solves, 46u);  // of pjump's 231 fitted indices at KG 0.1
}

// Residual signs that agree with their neighbours' (a region the prediction undershoots) cost less than the same
// magnitudes with random signs: the sign is coded in a context of the neighbours' signs, not as a raw bit.
TEST(CoefficientCoder, CoherentResidualSignsCostLess) {
  Animation a = procedural::make_sheet_animation({40, 40, 1});
  const TraversalPlan plan = plan_traversal(connectivity_of(a));
  const std::vector<uint32_t> no_twins(a.vertices, kNoTwin);
  float middle = 0;
  for (uint32_t v = 0; v < a.vertices; ++v) middle += a.vertex(0, v)[0] / float(a.vertices);
  auto lane_bytes = [&](bool coherent) {
    std::mt19937 rng(7);
    std::vector<int32_t> residuals(a.vertices);
    for (size_t s = 0; s < residuals.size(); ++s) {
      const bool negative = coherent ? a.vertex(0, plan.order[s])[0] < middle : (rng() & 1) != 0;
      residuals[s] = int32_t(1 + rng() % 3) * (negative ? -1 : 1);
    }
    RangeEncoder coder;
    CoefficientLane<RangeEncoder> lane(coder, plan);
    lane.code_residuals(residuals.data(), no_twins.data());
    return coder.finish().size();
  };
  EXPECT_LT(double(lane_bytes(true)), 0.85 * double(lane_bytes(false)));
}

// Enough indices and vertices for several lanes and many fit blocks: the lanes and the blocks' wavefront decoded on
// 1, 2 or 3 threads give the same integers, and a damaged lane is refused (not hung on) on any of them.
TEST(CoefficientCoder, LanesAndWavefrontAgreeOnAnyThreadCount) {
  Animation a = shuffled_sheets(130, 100);
  TraversalPlan plan = plan_traversal(connectivity_of(a));
  const uint32_t bases = 24;
  ASSERT_GE(coefficient_lanes(bases, a.vertices), 3u);
  std::vector<int32_t> q(size_t(a.vertices) * bases);
  for (uint32_t v = 0; v < a.vertices; ++v)
    for (uint32_t i = 0; i < bases; ++i) {
      const float* p = a.vertex(0, v);
      q[size_t(i) * a.vertices + v] = int32_t(std::lround(300 * std::sin(p[0] * (i + 1) + p[1] * i))) + int32_t(v % 3);
    }
  ByteWriter out;
  encode_coefficients(plan, q, bases, out);
  std::vector<uint8_t> bytes = out.take();
  for (int threads : {1, 2, 3}) {
    ByteReader in(bytes.data(), bytes.size(), "COEF");
    EXPECT_EQ(decode_coefficients(in, plan, bases, a.vertices, threads), q) << threads << " threads";
  }
  std::vector<uint8_t> damaged = bytes;
  for (size_t at = bytes.size() / 5; at < bytes.size(); at += bytes.size() / 5) damaged[at] ^= 0x5a;
  for (int threads : {1, 2, 3}) {
    ByteReader in(damaged.data(), damaged.size(), "COEF");
    try {
      EXPECT_NE(decode_coefficients(in, plan, bases, a.vertices, threads), q) << threads << " threads";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kCorrupt) << e.what();
    }
  }
}

// Rounding by rate: what the encoder says it coded is what decodes, on any thread count; no value moves more than
// one step from its nearest; and the stream is smaller than the nearest integers' for an added error far under the
// bits it saves at the model's lambda.
TEST(CoefficientCoder, RoundingByRateDecodesAsCodedAndCostsLess) {
  Animation a = shuffled_sheets(60, 50);
  TraversalPlan plan = plan_traversal(connectivity_of(a));
  const uint32_t bases = 12;
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.6);
  std::vector<int32_t> nearest(size_t(a.vertices) * bases), fractions(nearest.size());
  std::vector<double> unrounded(nearest.size());
  for (uint32_t v = 0; v < a.vertices; ++v)
    for (uint32_t i = 0; i < bases; ++i) {
      const float* p = a.vertex(0, v);
      const size_t at = size_t(i) * a.vertices + v;
      unrounded[at] = 40.0 * std::sin(p[0] * (i + 1) + p[1] * i) / (i + 1) + noise(random);
      nearest[at] = int32_t(std::lround(unrounded[at]));
      fractions[at] = int32_t(std::lround((unrounded[at] - nearest[at]) * (1 << kFractionBits)));
    }
  auto squared_error = [&](const std::vector<int32_t>& q) {
    double sum = 0;
    for (size_t k = 0; k < q.size(); ++k) sum += (unrounded[k] - q[k]) * (unrounded[k] - q[k]);
    return sum;
  };
  std::vector<int32_t> plain = nearest;
  ByteWriter plain_out;
  encode_coefficients(plan, plain, bases, plain_out);
  EXPECT_EQ(plain, nearest) << "without fractions the nearest integers are coded";

  std::vector<std::vector<uint8_t>> streams;
  std::vector<int32_t> rounded;
  for (int threads : {1, 2}) {
    rounded = nearest;
    ByteWriter out;
    encode_coefficients(plan, rounded, bases, out, threads, {&fractions, kRateDistortionRounding});
    streams.push_back(out.take());
    ByteReader in(streams.back().data(), streams.back().size(), "COEF");
    EXPECT_EQ(decode_coefficients(in, plan, bases, a.vertices, threads), rounded) << threads << " threads";
  }
  EXPECT_EQ(streams[0], streams[1]) << "the bytes do not depend on the thread count";
  size_t moved = 0;
  for (size_t k = 0; k < nearest.size(); ++k) {
    ASSERT_LE(std::abs(rounded[k] - nearest[k]), 1);
    moved += rounded[k] != nearest[k];
  }
  const double plain_bits = 8.0 * double(plain_out.size()), rounded_bits = 8.0 * double(streams[0].size());
  EXPECT_GT(moved, nearest.size() / 20);
  EXPECT_LT(rounded_bits, 0.9 * plain_bits);
  const double added_error = squared_error(rounded) - squared_error(nearest);
  EXPECT_GT(added_error, 0.0);
  EXPECT_LT(added_error, kRateDistortionRounding.lambda * (plain_bits - rounded_bits));
}

// Columns equal to an earlier vertex's (seam copies) are sent as twins: they come back exactly, on any thread count,
// whichever of the two the traversal reaches first, and cost far less than columns of their own.
TEST(CoefficientCoder, TwinColumnsAreCopiedNotCoded) {
  Animation a = shuffled_sheets(40, 30);
  TraversalPlan plan = plan_traversal(connectivity_of(a));
  const uint32_t bases = 12, v_count = a.vertices;
  std::vector<int32_t> distinct(size_t(v_count) * bases);  // smooth over the sheet
  for (uint32_t v = 0; v < v_count; ++v)
    for (uint32_t i = 0; i < bases; ++i) {
      const float* p = a.vertex(0, v);
      distinct[size_t(i) * v_count + v] = int32_t(std::lround(200 * std::sin(p[0] * (i + 1) + p[1] * i))) + int32_t(v % 5);
    }
  // Every third vertex copies the column of a vertex 7 before it; `near` is the same but for one unit in one index
  // of each copy, so that nothing there is a twin.
  std::vector<int32_t> twinned = distinct;
  size_t copies = 0;
  for (uint32_t v = 7; v < v_count; v += 3) {
    for (uint32_t i = 0; i < bases; ++i) twinned[size_t(i) * v_count + v] = twinned[size_t(i) * v_count + v - 7];
    ++copies;
  }
  std::vector<int32_t> near = twinned;
  for (uint32_t v = 7; v < v_count; v += 3) near[size_t(v % bases) * v_count + v] += 1;
  const std::vector<uint32_t> twin_of = find_twins(twinned, bases, v_count);
  EXPECT_EQ(size_t(std::count_if(twin_of.begin(), twin_of.end(), [](uint32_t u) { return u != kNoTwin; })), copies);
  auto coded = [&](std::vector<int32_t> q) {
    ByteWriter out;
    encode_coefficients(plan, q, bases, out);
    return out.take();
  };
  const std::vector<uint8_t> twinned_bytes = coded(twinned), near_bytes = coded(near);
  for (int threads : {1, 2}) {
    ByteReader in(twinned_bytes.data(), twinned_bytes.size(), "COEF");
    EXPECT_EQ(decode_coefficients(in, plan, bases, v_count, threads), twinned) << threads << " threads";
    EXPECT_TRUE(in.at_end());
  }
  EXPECT_LT(double(twinned_bytes.size()), 0.8 * double(near_bytes.size()));
}

// A grid of columns x rows vertices cut along `cuts` columns into strips, as exporters cut UV seams: the cells right
// of a cut use copies of the cut column's vertices. Vertex numbers are shuffled, so only the mesh says where copies
// are. twin_of gives each copy's original (the smaller number of the two).
struct SeamedGrid {
  uint32_t vertices = 0;
  std::vector<Triangle> triangles;
  std::vector<uint32_t> twin_of;
  std::vector<uint32_t> row, column;  // of each vertex on the grid
};

SeamedGrid seamed_grid(uint32_t columns, uint32_t rows, const std::vector<uint32_t>& cuts, uint32_t seed) {
  std::vector<uint32_t> id(size_t(columns) * rows), copy_id(size_t(columns) * rows, kNoTwin);
  uint32_t next = 0;
  for (uint32_t& x : id) x = next++;
  for (uint32_t c : cuts)
    for (uint32_t r = 0; r < rows; ++r) copy_id[size_t(r) * columns + c] = next++;
  std::vector<uint32_t> shuffled(next);
  for (uint32_t v = 0; v < next; ++v) shuffled[v] = v;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(seed));
  SeamedGrid g;
  g.vertices = next;
  g.twin_of.assign(next, kNoTwin);
  g.row.resize(next);
  g.column.resize(next);
  for (size_t k = 0; k < id.size(); ++k) {
    for (uint32_t x : {id[k], copy_id[k]}) {
      if (x == kNoTwin) continue;
      g.row[shuffled[x]] = uint32_t(k / columns);
      g.column[shuffled[x]] = uint32_t(k % columns);
    }
    if (copy_id[k] == kNoTwin) continue;
    const uint32_t a = shuffled[id[k]], b = shuffled[copy_id[k]];
    g.twin_of[std::max(a, b)] = std::min(a, b);
  }
  for (uint32_t r = 0; r + 1 < rows; ++r)
    for (uint32_t c = 0; c + 1 < columns; ++c) {
      // The cell's left corners are the copies when a cut runs along its left side.
      auto corner = [&](uint32_t rr, uint32_t cc, bool left) {
        const size_t k = size_t(rr) * columns + cc;
        return shuffled[left && copy_id[k] != kNoTwin ? copy_id[k] : id[k]];
      };
      const uint32_t a = corner(r, c, true), b = corner(r, c + 1, false), d = corner(r + 1, c, true),
                     e = corner(r + 1, c + 1, false);
      g.triangles.push_back({a, b, e});
      g.triangles.push_back({a, e, d});
    }
  return g;
}

// Seam copies are found through the mesh: after the first of each seam, a copy's original is a neighbour of its
// neighbours' twins, so each costs a couple of bits where a number in the shuffled order would cost log2 V.
TEST(CoefficientTwins, SeamCopiesAreFoundAcrossTheSeam) {
  const SeamedGrid g = seamed_grid(60, 40, {12, 30, 47}, 5);
  const size_t twins =
      size_t(std::count_if(g.twin_of.begin(), g.twin_of.end(), [](uint32_t u) { return u != kNoTwin; }));
  ASSERT_EQ(twins, 3u * 40);
  ByteWriter out;
  encode_twins(g.twin_of, g.triangles, out);
  const std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "twins");
  EXPECT_EQ(decode_twins(in, g.triangles, g.vertices), g.twin_of);
  EXPECT_TRUE(in.at_end());
  // The decisions cost at most their zero-order entropy (the contexts do better), and the sources about 3 bits each.
  // Format 4 coded each source as a number from the previous one, log2 V = 11 bits: 274 bytes in all here, not 101.
  const double p = double(twins) / g.vertices;
  const double decision_bits = -double(g.vertices) * (p * std::log2(p) + (1 - p) * std::log2(1 - p));
  EXPECT_LT(8.0 * double(bytes.size()), decision_bits + 3.0 * double(twins)) << bytes.size() << " bytes";
}

TraversalPlan plan_of(const SeamedGrid& g) {
  ByteWriter out;
  return plan_traversal(encode_connectivity(g.vertices, g.triangles, out));
}

// Of the steps a plan predicts (not the copies): how many have parallelograms, how many predict from the previous
// seed (nothing coded around them), and the sum of |value - prediction| for values smooth over the grid.
struct PlanQuality {
  size_t parallelograms = 0, seeds = 0;
  double error = 0;
};

PlanQuality plan_quality(const TraversalPlan& plan, const SeamedGrid& g) {
  std::vector<int32_t> value(g.vertices);
  for (uint32_t v = 0; v < g.vertices; ++v)
    value[v] = int32_t(std::lround(1000 * std::sin(0.05 * g.column[v] + 0.04 * g.row[v])));
  const std::vector<uint32_t> copy_from = twin_copy_steps(plan, g.twin_of);
  PlanQuality q;
  for (size_t s = 0; s < plan.order.size(); ++s) {
    if (copy_from[s] != kNoTwin) continue;
    q.parallelograms += plan.kind[s] == PredictionKind::kParallelogram;
    q.seeds += plan.kind[s] == PredictionKind::kPrevious;
    q.error += std::abs(double(value[plan.order[s]] - predict_step(plan, s, value.data(), 1)));
  }
  return q;
}

// Welded, the strips of a grid cut along every column (islands as small as cesiumman's: 311 on 3,273 vertices) are
// walked and predicted as one sheet: a valid plan (every vertex once, references only to earlier steps) whose twin
// groups are coded together, a single seed where each strip had its own, more parallelograms and smaller errors.
TEST(PlanAcrossSeams, WalksAndPredictsAcrossTheCuts) {
  std::vector<uint32_t> cuts;
  for (uint32_t c = 1; c < 59; ++c) cuts.push_back(c);
  const SeamedGrid g = seamed_grid(60, 40, cuts, 5);
  const TraversalPlan plan = plan_of(g);
  const TraversalPlan welded = plan_across_seams(plan, g.twin_of);
  expect_valid_plan(welded, g.vertices);
  std::vector<int64_t> position(g.vertices);
  for (size_t s = 0; s < welded.order.size(); ++s) position[welded.order[s]] = int64_t(s);
  for (uint32_t v = 0; v < g.vertices; ++v) {
    if (g.twin_of[v] == kNoTwin) continue;
    EXPECT_EQ(std::abs(position[v] - position[g.twin_of[v]]), 1) << "a copy beside its source";
  }
  const PlanQuality before = plan_quality(plan, g), after = plan_quality(welded, g);
  EXPECT_EQ(before.seeds, cuts.size() + 1);
  EXPECT_EQ(after.seeds, 1u);
  EXPECT_GT(after.parallelograms, before.parallelograms);
  EXPECT_LT(after.error, 0.9 * before.error) << before.error << " -> " << after.error;
}

TEST(CoefficientTwins, AllZeroColumnsAreNoTwinsAndSourcesMustComeFirst) {
  // Vertex 2 equals 0, vertex 3 equals 1 but is all zeros.
  const std::vector<int32_t> q = {5, 0, 5, 0, /* index 1 */ -2, 0, -2, 0};
  const std::vector<uint32_t> twin_of = find_twins(q, 2, 4);
  EXPECT_EQ(twin_of, (std::vector<uint32_t>{kNoTwin, kNoTwin, 0, kNoTwin}));
  const std::vector<Triangle> mesh = {{0, 1, 2}, {1, 3, 2}};
  ByteWriter out;
  encode_twins(twin_of, mesh, out);
  std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "twins");
  EXPECT_EQ(decode_twins(in, mesh, 4), twin_of);
  // The same map read as one of no vertices: a count above the vertices is refused.
  ByteReader short_in(bytes.data(), bytes.size(), "twins");
  EXPECT_THROW(decode_twins(short_in, {}, 0), Error);
  // A twin's source must be an earlier vertex that is no twin.
  ByteWriter refused;
  EXPECT_THROW(encode_twins({kNoTwin, 0, 1, kNoTwin}, mesh, refused), Error);
  // Garbage maps never name a source at or after their vertex, nor one that is a twin.
  const std::vector<Triangle> six = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4}};
  std::mt19937 rng(9);
  for (int trial = 0; trial < 300; ++trial) {
    ByteWriter framed;
    framed.put_varint(1 + rng() % 4);
    std::vector<uint8_t> blob(1 + rng() % 12);
    for (uint8_t& x : blob) x = uint8_t(rng());
    framed.put_blob(blob);
    std::vector<uint8_t> b = framed.take();
    ByteReader garbage(b.data(), b.size(), "twins");
    try {
      const std::vector<uint32_t> map = decode_twins(garbage, six, 6);
      for (uint32_t v = 0; v < 6; ++v) EXPECT_TRUE(map[v] == kNoTwin || (map[v] < v && map[map[v]] == kNoTwin));
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kCorrupt);
    }
  }
}

}  // namespace
}  // namespace cobra
