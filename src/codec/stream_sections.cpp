#include "codec/stream_sections.hpp"

#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "codec/clip_table.hpp"
#include "codec/mesh_parts.hpp"
#include "coders/attributes/attribute_coder.hpp"
#include "coders/clusters/cluster_labels.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "common/parallel.hpp"

namespace cobra {

void check_tag_known(const SectionTag& tag) {
  if (tag != kHeaderTag && tag != kConnectivityTag && tag != kBasisTag && tag != kCoefficientsTag &&
      !is_optional(tag))
    throw Error(ErrorCode::kUnsupportedVersion,
                "stream has a required section " + tag_name(tag) + " this decoder does not know");
}

StreamPrelude read_prelude_header(ByteReader head, const DecodeLimits& limits, DecodedExtent extent) {
  StreamPrelude p;
  p.header = read_stream_header(head, limits, extent);
  return p;
}

void decode_prelude_mesh(StreamPrelude& p, ByteReader connectivity) {
  p.mesh = decode_connectivity(connectivity, p.header.vertices, p.header.triangles);
  connectivity.expect_end();
  p.half_edges = std::make_shared<const HalfEdgeMesh>(p.mesh);
  p.plan = plan_traversal(p.mesh, *p.half_edges);
}

StreamPrelude decode_prelude(ByteReader head, ByteReader connectivity, const DecodeLimits& limits,
                             DecodedExtent extent) {
  StreamPrelude p = read_prelude_header(head, limits, extent);
  decode_prelude_mesh(p, connectivity);
  return p;
}

bool is_metadata_tag(const SectionTag& tag) {
  return tag == kClipsTag || tag == kAttributesTag || tag == kPartsTag || tag == kMaterialsTag;
}

void read_metadata(StreamPrelude& p, const SectionTag& tag, ByteReader payload) {
  if (std::find(p.metadata_read.begin(), p.metadata_read.end(), tag) != p.metadata_read.end())
    payload.fail("a second " + tag_name(tag) + " section");
  p.metadata_read.push_back(tag);
  if (tag == kClipsTag) p.clips = read_clip_table(payload, p.header.frames);
  if (tag == kAttributesTag) p.attributes = decode_attributes(payload, p.header.vertices, p.mesh.triangles.size());
  if (tag == kPartsTag) p.parts = read_mesh_parts(payload, p.header.vertices);
  if (tag == kMaterialsTag) p.materials.assign(reinterpret_cast<const char*>(payload.cursor()), payload.remaining());
}

uint32_t read_segment_index(ByteReader& in, const StreamHeader& header) {
  return uint32_t(in.get_count(header.segments.size() - 1, "segment index"));
}

uint32_t read_basis_count(ByteReader& in, const SegmentRange& range, const DecodeLimits& limits) {
  return uint32_t(
      in.get_count(std::min<uint64_t>(limits.max_bases, 3ull * range.frames * kMaxClusters), "basis count"));
}

uint32_t read_cluster_count(ByteReader& in, const SegmentRange& range, uint32_t bases) {
  const uint64_t clusters = in.get_count(kMaxClusters, "cluster count");
  if (clusters == 0) in.fail("a segment of no clusters");
  if (bases > 3ull * range.frames * clusters)
    in.fail(std::to_string(bases) + " basis vectors in " + std::to_string(clusters) + " clusters of " +
            std::to_string(range.frames) + " frames");
  return uint32_t(clusters);
}

SegmentSectionMap::SegmentSectionMap(const StreamHeader& header)
    : header_(header), sections_(header.segments.size(), {kNone, kNone}) {}

uint32_t SegmentSectionMap::add(const SectionTag& tag, ByteReader prefix, size_t id) {
  const uint32_t index = read_segment_index(prefix, header_);
  size_t& slot = sections_[index][tag == kBasisTag ? 0 : 1];
  if (slot != kNone) prefix.fail("a second " + tag_name(tag) + " section for segment " + std::to_string(index));
  slot = id;
  return index;
}

void SegmentSectionMap::check_complete() const {
  for (size_t i = 0; i < sections_.size(); ++i)
    if (sections_[i][0] == kNone || sections_[i][1] == kNone)
      throw Error(ErrorCode::kCorrupt, "segment " + std::to_string(i) + " is missing its basis or coefficients");
}

SegmentBasisBytes read_segment_basis(ByteReader basis_in, uint32_t index, const StreamHeader& h,
                                     const DecodeLimits& limits, DecodedExtent extent) {
  const SegmentRange range = h.segments[index];
  if (read_segment_index(basis_in, h) != index)
    basis_in.fail("sections of segment " + std::to_string(index) + " name another segment");
  const uint32_t bases = read_basis_count(basis_in, range, limits);
  const uint32_t clusters = read_cluster_count(basis_in, range, bases);
  const uint64_t model_floats = (3ull * range.frames + h.vertices) * bases + 3ull * range.frames * clusters;
  if (extent == DecodedExtent::kOneSegment && model_floats > limits.max_output_values)
    throw Error(ErrorCode::kLimit, "segment " + std::to_string(index) + "'s model (" + std::to_string(model_floats) +
                                       " floats) exceeds the decoder's limit of " +
                                       std::to_string(limits.max_output_values));
  SegmentBasisBytes coded;
  if (clusters == 1) {
    coded.clusters.push_back(read_basis(basis_in, range.frames, bases));
  } else {
    // The labels are decoded with the coefficients (they need the mesh's traversal); here they are only kept.
    const ByteReader blob = basis_in.get_blob("cluster labels");
    coded.labels.assign(blob.cursor(), blob.cursor() + blob.remaining());
    // Each cluster's basis count, then its basis; together they make the segment's count.
    uint32_t left = bases;
    for (uint32_t k = 0; k < clusters; ++k) {
      const uint32_t n =
          uint32_t(basis_in.get_count(std::min<uint64_t>(left, 3ull * range.frames), "cluster basis count"));
      left -= n;
      coded.clusters.push_back(read_basis(basis_in, range.frames, n));
    }
    if (left) basis_in.fail("the clusters' basis counts fall short of the segment's");
  }
  basis_in.expect_end();
  return coded;
}

SegmentBases decode_segment_basis(SegmentBasisBytes bytes, int threads, const std::function<void()>& alongside) {
  SegmentBases decoded;
  decoded.labels = std::move(bytes.labels);
  decoded.clusters.resize(bytes.clusters.size());
  const int64_t first = alongside ? 1 : 0;
  parallel_for(first + int64_t(bytes.clusters.size()), threads, [&](int64_t task) {
    if (task < first) {
      alongside();
    } else {
      decoded.clusters[size_t(task - first)] = decode_basis(bytes.clusters[size_t(task - first)]);
    }
  });
  return decoded;
}

namespace {

// The vertices of cluster k: the mesh's when the segment has one cluster.
uint32_t vertices_of_cluster(const ClusterLayout& layout, size_t k, const StreamHeader& h) {
  return layout.clustered() ? uint32_t(layout.vertices[k].size()) : h.vertices;
}

}  // namespace

DecodedSegment decode_segment_coefficients(const SegmentBases& coded, ByteReader coefficient_in, uint32_t index,
                                           const StreamPrelude& prelude, int threads) {
  const std::vector<CodedBasis>& bases = coded.clusters;
  const StreamHeader& h = prelude.header;
  const SegmentRange range = h.segments[index];
  if (read_segment_index(coefficient_in, h) != index)
    coefficient_in.fail("sections of segment " + std::to_string(index) + " name another segment");
  DecodedSegment segment;
  segment.first_frame = range.first_frame;
  segment.frames = range.frames;
  if (bases.size() > 1) {
    const ByteReader labels(coded.labels.data(), coded.labels.size(), "section BASE/cluster labels");
    const uint32_t count = uint32_t(bases.size());
    if (!prelude.half_edges)  // (a StreamingDecoder drops them when no BASE prefix declares clusters)
      throw Error(ErrorCode::kInternal,
                  "segment " + std::to_string(index) + " has clusters the decoder did not expect");
    std::vector<uint8_t> decoded = decode_cluster_labels(labels, count, prelude.plan, h.vertices);
    segment.layout = cluster_layout(prelude.mesh, *prelude.half_edges, std::move(decoded), count, threads);
  }
  const ClusterLayout& layout = segment.layout;
  // Each cluster's step and bytes in turn, then the clusters decoded side by side (a cluster is mostly one lane,
  // so its own decode is sequential).
  std::vector<double> steps;
  std::vector<CoefficientBytes> cluster_bytes;
  for (size_t k = 0; k < bases.size(); ++k) {
    const double step = coefficient_in.get_f32();
    if (!(step > 0) || !std::isfinite(step)) coefficient_in.fail("coefficient step is not positive and finite");
    steps.push_back(step);
    cluster_bytes.push_back(
        read_coefficient_bytes(coefficient_in, uint32_t(bases[k].basis.cols()), vertices_of_cluster(layout, k, h)));
  }
  coefficient_in.expect_end();
  segment.clusters.resize(bases.size());
  const int inner_threads = bases.size() > 1 ? 1 : threads;
  parallel_for(int64_t(bases.size()), threads, [&](int64_t k) {
    const TraversalPlan& plan = layout.clustered() ? layout.plans[size_t(k)] : prelude.plan;
    const uint32_t vertices = vertices_of_cluster(layout, size_t(k), h);
    const CodedBasis& basis = bases[size_t(k)];
    const std::vector<int32_t> q = decode_coefficients(cluster_bytes[size_t(k)], plan, uint32_t(basis.basis.cols()),
                                                       vertices, inner_threads);
    segment.clusters[size_t(k)] = make_segment_model(range.first_frame, range.frames, basis.basis, basis.means,
                                                     q.data(), vertices, steps[size_t(k)]);
  });
  return segment;
}

DecodedSegment decode_segment(ByteReader basis_in, ByteReader coefficient_in, uint32_t index,
                              const StreamPrelude& prelude, const DecodeLimits& limits, DecodedExtent extent,
                              int threads) {
  const SegmentBases bases =
      decode_segment_basis(read_segment_basis(basis_in, index, prelude.header, limits, extent), threads);
  return decode_segment_coefficients(bases, coefficient_in, index, prelude, threads);
}

}  // namespace cobra
