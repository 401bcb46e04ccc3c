// join_streams: sections of several streams of one mesh into one stream, in the order the encoder writes them.
#include "cobra/join.hpp"

#include "cobra/error.hpp"
#include "codec/clip_table.hpp"
#include "codec/stream_header.hpp"
#include "codec/stream_sections.hpp"
#include "container/container.hpp"

namespace cobra {
namespace {

// What the join needs of one stream.
struct Parsed {
  StreamHeader header;
  std::vector<Clip> clips;
  std::vector<std::pair<SectionTag, std::vector<uint8_t>>> mesh;      // CONN and the static sections, in order
  std::vector<std::pair<SectionTag, std::vector<uint8_t>>> segments;  // BASE and COEF, in order
};

Parsed parse(const std::vector<uint8_t>& stream) {
  Parsed p;
  const std::vector<Section> sections = read_sections(stream.data(), stream.size());
  if (sections.empty() || sections.front().tag != kHeaderTag)
    throw Error(ErrorCode::kCorrupt, "stream does not start with a HEAD section");
  DecodeLimits unlimited;
  unlimited.max_frames = unlimited.max_vertices = unlimited.max_triangles = unlimited.max_output_values = UINT64_MAX;
  ByteReader head(sections.front().payload, sections.front().size, "section HEAD");
  p.header = read_stream_header(head, unlimited, DecodedExtent::kOneSegment);
  for (size_t i = 1; i < sections.size(); ++i) {
    const Section& s = sections[i];
    check_tag_known(s.tag);
    std::vector<uint8_t> payload(s.payload, s.payload + s.size);
    if (s.tag == kClipsTag) {
      p.clips = read_clip_table(ByteReader(s.payload, s.size, "section clip"), p.header.frames);
    } else if (s.tag == kBasisTag || s.tag == kCoefficientsTag) {
      p.segments.push_back({s.tag, std::move(payload)});
    } else if (s.tag == kConnectivityTag || is_metadata_tag(s.tag)) {
      p.mesh.push_back({s.tag, std::move(payload)});
    }  // other optional sections: not this decoder's to join
  }
  if (p.segments.size() != 2 * p.header.segments.size())
    throw Error(ErrorCode::kCorrupt, "stream has " + std::to_string(p.segments.size()) + " segment sections for " +
                                         std::to_string(p.header.segments.size()) + " segments");
  return p;
}

// A BASE or COEF payload with its leading segment index replaced.
std::vector<uint8_t> renumbered(const std::vector<uint8_t>& payload, uint64_t offset, uint64_t segments) {
  ByteReader in(payload.data(), payload.size(), "segment section");
  const uint64_t index = in.get_count(segments - 1, "segment index");
  ByteWriter out;
  out.put_varint(index + offset);
  out.put_bytes(in.cursor(), in.remaining());
  return out.take();
}

}  // namespace

std::vector<uint8_t> join_streams(const std::vector<std::vector<uint8_t>>& streams) {
  if (streams.empty()) throw Error(ErrorCode::kInvalidArgument, "no streams to join");
  std::vector<Parsed> parsed;
  for (size_t i = 0; i < streams.size(); ++i) {
    try {
      parsed.push_back(parse(streams[i]));
    } catch (const Error& e) {
      throw Error(e.code(), "stream " + std::to_string(i) + ": " + e.what());
    }
    const Parsed& p = parsed.back();
    const Parsed& first = parsed.front();
    auto differs = [&](const std::string& what) {
      throw Error(ErrorCode::kInvalidArgument,
                  "stream " + std::to_string(i) + " is of another mesh: its " + what + " differ from stream 0's");
    };
    if (p.header.vertices != first.header.vertices) differs("vertices");
    if (p.header.triangles != first.header.triangles) differs("triangles");
    if (p.mesh != first.mesh) differs("connectivity, attributes, parts or materials");
  }

  StreamHeader header = parsed.front().header;
  header.frames = 0;
  header.segments.clear();
  std::vector<Clip> clips;
  std::vector<std::pair<SectionTag, std::vector<uint8_t>>> segments;
  for (const Parsed& p : parsed) {
    const uint64_t frame_offset = header.frames, segment_offset = header.segments.size();
    if (frame_offset + p.header.frames > UINT32_MAX) throw Error(ErrorCode::kInvalidArgument, "the joined stream has too many frames");
    for (const SegmentRange& s : p.header.segments) header.segments.push_back({uint32_t(s.first_frame + frame_offset), s.frames});
    for (const auto& [tag, payload] : p.segments)
      segments.push_back({tag, renumbered(payload, segment_offset, p.header.segments.size())});
    for (Clip c : p.clips) {
      c.first_frame += uint32_t(frame_offset);
      // A clip cut where one stream ends and the next begins comes back whole.
      if (!clips.empty() && c.first_frame == frame_offset && clips.back().name == c.name &&
          clips.back().frame_rate == c.frame_rate && clips.back().first_frame + clips.back().frames == c.first_frame) {
        clips.back().frames += c.frames;
      } else {
        clips.push_back(std::move(c));
      }
    }
    header.frames += p.header.frames;
  }
  if (const std::string problem = clip_table_problem(clips, header.frames); !problem.empty())
    throw Error(ErrorCode::kInvalidArgument, "the joined clip table is not valid: " + problem);

  // In the encoder's order: HEAD, CONN, clip, the static sections, then each segment's BASE and COEF.
  ContainerWriter out;
  out.add(kHeaderTag, write_stream_header(header));
  const auto& mesh = parsed.front().mesh;
  for (const auto& [tag, payload] : mesh)
    if (tag == kConnectivityTag) out.add(tag, payload);
  if (!clips.empty()) out.add(kClipsTag, write_clip_table(clips));
  for (const auto& [tag, payload] : mesh)
    if (tag != kConnectivityTag) out.add(tag, payload);
  for (const auto& [tag, payload] : segments) out.add(tag, payload);
  return out.finish();
}

}  // namespace cobra
