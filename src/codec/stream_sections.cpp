#include "codec/stream_sections.hpp"

#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "codec/clip_table.hpp"
#include "codec/mesh_parts.hpp"
#include "coders/attributes/attribute_coder.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/connectivity/connectivity.hpp"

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
  Connectivity c = decode_connectivity(connectivity, p.header.vertices, p.header.triangles);
  connectivity.expect_end();
  p.plan = plan_traversal(c);
  p.triangles = std::move(c.triangles);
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
  if (tag == kAttributesTag) p.attributes = decode_attributes(payload, p.header.vertices, p.triangles.size());
  if (tag == kPartsTag) p.parts = read_mesh_parts(payload, p.header.vertices);
  if (tag == kMaterialsTag) p.materials.assign(reinterpret_cast<const char*>(payload.cursor()), payload.remaining());
}

uint32_t read_segment_index(ByteReader& in, const StreamHeader& header) {
  return uint32_t(in.get_count(header.segments.size() - 1, "segment index"));
}

uint32_t read_basis_count(ByteReader& in, const SegmentRange& range, const DecodeLimits& limits) {
  return uint32_t(in.get_count(std::min<uint64_t>(limits.max_bases, 3ull * range.frames), "basis count"));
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

CodedBasis decode_segment_basis(ByteReader basis_in, uint32_t index, const StreamHeader& h,
                                const DecodeLimits& limits, DecodedExtent extent) {
  const SegmentRange range = h.segments[index];
  if (read_segment_index(basis_in, h) != index)
    basis_in.fail("sections of segment " + std::to_string(index) + " name another segment");
  const uint32_t bases = read_basis_count(basis_in, range, limits);
  const uint64_t model_floats = (3ull * range.frames + h.vertices) * bases + 3ull * range.frames;
  if (extent == DecodedExtent::kOneSegment && model_floats > limits.max_output_values)
    throw Error(ErrorCode::kLimit, "segment " + std::to_string(index) + "'s model (" + std::to_string(model_floats) +
                                       " floats) exceeds the decoder's limit of " +
                                       std::to_string(limits.max_output_values));
  CodedBasis basis = decode_basis(basis_in, range.frames, bases);
  basis_in.expect_end();
  return basis;
}

SegmentModel decode_segment_coefficients(const CodedBasis& basis, ByteReader coefficient_in, uint32_t index,
                                         const StreamPrelude& prelude, int threads) {
  const StreamHeader& h = prelude.header;
  const SegmentRange range = h.segments[index];
  if (read_segment_index(coefficient_in, h) != index)
    coefficient_in.fail("sections of segment " + std::to_string(index) + " name another segment");
  const uint32_t bases = uint32_t(basis.basis.cols());
  if (coefficient_in.get_count(bases, "basis count") != bases) coefficient_in.fail("coefficient and basis counts differ");
  const double step = coefficient_in.get_f64();
  if (!(step > 0) || !std::isfinite(step)) coefficient_in.fail("coefficient step is not positive and finite");
  std::vector<int32_t> q = decode_coefficients(coefficient_in, prelude.plan, bases, h.vertices, threads);
  coefficient_in.expect_end();
  return make_segment_model(range.first_frame, range.frames, basis.basis, basis.means, q.data(), h.vertices, step);
}

SegmentModel decode_segment(ByteReader basis_in, ByteReader coefficient_in, uint32_t index,
                            const StreamPrelude& prelude, const DecodeLimits& limits, DecodedExtent extent,
                            int threads) {
  const CodedBasis basis = decode_segment_basis(basis_in, index, prelude.header, limits, extent);
  return decode_segment_coefficients(basis, coefficient_in, index, prelude, threads);
}

Decoder::Segment segment_view(const SegmentModel& m, const float* float_coefficients) {
  Decoder::Segment s;
  s.first_frame = m.first_frame;
  s.frames = m.frames;
  s.bases = uint32_t(m.bases());
  s.basis = m.basis.data();
  s.means = m.means.data();
  s.coefficients = float_coefficients;
  return s;
}

}  // namespace cobra
