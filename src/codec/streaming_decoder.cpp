// The segment-at-a-time decoder: the Decoder's pipeline over a section index, with one segment's model held.
#include "cobra/streaming_decoder.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "cobra/error.hpp"
#include "codec/decoded_segment.hpp"
#include "codec/stream_sections.hpp"
#include "common/parallel.hpp"
#include "container/container.hpp"

namespace cobra {
namespace {

// Where a section sits: its 12-byte header at `offset`, then `size` payload bytes.
struct SectionLocation {
  SectionHeader header;
  uint64_t offset = 0;
  std::string name;
};

constexpr uint32_t kNoSegment = UINT32_MAX;

}  // namespace

struct StreamingDecoder::State {
  std::unique_ptr<StreamSource> source;
  DecodeLimits limits;
  StreamPrelude prelude;
  std::vector<std::array<SectionLocation, 2>> segment_sections;  // per segment: BASE, COEF
  uint32_t bases = 0;  // the largest N_B of any segment
  DecodedSegment held;
  SegmentViewCopy held_view;  // for segment(): int16 coefficients as floats, or the clusters' combined model
  std::optional<Decoder::Segment> held_segment;  // the view of `held`, once asked for
  ClusterViewCopy held_clusters;                 // for cluster(): the clusters' coefficients as floats
  uint32_t held_index = kNoSegment;
  int threads = 1;
  uint64_t bytes_read = 0;

  std::vector<uint8_t> read(uint64_t offset, size_t size) {
    std::vector<uint8_t> bytes(size);
    source->read(offset, size, bytes.data());
    bytes_read += size;
    return bytes;
  }

  // The section's header and payload, checksum verified: `have` holds its first bytes if some were read already,
  // the rest comes in one read (one request to a remote source).
  std::vector<uint8_t> complete_section(std::vector<uint8_t> have, const SectionLocation& at) {
    const size_t whole = at.header.header_bytes + size_t(at.header.size), known = std::min(have.size(), whole);
    have.resize(whole);
    source->read(at.offset + known, whole - known, have.data() + known);
    bytes_read += whole - known;
    verify_section(at.header, have.data(), have.data() + at.header.header_bytes, at.name);
    return have;
  }

  static ByteReader payload_reader(const std::vector<uint8_t>& section_bytes, const SectionLocation& at) {
    return ByteReader(section_bytes.data() + at.header.header_bytes, at.header.size, at.name);
  }

  void open();
  void load(uint32_t index);
};

void StreamingDecoder::State::open() {
  const uint64_t size = source->size();
  const std::vector<uint8_t> prefix = read(0, size_t(std::min<uint64_t>(size, kContainerPrefixBytes)));
  check_container_prefix(prefix.data(), prefix.size());

  // The index: every section's header; the head and connectivity in full, of the rest the first bytes (their
  // segment index).
  std::vector<SectionLocation> sections;
  std::vector<std::vector<uint8_t>> probes;
  std::vector<uint8_t> head, connectivity;
  SectionLocation head_at, connectivity_at;
  std::vector<std::pair<SectionLocation, std::vector<uint8_t>>> metadata;
  for (uint64_t offset = kContainerPrefixBytes, ordinal = 0; offset < size; ++ordinal) {
    // The header and the first payload bytes (a segment section's index and basis count) in one read.
    std::vector<uint8_t> start = read(offset, size_t(std::min<uint64_t>(size - offset, kMaxSectionHeaderBytes +
                                                                                      kSegmentPrefixProbe)));
    const SectionHeader header =
        parse_section_header(start.data(), start.size(), "container: section " + std::to_string(ordinal));
    SectionLocation at{header, offset, "section " + std::to_string(ordinal) + " (" + tag_name(header.tag) + ")"};
    const uint64_t left = size - offset - header.header_bytes;
    if (header.size > left)
      throw Error(ErrorCode::kCorrupt, at.name + ": truncated (declares " + std::to_string(header.size) +
                                           " bytes, " + std::to_string(left) + " left)");
    check_tag_known(header.tag);
    if (ordinal == 0) {
      if (header.tag != kHeaderTag) throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
      head = complete_section(std::move(start), at);
      head_at = at;
    } else if (header.tag == kConnectivityTag && connectivity.empty()) {
      connectivity = complete_section(std::move(start), at);
      connectivity_at = at;
    } else if (is_metadata_tag(header.tag)) {
      metadata.emplace_back(at, complete_section(std::move(start), at));
    } else if (header.tag == kBasisTag || header.tag == kCoefficientsTag) {
      const size_t begin = header.header_bytes;
      const size_t probe = std::min<size_t>({header.size, kSegmentPrefixProbe, start.size() - begin});
      probes.emplace_back(start.begin() + begin, start.begin() + begin + probe);
      sections.push_back(at);
    }
    offset += header.header_bytes + header.size;
  }
  if (head.empty()) throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
  if (connectivity.empty()) throw Error(ErrorCode::kCorrupt, "stream has no CONN section (truncated?)");
  prelude = decode_prelude(payload_reader(head, head_at), payload_reader(connectivity, connectivity_at), limits,
                           DecodedExtent::kOneSegment);
  for (const auto& [at, bytes] : metadata) read_metadata(prelude, at.header.tag, payload_reader(bytes, at));

  SegmentSectionMap map(prelude.header);
  bool clustered = false;
  for (size_t i = 0; i < sections.size(); ++i) {
    ByteReader probe(probes[i].data(), probes[i].size(), sections[i].name);
    const uint32_t segment = map.add(sections[i].header.tag, probe, i);
    if (sections[i].header.tag == kBasisTag) {
      read_segment_index(probe, prelude.header);
      // The view's columns: the basis vectors, and with clusters a means column each.
      const SegmentRange& range = prelude.header.segments[segment];
      const uint32_t n = read_basis_count(probe, range, limits), clusters = read_cluster_count(probe, range, n);
      bases = std::max(bases, n + (clusters > 1 ? clusters : 0));
      clustered = clustered || clusters > 1;
    }
  }
  map.check_complete();
  if (!clustered) prelude.half_edges.reset();  // only vertex clusters walk them again (about 1 MB per 10k vertices)
  segment_sections.resize(prelude.header.segments.size());
  for (uint32_t s = 0; s < segment_sections.size(); ++s)
    segment_sections[s] = {sections[map.basis(s)], sections[map.coefficients(s)]};
}

void StreamingDecoder::State::load(uint32_t index) {
  if (held_index == index) return;
  held = DecodedSegment();  // released first: never two models at once
  held_view = SegmentViewCopy();
  held_segment.reset();
  held_clusters = ClusterViewCopy();
  held_index = kNoSegment;
  const auto& [basis_at, coefficients_at] = segment_sections[index];
  const std::vector<uint8_t> basis = complete_section({}, basis_at);
  const std::vector<uint8_t> coefficients = complete_section({}, coefficients_at);
  held = decode_segment(payload_reader(basis, basis_at), payload_reader(coefficients, coefficients_at), index,
                        prelude, limits, DecodedExtent::kOneSegment, threads);
  held_index = index;
}

namespace {

// Errors name the source, as a tool names its input file.
template <typename Work>
auto naming(const StreamSource& source, Work&& work) {
  try {
    return work();
  } catch (const Error& e) {
    if (e.code() == ErrorCode::kIo || e.code() == ErrorCode::kInvalidArgument) throw;  // these name it already
    throw Error(e.code(), source.name() + ": " + e.what());
  }
}

}  // namespace

StreamingDecoder::StreamingDecoder(std::unique_ptr<StreamSource> source, const DecodeLimits& limits)
    : state_(std::make_unique<State>()) {
  if (!source) throw Error(ErrorCode::kInvalidArgument, "StreamingDecoder needs a source");
  state_->source = std::move(source);
  state_->limits = limits;
  naming(*state_->source, [&] { state_->open(); });
}

StreamingDecoder::~StreamingDecoder() = default;
StreamingDecoder::StreamingDecoder(StreamingDecoder&&) noexcept = default;
StreamingDecoder& StreamingDecoder::operator=(StreamingDecoder&&) noexcept = default;

uint32_t StreamingDecoder::frames() const { return state_->prelude.header.frames; }
uint32_t StreamingDecoder::vertices() const { return state_->prelude.header.vertices; }
float StreamingDecoder::start_frame() const { return state_->prelude.header.start_frame; }
float StreamingDecoder::sample_rate() const { return state_->prelude.header.sample_rate; }
const std::vector<Triangle>& StreamingDecoder::triangles() const { return state_->prelude.mesh.triangles; }
const std::vector<Clip>& StreamingDecoder::clips() const { return state_->prelude.clips; }
const VertexAttributes& StreamingDecoder::attributes() const { return state_->prelude.attributes; }
const std::vector<MeshPart>& StreamingDecoder::parts() const { return state_->prelude.parts; }
const std::string& StreamingDecoder::materials() const { return state_->prelude.materials; }
uint32_t StreamingDecoder::bases() const { return state_->bases; }
uint32_t StreamingDecoder::segment_count() const { return uint32_t(state_->prelude.header.segments.size()); }

StreamingDecoder::FrameRange StreamingDecoder::segment_range(uint32_t index) const {
  if (index >= segment_count())
    throw Error(ErrorCode::kInvalidArgument,
                "segment " + std::to_string(index) + " of " + std::to_string(segment_count()));
  const SegmentRange& s = state_->prelude.header.segments[index];
  return {s.first_frame, s.frames};
}

uint32_t StreamingDecoder::segment_of(uint32_t frame) const {
  if (frame >= frames())
    throw Error(ErrorCode::kInvalidArgument, "frame " + std::to_string(frame) + " of " + std::to_string(frames()));
  const auto& segments = state_->prelude.header.segments;
  auto after = std::upper_bound(segments.begin(), segments.end(), frame,
                                [](uint32_t f, const SegmentRange& s) { return f < s.first_frame; });
  return uint32_t(after - segments.begin()) - 1;
}

void StreamingDecoder::decode_frame(uint32_t frame, float* out, uint32_t max_bases) {
  decode_frames(frame, 1, out, max_bases);
}

void StreamingDecoder::decode_frames(uint32_t first, uint32_t count, float* out, uint32_t max_bases) {
  if (uint64_t(first) + count > frames())
    throw Error(ErrorCode::kInvalidArgument, "frames " + std::to_string(first) + ".." +
                                                 std::to_string(uint64_t(first) + count) + " of " +
                                                 std::to_string(frames()));
  if (count == 0) return;
  const size_t frame_values = size_t(vertices()) * 3;
  for (uint32_t s = segment_of(first); s < segment_count(); ++s) {
    const SegmentRange range = state_->prelude.header.segments[s];
    const uint32_t begin = std::max(first, range.first_frame);
    const uint32_t end = std::min(first + count, range.first_frame + range.frames);
    if (begin >= end) break;
    naming(*state_->source, [&] { state_->load(s); });
    reconstruct_segment(state_->held, vertices(), begin - range.first_frame, end - begin, max_bases,
                        out + size_t(begin - first) * frame_values, state_->threads);
  }
}

Decoder::Segment StreamingDecoder::segment(uint32_t index) {
  segment_range(index);  // checks the index
  naming(*state_->source, [&] { state_->load(index); });
  State& st = *state_;
  if (!st.held_segment) st.held_segment = segment_view(st.held, vertices(), st.held_view);
  return *st.held_segment;
}

uint32_t StreamingDecoder::preview_columns(uint32_t index, uint32_t max_bases) {
  segment_range(index);  // checks the index
  naming(*state_->source, [&] { state_->load(index); });
  return state_->held.preview_columns(max_bases);
}

uint32_t StreamingDecoder::cluster_count(uint32_t index) {
  segment_range(index);  // checks the index
  naming(*state_->source, [&] { state_->load(index); });
  return uint32_t(state_->held.clusters.size());
}

Decoder::Cluster StreamingDecoder::cluster(uint32_t index, uint32_t cluster) {
  cluster_count(index);  // checks the index and loads the segment
  State& st = *state_;
  check_cluster_index(st.held, index, cluster);
  if (st.held_clusters.coefficients.empty()) make_cluster_floats(st.held, st.held_clusters);
  return cluster_view(st.held, cluster, st.held_clusters);
}

void StreamingDecoder::set_threads(int threads) { state_->threads = resolve_thread_count(std::max(threads, 0)); }

size_t StreamingDecoder::resident_bytes() const {
  const State& st = *state_;
  const TraversalPlan& plan = st.prelude.plan;
  size_t bytes = plan_bytes(plan) + st.segment_sections.size() * sizeof(st.segment_sections[0]) +
                 st.prelude.header.segments.size() * sizeof(SegmentRange);
  const Connectivity& mesh = st.prelude.mesh;  // the output triangles among it
  bytes += (mesh.point_triangles.size() + mesh.triangles.size()) * sizeof(Triangle) +
           (mesh.point_vertex.size() + mesh.unreferenced.size()) * 4;
  if (st.prelude.half_edges) bytes += st.prelude.half_edges->bytes();  // what a segment's clusters walk over
  bytes += st.held.bytes() + size_t(st.held_view.basis.size() + st.held_view.means.size()) * sizeof(float) +
           st.held_view.coefficients.size() * sizeof(float);
  for (const std::vector<float>& floats : st.held_clusters.scratch) bytes += floats.size() * sizeof(float);
  return bytes;
}

uint64_t StreamingDecoder::bytes_read() const { return state_->bytes_read; }

}  // namespace cobra
