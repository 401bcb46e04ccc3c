// The decoder's view of a stream's sections, shared by Decoder (everything in memory) and StreamingDecoder (one
// segment at a time): which tags are known, the head and connectivity, and one temporal segment from its BASE and
// COEF sections.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "codec/decoded_segment.hpp"
#include "codec/stream_header.hpp"
#include "coders/basis/basis_coder.hpp"
#include "coders/clusters/cluster_layout.hpp"
#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"
#include "container/stream_format.hpp"

namespace cobra {

// Throws kUnsupportedVersion for a required tag this decoder does not know (optional ones are skipped).
void check_tag_known(const SectionTag& tag);

// What every frame needs, decoded once: the header, the triangles and the coefficient traversal (and the mesh and
// half-edges it came from, which a segment's vertex clusters are cut from and walked over), and what the optional
// sections this decoder knows add (clips, attributes, parts, materials). O(V + T) memory.
struct StreamPrelude {
  StreamHeader header;
  Connectivity mesh;  // its `triangles` are the output triangles
  std::shared_ptr<const HalfEdgeMesh> half_edges;
  TraversalPlan plan;
  std::vector<Clip> clips;
  VertexAttributes attributes;
  std::vector<MeshPart> parts;
  std::string materials;
  std::vector<SectionTag> metadata_read;  // the optional sections taken in, to refuse a second of one
};
StreamPrelude decode_prelude(ByteReader head, ByteReader connectivity, const DecodeLimits& limits,
                             DecodedExtent extent);
// The same in two steps: the header alone (cheap), then the triangles and the traversal, which a caller can run
// beside a segment's basis (decode_segment_basis needs only the header).
StreamPrelude read_prelude_header(ByteReader head, const DecodeLimits& limits, DecodedExtent extent);
void decode_prelude_mesh(StreamPrelude& prelude, ByteReader connectivity);

// Optional sections the decoders read in full when they open a stream (others are skipped unread).
bool is_metadata_tag(const SectionTag& tag);
// Takes one of them into the prelude (after decode_prelude); refuses a second section of a tag, or a bad one.
void read_metadata(StreamPrelude& prelude, const SectionTag& tag, ByteReader payload);

// A BASE payload starts with the segment index, the basis count and the cluster count, a COEF payload with the
// index (varints: the first 20 bytes of a payload always hold them).
constexpr size_t kSegmentPrefixProbe = 20;
uint32_t read_segment_index(ByteReader& in, const StreamHeader& header);
// (With clusters the count is all of theirs together: up to 3F_s each.)
uint32_t read_basis_count(ByteReader& in, const SegmentRange& range, const DecodeLimits& limits);
uint32_t read_cluster_count(ByteReader& in, const SegmentRange& range, uint32_t bases);

// Which section (by the caller's ids) holds each segment's basis and each its coefficients; refuses a second one and,
// in check_complete, a missing one.
class SegmentSectionMap {
 public:
  explicit SegmentSectionMap(const StreamHeader& header);
  // Records a BASE or COEF section whose payload starts with `prefix`; returns the segment it belongs to.
  uint32_t add(const SectionTag& tag, ByteReader prefix, size_t id);
  void check_complete() const;
  size_t basis(uint32_t segment) const { return sections_[segment][0]; }
  size_t coefficients(uint32_t segment) const { return sections_[segment][1]; }

 private:
  static constexpr size_t kNone = SIZE_MAX;
  const StreamHeader& header_;
  std::vector<std::array<size_t, 2>> sections_;
};

// Segment `index` from the payloads of its two sections. Cost O(3F_s N_B + N_B V); with DecodedExtent::kOneSegment,
// a model above limits.max_output_values floats is refused before it is allocated. The coefficient lanes are decoded
// on up to `threads` threads.
DecodedSegment decode_segment(ByteReader basis_section, ByteReader coefficient_section, uint32_t index,
                              const StreamPrelude& prelude, const DecodeLimits& limits, DecodedExtent extent,
                              int threads);
// The same in steps: each cluster's basis cut out (from the header alone) and decoded, then the labels and the
// coefficients with the prelude's mesh and traversal.
struct SegmentBasisBytes {
  std::vector<BasisBytes> clusters;  // one without clusters
  std::vector<uint8_t> labels;       // with clusters: their labels as coded (cluster_labels.hpp)
};
struct SegmentBases {
  std::vector<CodedBasis> clusters;
  std::vector<uint8_t> labels;
};
SegmentBasisBytes read_segment_basis(ByteReader basis_section, uint32_t index, const StreamHeader& header,
                                     const DecodeLimits& limits, DecodedExtent extent);
// The clusters' bases side by side on up to `threads` threads, and `alongside` (if given) as one more task, started
// first: what else an open can do meanwhile.
SegmentBases decode_segment_basis(SegmentBasisBytes bytes, int threads, const std::function<void()>& alongside = {});
DecodedSegment decode_segment_coefficients(const SegmentBases& bases, ByteReader coefficient_section, uint32_t index,
                                           const StreamPrelude& prelude, int threads);

}  // namespace cobra
