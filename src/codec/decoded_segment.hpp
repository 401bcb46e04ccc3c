// A temporal segment as a decoder holds it: one model per vertex cluster (coders/clusters/cluster_layout.hpp), a
// single one over every vertex when the segment has no clusters; and the public view of it.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/decoder.hpp"
#include "codec/segment_model.hpp"
#include "coders/clusters/cluster_layout.hpp"

namespace cobra {

struct DecodedSegment {
  uint32_t first_frame = 0, frames = 0;
  ClusterLayout layout;                // the segment's vertex clusters (none: one of every vertex)
  std::vector<SegmentModel> clusters;  // in cluster order

  // The leading columns of the view (segment_view) that a preview of max_bases vectors (of each cluster's)
  // evaluates with: N_B or fewer, or with clusters one per cluster (its means) plus the vectors used.
  uint32_t preview_columns(uint32_t max_bases) const;
  uint32_t view_bases() const { return preview_columns(UINT32_MAX); }  // all the view's columns
  size_t bytes() const;
};

// Frames [first, first + count) of the segment (segment-local) into out (count x V x 3, V the mesh's vertices),
// each cluster through its own model, with at most max_bases of each cluster's basis vectors. The same floats as
// each cluster's reconstruct_frames over its own vertices: the encoder measured exactly these.
void reconstruct_segment(const DecodedSegment& segment, uint32_t vertices, uint32_t first, uint32_t count,
                         uint32_t max_bases, float* out, int threads);

// What a view needs to own: the coefficients as floats when the model holds int16, and with clusters the whole
// combined model.
struct SegmentViewCopy {
  Eigen::MatrixXf basis;
  Eigen::VectorXf means;
  std::vector<float> coefficients;
};

// The public view (Decoder::Segment): t = m + sum_i b_i c_i in order of i. Without clusters, the model itself. With
// clusters, a combined model over every vertex: means 0, then a column per cluster holding its means (coefficient 1
// on its vertices, else 0), then the clusters' basis vectors rank by rank (every cluster's first, then every
// second, ...; coefficients 0 off a column's cluster). For every vertex the non-zero terms are its cluster's, in its
// model's order, so the view evaluates to the decoded floats; and a preview's columns (preview_columns) lead.
Decoder::Segment segment_view(const DecodedSegment& segment, uint32_t vertices, SegmentViewCopy& copy);

// Decoder::cluster() of a segment: each cluster's coefficients as floats (int16 ones copied).
struct ClusterViewCopy {
  std::vector<std::vector<float>> scratch;
  std::vector<const float*> coefficients;  // per cluster
};
// Fills `copy` with each of the segment's models' float coefficients (a segment without clusters has one model).
void make_cluster_floats(const DecodedSegment& segment, ClusterViewCopy& copy);

// Cluster `index` of the segment (the caller has checked it): its vertices (null without clusters: every vertex) and
// model, the coefficients from `copy` (make_cluster_floats).
Decoder::Cluster cluster_view(const DecodedSegment& segment, uint32_t index, const ClusterViewCopy& copy);

// The index checks of cluster(): kInvalidArgument naming the segment's count.
void check_cluster_index(const DecodedSegment& segment, uint32_t segment_index, uint32_t index);

}  // namespace cobra
