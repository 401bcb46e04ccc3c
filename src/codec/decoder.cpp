// The decoder pipeline, the encoder's in reverse: container -> header -> connectivity -> basis -> coefficients.
#include "cobra/decoder.hpp"

#include <algorithm>

#include "cobra/error.hpp"
#include "codec/segment_model.hpp"
#include "codec/stream_header.hpp"
#include "coders/basis/basis_coder.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "common/parallel.hpp"
#include "container/container.hpp"

namespace cobra {

struct Decoder::State {
  StreamHeader header;
  std::vector<Triangle> triangles;
  std::vector<SegmentModel> segments;
  uint32_t bases = 0;
  int threads = 1;
};

namespace {

ByteReader section_reader(const Section& s) { return ByteReader(s.payload, s.size, "section " + tag_name(s.tag)); }

const Section& find_section(const std::vector<Section>& sections, const SectionTag& tag) {
  for (const Section& s : sections)
    if (s.tag == tag) return s;
  throw Error(ErrorCode::kCorrupt, "stream has no " + tag_name(tag) + " section (truncated?)");
}

uint32_t read_segment_index(ByteReader& in, const StreamHeader& header) {
  return uint32_t(in.get_count(header.segments.size() - 1, "segment index"));
}

}  // namespace

Decoder::Decoder(const std::vector<uint8_t>& stream, const DecodeLimits& limits)
    : Decoder(stream.data(), stream.size(), limits) {}

Decoder::Decoder(const uint8_t* data, size_t size, const DecodeLimits& limits) : state_(std::make_unique<State>()) {
  std::vector<Section> sections = read_sections(data, size);
  for (const Section& s : sections)
    if (s.tag != kHeaderTag && s.tag != kConnectivityTag && s.tag != kBasisTag && s.tag != kCoefficientsTag &&
        !is_optional(s.tag))
      throw Error(ErrorCode::kUnsupportedVersion, "stream has a required section " + tag_name(s.tag) +
                                                      " this decoder does not know");
  if (sections.empty() || sections.front().tag != kHeaderTag)
    throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
  ByteReader head = section_reader(sections.front());
  State& st = *state_;
  st.header = read_stream_header(head, limits);
  const StreamHeader& h = st.header;

  ByteReader conn = section_reader(find_section(sections, kConnectivityTag));
  Connectivity connectivity = decode_connectivity(conn, h.vertices, h.triangles);
  conn.expect_end();
  st.triangles = connectivity.triangles;
  TraversalPlan plan = plan_traversal(connectivity);

  st.segments.resize(h.segments.size());
  std::vector<uint8_t> have_basis(h.segments.size(), 0), have_coefficients(h.segments.size(), 0);
  std::vector<CodedBasis> decoded(h.segments.size());  // until the segment's coefficients arrive
  for (const Section& s : sections) {
    if (s.tag != kBasisTag) continue;
    ByteReader in = section_reader(s);
    uint32_t index = read_segment_index(in, h);
    if (have_basis[index]) in.fail("second basis for segment " + std::to_string(index));
    have_basis[index] = 1;
    uint32_t bases = uint32_t(in.get_count(std::min<uint64_t>(limits.max_bases, 3ull * h.segments[index].frames),
                                           "basis count"));
    decoded[index] = decode_basis(in, h.segments[index].frames, bases);
    in.expect_end();
    SegmentModel& m = st.segments[index];
    m.first_frame = h.segments[index].first_frame;
    m.frames = h.segments[index].frames;
  }
  for (const Section& s : sections) {
    if (s.tag != kCoefficientsTag) continue;
    ByteReader in = section_reader(s);
    uint32_t index = read_segment_index(in, h);
    if (!have_basis[index] || have_coefficients[index]) in.fail("coefficients without a basis, or twice");
    have_coefficients[index] = 1;
    SegmentModel& m = st.segments[index];
    const uint64_t basis_count = uint64_t(decoded[index].basis.cols());
    uint64_t bases = in.get_count(basis_count, "basis count");
    if (bases != basis_count) in.fail("coefficient and basis counts differ");
    double step = in.get_f64();
    if (!(step > 0) || !std::isfinite(step)) in.fail("coefficient step is not positive and finite");
    std::vector<int32_t> q = decode_coefficients(in, plan, uint32_t(bases), h.vertices);
    in.expect_end();
    m = make_segment_model(m.first_frame, m.frames, decoded[index].basis, decoded[index].means, q.data(),
                           h.vertices, step);
    decoded[index] = CodedBasis();
  }
  for (size_t i = 0; i < h.segments.size(); ++i) {
    if (!have_basis[i] || !have_coefficients[i])
      throw Error(ErrorCode::kCorrupt, "segment " + std::to_string(i) + " is missing its basis or coefficients");
    st.bases = std::max(st.bases, uint32_t(st.segments[i].basis.cols()));
  }
}

Decoder::~Decoder() = default;
Decoder::Decoder(Decoder&&) noexcept = default;
Decoder& Decoder::operator=(Decoder&&) noexcept = default;

uint32_t Decoder::frames() const { return state_->header.frames; }
uint32_t Decoder::vertices() const { return state_->header.vertices; }
uint32_t Decoder::bases() const { return state_->bases; }
float Decoder::start_frame() const { return state_->header.start_frame; }
float Decoder::sample_rate() const { return state_->header.sample_rate; }
const std::vector<Triangle>& Decoder::triangles() const { return state_->triangles; }

void Decoder::decode_frame(uint32_t frame, float* out, uint32_t max_bases) const {
  decode_frames(frame, 1, out, max_bases);
}

void Decoder::decode_frames(uint32_t first, uint32_t count, float* out, uint32_t max_bases) const {
  if (uint64_t(first) + count > frames())
    throw Error(ErrorCode::kInvalidArgument, "frames " + std::to_string(first) + ".." +
                                                 std::to_string(uint64_t(first) + count) + " of " +
                                                 std::to_string(frames()));
  const size_t frame_values = size_t(vertices()) * 3;
  for (const SegmentModel& s : state_->segments) {
    const uint32_t begin = std::max(first, s.first_frame), end = std::min(first + count, s.first_frame + s.frames);
    if (begin >= end) continue;
    const Eigen::Index bases = std::min<Eigen::Index>(max_bases, s.basis.cols());
    reconstruct_frames(s, begin - s.first_frame, end - begin, bases, out + size_t(begin - first) * frame_values,
                       state_->threads);
  }
}

void Decoder::set_threads(int threads) { state_->threads = resolve_thread_count(std::max(threads, 0)); }

uint32_t Decoder::segment_count() const { return uint32_t(state_->segments.size()); }

Decoder::Segment Decoder::segment(uint32_t index) const {
  if (index >= segment_count())
    throw Error(ErrorCode::kInvalidArgument, "segment " + std::to_string(index) + " of " +
                                                 std::to_string(segment_count()));
  const SegmentModel& m = state_->segments[index];
  Segment s;
  s.first_frame = m.first_frame;
  s.frames = m.frames;
  s.bases = uint32_t(m.basis.cols());
  s.basis = m.basis.data();
  s.means = m.means.data();
  s.coefficients = m.coefficients.data();
  return s;
}

Animation Decoder::decode_all() const {
  Animation a;
  a.frames = frames();
  a.vertices = vertices();
  a.triangles = state_->triangles;
  a.start_frame = state_->header.start_frame;
  a.sample_rate = state_->header.sample_rate;
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  decode_frames(0, a.frames, a.positions.data());
  return a;
}

StreamInfo inspect_stream(const uint8_t* data, size_t size, const DecodeLimits& limits) {
  std::vector<Section> sections = read_sections(data, size);
  if (sections.empty() || sections.front().tag != kHeaderTag)
    throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
  ByteReader head = section_reader(sections.front());
  StreamHeader h = read_stream_header(head, limits);
  StreamInfo info;
  info.frames = h.frames;
  info.vertices = h.vertices;
  info.triangles = h.triangles;
  info.segments = uint32_t(h.segments.size());
  info.start_frame = h.start_frame;
  info.sample_rate = h.sample_rate;
  info.bytes = size;
  return info;
}

Animation decode(const std::vector<uint8_t>& stream) { return Decoder(stream).decode_all(); }

}  // namespace cobra
