// The decoder pipeline, the encoder's in reverse: container -> header -> connectivity -> basis -> coefficients.
#include "cobra/decoder.hpp"

#include <algorithm>
#include <functional>
#include <mutex>

#include "cobra/error.hpp"
#include "codec/decoded_segment.hpp"
#include "codec/stream_sections.hpp"
#include "common/parallel.hpp"
#include "container/container.hpp"

namespace cobra {

struct Decoder::State {
  StreamHeader header;
  std::vector<Triangle> triangles;
  std::vector<Clip> clips;
  VertexAttributes attributes;
  std::vector<MeshPart> parts;
  std::string materials;
  std::vector<DecodedSegment> segments;
  uint32_t bases = 0;
  int threads = 1;
  // Each segment's view for segment(), made on its first call (concurrent calls allowed): int16 coefficients copied
  // as floats, and with clusters the combined model.
  mutable std::vector<SegmentViewCopy> view_copies;
  mutable std::vector<Decoder::Segment> views;
  std::unique_ptr<std::once_flag[]> views_once;
  // The same for cluster(): per segment, each cluster's coefficients as floats.
  mutable std::vector<ClusterViewCopy> cluster_copies;
  std::unique_ptr<std::once_flag[]> clusters_once;

  // Segment `index`, or kInvalidArgument naming the count.
  const DecodedSegment& segment(uint32_t index) const;
};

namespace {

ByteReader section_reader(const Section& s) { return ByteReader(s.payload, s.size, "section " + tag_name(s.tag)); }

const Section& find_section(const std::vector<Section>& sections, const SectionTag& tag) {
  for (const Section& s : sections)
    if (s.tag == tag) return s;
  throw Error(ErrorCode::kCorrupt, "stream has no " + tag_name(tag) + " section (truncated?)");
}

const Section& head_section(const std::vector<Section>& sections) {
  if (sections.empty() || sections.front().tag != kHeaderTag)
    throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
  return sections.front();
}

}  // namespace

Decoder::Decoder(const std::vector<uint8_t>& stream, const DecodeLimits& limits, int threads)
    : Decoder(stream.data(), stream.size(), limits, threads) {}

Decoder::Decoder(const uint8_t* data, size_t size, const DecodeLimits& limits, int threads)
    : state_(std::make_unique<State>()) {
  set_threads(threads);
  State& st = *state_;
  const std::vector<Section> sections = read_sections(data, size);
  for (const Section& s : sections) check_tag_known(s.tag);
  StreamPrelude prelude =
      read_prelude_header(section_reader(head_section(sections)), limits, DecodedExtent::kAllFrames);
  const Section& connectivity = find_section(sections, kConnectivityTag);
  SegmentSectionMap map(prelude.header);
  for (size_t i = 0; i < sections.size(); ++i)
    if (sections[i].tag == kBasisTag || sections[i].tag == kCoefficientsTag)
      map.add(sections[i].tag, section_reader(sections[i]), i);
  map.check_complete();

  // The mesh and the first segment's bases need nothing of each other: side by side, and each cluster's basis a task
  // of its own (each is sequential), so that pjump's 20 do not all queue on the thread the mesh leaves free.
  auto bases_of = [&](uint32_t i, const std::function<void()>& alongside) {
    return decode_segment_basis(read_segment_basis(section_reader(sections[map.basis(i)]), i, prelude.header, limits,
                                                   DecodedExtent::kAllFrames),
                                st.threads, alongside);
  };
  SegmentBases first_basis =
      bases_of(0, [&] { decode_prelude_mesh(prelude, section_reader(connectivity)); });
  for (const Section& s : sections)
    if (is_metadata_tag(s.tag)) read_metadata(prelude, s.tag, section_reader(s));

  st.segments.reserve(prelude.header.segments.size());
  for (uint32_t i = 0; i < prelude.header.segments.size(); ++i) {
    const SegmentBases basis = i == 0 ? std::move(first_basis) : bases_of(i, {});
    st.segments.push_back(
        decode_segment_coefficients(basis, section_reader(sections[map.coefficients(i)]), i, prelude, st.threads));
    st.bases = std::max(st.bases, st.segments.back().view_bases());
  }
  st.view_copies.resize(st.segments.size());
  st.views.resize(st.segments.size());
  st.views_once = std::make_unique<std::once_flag[]>(st.segments.size());
  st.cluster_copies.resize(st.segments.size());
  st.clusters_once = std::make_unique<std::once_flag[]>(st.segments.size());
  st.header = std::move(prelude.header);
  st.triangles = std::move(prelude.mesh.triangles);
  st.clips = std::move(prelude.clips);
  st.attributes = std::move(prelude.attributes);
  st.parts = std::move(prelude.parts);
  st.materials = std::move(prelude.materials);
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
const std::vector<Clip>& Decoder::clips() const { return state_->clips; }
const VertexAttributes& Decoder::attributes() const { return state_->attributes; }
const std::vector<MeshPart>& Decoder::parts() const { return state_->parts; }
const std::string& Decoder::materials() const { return state_->materials; }

void Decoder::decode_frame(uint32_t frame, float* out, uint32_t max_bases) const {
  decode_frames(frame, 1, out, max_bases);
}

void Decoder::decode_frames(uint32_t first, uint32_t count, float* out, uint32_t max_bases) const {
  if (uint64_t(first) + count > frames())
    throw Error(ErrorCode::kInvalidArgument, "frames " + std::to_string(first) + ".." +
                                                 std::to_string(uint64_t(first) + count) + " of " +
                                                 std::to_string(frames()));
  const size_t frame_values = size_t(vertices()) * 3;
  for (const DecodedSegment& s : state_->segments) {
    const uint32_t begin = std::max(first, s.first_frame), end = std::min(first + count, s.first_frame + s.frames);
    if (begin >= end) continue;
    reconstruct_segment(s, vertices(), begin - s.first_frame, end - begin, max_bases,
                        out + size_t(begin - first) * frame_values, state_->threads);
  }
}

void Decoder::set_threads(int threads) { state_->threads = resolve_thread_count(std::max(threads, 0)); }

uint32_t Decoder::segment_count() const { return uint32_t(state_->segments.size()); }

const DecodedSegment& Decoder::State::segment(uint32_t index) const {
  if (index >= segments.size())
    throw Error(ErrorCode::kInvalidArgument, "segment " + std::to_string(index) + " of " +
                                                 std::to_string(segments.size()));
  return segments[index];
}

FrameRange Decoder::segment_range(uint32_t index) const {
  const DecodedSegment& s = state_->segment(index);
  return {s.first_frame, s.frames};
}

Decoder::Segment Decoder::segment(uint32_t index) const {
  const State& st = *state_;
  st.segment(index);  // checks the index
  std::call_once(st.views_once[index], [&] {
    st.views[index] = segment_view(st.segments[index], st.header.vertices, st.view_copies[index]);
  });
  return st.views[index];
}

uint32_t Decoder::preview_columns(uint32_t index, uint32_t max_bases) const {
  return state_->segment(index).preview_columns(max_bases);
}

uint32_t Decoder::cluster_count(uint32_t segment) const {
  return uint32_t(state_->segment(segment).clusters.size());
}

Decoder::Cluster Decoder::cluster(uint32_t segment, uint32_t index) const {
  const State& st = *state_;
  const DecodedSegment& s = st.segment(segment);
  check_cluster_index(s, segment, index);
  std::call_once(st.clusters_once[segment], [&] { make_cluster_floats(s, st.cluster_copies[segment]); });
  return cluster_view(s, index, st.cluster_copies[segment]);
}

Animation Decoder::decode_all() const {
  Animation a;
  a.frames = frames();
  a.vertices = vertices();
  a.triangles = state_->triangles;
  a.start_frame = state_->header.start_frame;
  a.sample_rate = state_->header.sample_rate;
  a.clips = state_->clips;
  a.attributes = state_->attributes;
  a.parts = state_->parts;
  a.materials = state_->materials;
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  decode_frames(0, a.frames, a.positions.data());
  return a;
}

StreamInfo inspect_stream(const uint8_t* data, size_t size, const DecodeLimits& limits) {
  const std::vector<Section> sections = read_sections(data, size);
  ByteReader head = section_reader(head_section(sections));
  const StreamHeader h = read_stream_header(head, limits, DecodedExtent::kAllFrames);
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
