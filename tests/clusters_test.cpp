// Vertex clusters (clustered PCA, since stream format 6; per segment, in BASE): each cluster's model decodes to what the encoder measured, the
// public view evaluates to the same floats, the labels coder round-trips and refuses bad labels, and parts that move
// apart cost less apart.
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <set>

#include "cobra/cobra.hpp"
#include "coders/clusters/cluster_labels.hpp"
#include "coders/clusters/cluster_layout.hpp"
#include "coders/coefficients/traversal_plan.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

// Two sheets side by side with unrelated motions: the second plays the first's frames backwards, slowed down.
Animation two_parts(uint32_t frames) {
  const Animation sheet = procedural::make_sheet_animation({16, 12, frames});
  Animation a = sheet;
  const uint32_t V = sheet.vertices;
  a.vertices = 2 * V;
  for (const Triangle& t : sheet.triangles) a.triangles.push_back({t[0] + V, t[1] + V, t[2] + V});
  a.positions.resize(size_t(frames) * a.vertices * 3);
  for (uint32_t f = 0; f < frames; ++f) {
    std::copy_n(sheet.vertex(f, 0), size_t(V) * 3, a.vertex(f, 0));
    const uint32_t other = frames - 1 - f / 2;
    for (uint32_t v = 0; v < V; ++v) {
      const float* p = sheet.vertex(other, v);
      float* q = a.vertex(f, V + v);
      q[0] = p[0] + 2.5f, q[1] = p[2], q[2] = p[1];
    }
  }
  return a;
}

// The same animation with the two parts' vertices alternating (0 of the first, 0 of the second, 1 of the first, ...):
// each cluster's vertices are then spread over the whole vertex order, as on real meshes.
Animation interleaved(const Animation& a) {
  const uint32_t half = a.vertices / 2;
  auto to = [half](uint32_t v) { return v < half ? 2 * v : 2 * (v - half) + 1; };
  Animation b = a;
  for (Triangle& t : b.triangles)
    for (uint32_t& corner : t) corner = to(corner);
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v) std::copy_n(a.vertex(f, v), 3, b.vertex(f, to(v)));
  return b;
}

uint32_t clusters_made(const Animation& a, const EncodeOptions& o) {
  EncodeReport report;
  encode(a, o, &report);
  return report.clusters;
}

TEST(Clusters, EachClusterDecodesToWhatTheEncoderMeasured) {
  const Animation a = interleaved(two_parts(60));
  EncodeOptions o;
  o.clusters = 2;
  o.segment_frames = 30;  // two segments, each with both clusters
  EncodeReport report;
  const std::vector<uint8_t> stream = encode(a, o, &report);
  EXPECT_EQ(report.clusters, 2u);
  EXPECT_GT(report.section_bytes.at("clusters"), 0u);
  ASSERT_EQ(report.segments.size(), 2u);

  const Decoder d(stream);
  const Animation all = d.decode_all();
  EXPECT_EQ(kg_error(a, all), report.kg_error);
  EXPECT_EQ(max_vertex_error(a, all), report.max_error);
  // Opened on two threads, the clusters are decoded side by side: the same floats.
  EXPECT_EQ(Decoder(stream, DecodeLimits(), 2).decode_all().positions, all.positions);
  std::vector<float> frame(size_t(a.vertices) * 3);
  for (uint32_t f : {0u, 29u, 30u, 59u}) {
    d.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.vertex(f, 0))) << "frame " << f << " alone";
  }
  StreamingDecoder streaming(stream_in_memory(stream.data(), stream.size(), "clusters.cobra"));
  EXPECT_EQ(streaming.bases(), d.bases());
  for (uint32_t f : {0u, 45u}) {
    streaming.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.vertex(f, 0))) << "frame " << f << " streamed";
  }
  // The coarse preview: at most one basis vector of each cluster, yet every vertex placed by its cluster's model
  // (one left out would sit at the origin): far closer to the frame than the frame is to the origin.
  d.decode_frame(40, frame.data(), 1);
  double off = 0, size = 0;
  for (size_t k = 0; k < frame.size(); ++k) {
    off += std::pow(frame[k] - all.vertex(40, 0)[k], 2);
    size += std::pow(all.vertex(40, 0)[k], 2);
  }
  EXPECT_LT(off, 0.05 * size);
}

// Clusters are encoded in two lanes, side by side on two or three threads when they balance and one after the other
// otherwise: the lanes fix the goals' shares, so every thread count writes the same stream, for each kind of goal,
// and the goal holds. Five clusters of about equal size: four in two balanced lanes (side by side on two threads),
// the smallest after them.
TEST(Clusters, StreamIsTheSameForAnyThreadCount) {
  const Animation a = interleaved(two_parts(60));
  for (int goal = 0; goal < 3; ++goal) {
    EncodeOptions o;
    o.clusters = 5;
    if (goal == 0) o.target_kg = 0.2;
    if (goal == 1) o.target_max_error = 0.01;
    if (goal == 2) o.target_bytes = 6000;
    o.threads = 1;
    EncodeReport report;
    const std::vector<uint8_t> one = encode(a, o, &report);
    ASSERT_EQ(report.clusters, 5u);
    EXPECT_TRUE(report.target_met) << "goal " << goal;
    for (int threads : {2, 3, 4}) {
      o.threads = threads;
      EXPECT_EQ(encode(a, o), one) << "goal " << goal << ", " << threads << " threads";
    }
  }
}

// The report's errors are those kg_error and max_vertex_error give on the decoded frames, to the bit: summed over
// the whole mesh in vertex order, not cluster by cluster. The example tool's sheet, with its default clusters.
TEST(Clusters, ReportedErrorsAreThoseOfTheDecodedFrames) {
  procedural::SheetOptions sheet;
  sheet.columns = 60, sheet.rows = 40, sheet.frames = 120, sheet.components = 2;
  const Animation a = procedural::make_sheet_animation(sheet);
  EncodeReport report;
  const std::vector<uint8_t> stream = encode(a, EncodeOptions(), &report);
  EXPECT_GT(report.clusters, 2u);
  const Animation all = Decoder(stream).decode_all();
  EXPECT_EQ(kg_error(a, all), report.kg_error);
  EXPECT_EQ(max_vertex_error(a, all), report.max_error);
}

// The combined view (a means column per cluster, then every cluster's vectors) evaluates, in order of i, to the
// decoded floats at every vertex of both clusters, and its coefficients are zero off each column's cluster.
TEST(Clusters, SegmentViewEvaluatesToTheDecodedFrames) {
  const Animation a = two_parts(40);
  EncodeOptions o;
  o.clusters = 2;
  const Decoder d(encode(a, o));
  const Decoder::Segment s = d.segment(0);
  const Animation all = d.decode_all();
  const uint32_t V = d.vertices();
  EXPECT_EQ(s.bases, d.bases());
  for (uint32_t f : {0u, 21u, 39u})
    for (uint32_t v = 0; v < V; v += 7)
      for (uint32_t k = 0; k < 3; ++k) {
        const size_t row = size_t(k) * s.frames + f;
        float value = s.means[row];
        for (uint32_t i = 0; i < s.bases; ++i) value += s.basis[i * 3 * size_t(s.frames) + row] * s.coefficients[i * V + v];
        ASSERT_EQ(value, all.vertex(f, v)[k]) << "frame " << f << " vertex " << v << " axis " << k;
      }
  // A preview of K vectors of each cluster is the view's first preview_columns(K) columns.
  std::vector<float> preview(size_t(V) * 3);
  for (uint32_t K : {1u, 2u}) {
    const uint32_t columns = d.preview_columns(0, K);
    EXPECT_LT(columns, s.bases);
    d.decode_frame(11, preview.data(), K);
    for (uint32_t v = 0; v < V; v += 5)
      for (uint32_t k = 0; k < 3; ++k) {
        const size_t row = size_t(k) * s.frames + 11;
        float value = s.means[row];
        for (uint32_t i = 0; i < columns; ++i) value += s.basis[i * 3 * size_t(s.frames) + row] * s.coefficients[i * V + v];
        ASSERT_EQ(value, preview[size_t(v) * 3 + k]) << K << " vectors, vertex " << v << " axis " << k;
      }
  }
  EXPECT_EQ(d.preview_columns(0, 1000), s.bases);
  // Column 0 is the first cluster's means: coefficient 1 on its vertices, 0 on the others.
  uint32_t ones = 0;
  for (uint32_t v = 0; v < V; ++v) {
    ASSERT_TRUE(s.coefficients[v] == 0.0f || s.coefficients[v] == 1.0f);
    ones += s.coefficients[v] == 1.0f;
  }
  EXPECT_GT(ones, 0u);
  EXPECT_LT(ones, V);
}

TEST(Clusters, PartsThatMoveApartCostLessApart) {
  const Animation a = two_parts(80);
  size_t bytes[2];
  for (uint32_t clusters : {1u, 2u}) {
    EncodeOptions o;
    o.target_kg = 0.1;
    o.clusters = clusters;
    const std::vector<uint8_t> stream = encode(a, o);
    EXPECT_LE(kg_error(a, decode(stream)), 0.1);
    bytes[clusters - 1] = stream.size();
  }
  EXPECT_LT(double(bytes[1]), 0.85 * double(bytes[0])) << bytes[1] << " B in two clusters, " << bytes[0] << " in one";
}

// Small meshes keep one PCA unless asked, and so do fixed knobs.
TEST(Clusters, TheEncoderClustersOnlyMeshesLargeEnough) {
  EXPECT_EQ(clusters_made(two_parts(20), EncodeOptions()), 1u);
  const Animation large = procedural::make_sheet_animation({60, 40, 20});
  EXPECT_EQ(clusters_made(large, EncodeOptions()), 3u);  // 2,400 vertices
  EncodeOptions fixed;
  fixed.bases = 4;
  fixed.coefficient_step = 1e-3;
  fixed.basis_step = 1e-4;
  EXPECT_EQ(clusters_made(large, fixed), 1u);
  EncodeOptions too_many;
  too_many.clusters = 65;
  EXPECT_THROW(encode(large, too_many), Error);
}

struct LabelledMesh {
  Connectivity connectivity;
  TraversalPlan plan;
  std::vector<uint8_t> labels;
};

LabelledMesh labelled_sheet(uint32_t clusters) {
  const Animation a = procedural::make_sheet_animation({14, 9, 2, 1, 3});  // 3 unreferenced vertices
  LabelledMesh m;
  ByteWriter out;
  m.connectivity = encode_connectivity(a.vertices, a.triangles, out);
  m.plan = plan_traversal(m.connectivity);
  std::mt19937 rng(5);
  m.labels.resize(a.vertices);
  for (uint32_t v = 0; v < a.vertices; ++v) m.labels[v] = uint8_t(v < clusters ? v : rng() % clusters);
  return m;
}

TEST(Clusters, LabelsRoundTripAndBadOnesAreRefused) {
  const LabelledMesh m = labelled_sheet(3);
  const uint32_t V = uint32_t(m.labels.size());
  ByteWriter out;
  encode_cluster_labels(m.labels, 3, m.plan, out);
  const std::vector<uint8_t> bytes = out.take();
  ByteReader in(bytes.data(), bytes.size(), "labels");
  const ByteReader blob = in.get_blob("labels");
  EXPECT_EQ(decode_cluster_labels(blob, 3, m.plan, V), m.labels);

  auto refused = [&](const ByteReader& labels, uint32_t count) {
    EXPECT_THROW(decode_cluster_labels(labels, count, m.plan, V), Error) << count << " clusters";
  };
  refused(ByteReader(blob.cursor(), blob.remaining() / 2, "labels"), 3);  // cut short
  refused(blob, 1);      // a single cluster has no labels
  refused(blob, 4);      // a fourth cluster nobody is in (the labels decode as before)
  refused(blob, V + 1);  // more clusters than vertices
}

// A cluster's mesh: its vertices renumbered in order, only the triangles wholly inside, and a traversal over all of
// its vertices (those whose triangles all cross into other clusters included).
TEST(Clusters, EachClusterIsWalkedOverItsOwnTriangles) {
  const LabelledMesh m = labelled_sheet(3);
  const ClusterLayout layout = cluster_layout(m.connectivity, HalfEdgeMesh(m.connectivity), m.labels, 3);
  ASSERT_EQ(layout.count(), 3u);
  const std::vector<Connectivity> subs = cluster_connectivities(m.connectivity, m.labels, layout.vertices);
  size_t vertices = 0, triangles = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    const std::vector<uint32_t>& members = layout.vertices[k];
    EXPECT_TRUE(std::is_sorted(members.begin(), members.end()));
    std::vector<uint32_t> order = layout.plans[k].order;
    std::sort(order.begin(), order.end());
    std::vector<uint32_t> local(members.size());
    std::iota(local.begin(), local.end(), 0u);
    EXPECT_EQ(order, local) << "cluster " << k << "'s traversal visits each of its vertices once";
    const Connectivity& sub = subs[k];
    for (const Triangle& t : sub.triangles)
      for (uint32_t c : t) ASSERT_EQ(m.labels[members[c]], k);
    vertices += members.size();
    triangles += sub.triangles.size();
  }
  EXPECT_EQ(vertices, m.labels.size());
  size_t inside = 0;
  for (const Triangle& t : m.connectivity.triangles)
    inside += m.labels[t[0]] == m.labels[t[1]] && m.labels[t[1]] == m.labels[t[2]];
  EXPECT_EQ(triangles, inside);
}

// A cluster is walked over the whole mesh's half-edges with the faces outside it taken for holes: a cluster of every
// vertex is the whole mesh's walk, and within a cluster each prediction reads only vertices of the cluster coded
// before it, each parallelogram made of two of the cluster's triangles.
TEST(Clusters, ClusterWalksGoOverTheWholeMeshsHalfEdges) {
  LabelledMesh m = labelled_sheet(3);
  for (uint32_t v = 0; v < m.labels.size(); ++v) m.labels[v] = uint8_t(v * 3 / m.labels.size());  // bands of rows
  const HalfEdgeMesh half_edges(m.connectivity);
  const MeshParts everywhere =
      mesh_parts(half_edges, std::vector<uint8_t>(m.connectivity.point_vertex.size(), 0), 1);
  const TraversalPlan whole = plan_part_traversal(m.connectivity, half_edges, everywhere, 0);
  EXPECT_EQ(whole.order, m.plan.order);
  EXPECT_EQ(whole.kind, m.plan.kind);
  EXPECT_EQ(whole.ref_begin, m.plan.ref_begin);
  EXPECT_EQ(whole.refs, m.plan.refs);

  const ClusterLayout layout = cluster_layout(m.connectivity, half_edges, m.labels, 3);
  const std::vector<Connectivity> subs = cluster_connectivities(m.connectivity, m.labels, layout.vertices);
  size_t parallelograms = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    const TraversalPlan& plan = layout.plans[k];
    const Connectivity& sub = subs[k];
    std::set<std::array<uint32_t, 3>> faces;
    for (Triangle t : sub.triangles) {
      std::sort(t.begin(), t.end());
      faces.insert(t);
    }
    auto is_face = [&](uint32_t a, uint32_t b, uint32_t c) {
      std::array<uint32_t, 3> t{a, b, c};
      std::sort(t.begin(), t.end());
      return faces.count(t) == 1;
    };
    std::vector<int64_t> step_of(layout.vertices[k].size(), -1);
    for (size_t s = 0; s < plan.order.size(); ++s) step_of[plan.order[s]] = int64_t(s);
    for (size_t s = 0; s < plan.order.size(); ++s)
      for (uint32_t i = plan.ref_begin[s]; i < plan.ref_begin[s + 1]; ++i) {
        ASSERT_LT(plan.refs[i], step_of.size()) << "cluster " << k << " reads a vertex of another";
        EXPECT_LT(step_of[plan.refs[i]], int64_t(s)) << "cluster " << k << " reads a vertex not coded yet";
      }
    for (size_t s = 0; s < plan.order.size(); ++s) {
      if (plan.kind[s] != PredictionKind::kParallelogram) continue;
      for (uint32_t i = plan.ref_begin[s]; i < plan.ref_begin[s + 1]; i += 3) {
        const uint32_t a = plan.refs[i], b = plan.refs[i + 1], c = plan.refs[i + 2];
        EXPECT_TRUE(is_face(plan.order[s], a, b) && is_face(a, b, c)) << "cluster " << k << " step " << s;
        ++parallelograms;
      }
    }
  }
  EXPECT_GT(parallelograms, 100u);
}

}  // namespace
}  // namespace cobra
