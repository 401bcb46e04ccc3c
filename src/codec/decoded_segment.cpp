#include "codec/decoded_segment.hpp"

#include <algorithm>
#include <string>

#include "cobra/error.hpp"

namespace cobra {

uint32_t DecodedSegment::preview_columns(uint32_t max_bases) const {
  uint32_t columns = clusters.size() > 1 ? uint32_t(clusters.size()) : 0;  // the clusters' means columns
  for (const SegmentModel& m : clusters) columns += uint32_t(basis_count_for(m, max_bases));
  return columns;
}

size_t DecodedSegment::bytes() const {
  size_t total = layout.label.size() + layout.label.size() * 4;  // labels, vertex lists
  for (const TraversalPlan& p : layout.plans) total += plan_bytes(p);
  for (const SegmentModel& m : clusters) total += m.bytes();
  return total;
}

void reconstruct_segment(const DecodedSegment& segment, uint32_t vertices, uint32_t first, uint32_t count,
                         uint32_t max_bases, float* out, int threads) {
  const ClusterLayout& layout = segment.layout;
  for (size_t k = 0; k < segment.clusters.size(); ++k) {
    const SegmentModel& m = segment.clusters[k];
    const OutputVertices placed = layout.clustered() ? OutputVertices{layout.vertices[k].data(), vertices}
                                                     : OutputVertices{};  // one model of every vertex
    reconstruct_frames(m, first, count, basis_count_for(m, max_bases), out, threads, placed);
  }
}

Decoder::Segment segment_view(const DecodedSegment& segment, uint32_t vertices, SegmentViewCopy& copy) {
  const ClusterLayout& layout = segment.layout;
  Decoder::Segment s;
  s.first_frame = segment.first_frame;
  s.frames = segment.frames;
  s.bases = segment.view_bases();
  if (!layout.clustered()) {
    const SegmentModel& m = segment.clusters.front();
    s.basis = m.basis.data();
    s.means = m.means.data();
    s.coefficients = m.float_coefficients(copy.coefficients);
    return s;
  }
  const Eigen::Index rows = 3 * Eigen::Index(segment.frames);
  const size_t clusters = segment.clusters.size();
  copy.basis.setZero(rows, s.bases);
  copy.means.setZero(rows);
  copy.coefficients.assign(size_t(s.bases) * vertices, 0.0f);
  std::vector<std::vector<float>> scratch(clusters);
  std::vector<const float*> coefficients(clusters);
  Eigen::Index most = 0;
  for (size_t k = 0; k < clusters; ++k) {
    const SegmentModel& m = segment.clusters[k];
    copy.basis.col(Eigen::Index(k)) = m.means;
    for (uint32_t v : layout.vertices[k]) copy.coefficients[k * vertices + v] = 1.0f;
    coefficients[k] = m.float_coefficients(scratch[k]);
    most = std::max(most, m.bases());
  }
  Eigen::Index column = Eigen::Index(clusters);
  for (Eigen::Index i = 0; i < most; ++i)
    for (size_t k = 0; k < clusters; ++k) {
      const SegmentModel& m = segment.clusters[k];
      if (i >= m.bases()) continue;
      const std::vector<uint32_t>& members = layout.vertices[k];
      copy.basis.col(column) = m.basis.col(i);
      for (size_t j = 0; j < members.size(); ++j)
        copy.coefficients[size_t(column) * vertices + members[j]] = coefficients[k][size_t(i) * members.size() + j];
      ++column;
    }
  s.basis = copy.basis.data();
  s.means = copy.means.data();
  s.coefficients = copy.coefficients.data();
  return s;
}

void make_cluster_floats(const DecodedSegment& segment, ClusterViewCopy& copy) {
  copy.scratch.resize(segment.clusters.size());
  for (size_t k = 0; k < segment.clusters.size(); ++k)
    copy.coefficients.push_back(segment.clusters[k].float_coefficients(copy.scratch[k]));
}

Decoder::Cluster cluster_view(const DecodedSegment& segment, uint32_t index, const ClusterViewCopy& copy) {
  const SegmentModel& m = segment.clusters[index];
  Decoder::Cluster c;
  c.vertices = m.vertices;
  c.bases = uint32_t(m.bases());
  c.basis = m.basis.data();
  c.means = m.means.data();
  c.vertex = segment.layout.clustered() ? segment.layout.vertices[index].data() : nullptr;
  c.coefficients = copy.coefficients[index];
  return c;
}

void check_cluster_index(const DecodedSegment& segment, uint32_t segment_index, uint32_t index) {
  if (index >= segment.clusters.size())
    throw Error(ErrorCode::kInvalidArgument, "cluster " + std::to_string(index) + " of segment " +
                                                 std::to_string(segment_index) + "'s " +
                                                 std::to_string(segment.clusters.size()));
}

}  // namespace cobra
