#include "bad_streams.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cobra/cobra.hpp"
#include "codec/clip_table.hpp"
#include "codec/mesh_parts.hpp"
#include "codec/stream_header.hpp"
#include "common/byte_stream.hpp"
#include "container/container.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

// ---- streams: a valid one, taken apart into sections and put back together with fresh checksums ----

struct Parts {
  std::vector<std::pair<SectionTag, std::vector<uint8_t>>> sections;

  static Parts of(const std::vector<uint8_t>& stream) {
    Parts p;
    for (const Section& s : read_sections(stream.data(), stream.size()))
      p.sections.push_back({s.tag, std::vector<uint8_t>(s.payload, s.payload + s.size)});
    return p;
  }
  std::vector<uint8_t>& payload(const SectionTag& tag) {
    for (auto& s : sections)
      if (s.first == tag) return s.second;
    throw std::logic_error("no such section");
  }
  void remove(const SectionTag& tag) {
    sections.erase(std::remove_if(sections.begin(), sections.end(), [&](auto& s) { return s.first == tag; }),
                   sections.end());
  }
  std::vector<uint8_t> bytes() const {
    ContainerWriter w;
    for (const auto& s : sections) w.add(s.first, s.second);
    return w.finish();
  }
};

const std::vector<uint8_t>& valid_stream() {
  static const std::vector<uint8_t> stream = [] {
    procedural::SheetOptions o;
    o.columns = 6, o.rows = 5, o.frames = 8;
    return encode(procedural::make_sheet_animation(o), EncodeOptions());
  }();
  return stream;
}

StreamHeader valid_header() {
  Parts p = Parts::of(valid_stream());
  std::vector<uint8_t>& head = p.payload(kHeaderTag);
  ByteReader in(head.data(), head.size(), "HEAD");
  return read_stream_header(in, DecodeLimits(), DecodedExtent::kAllFrames);
}

std::vector<uint8_t> with_header(const std::function<void(StreamHeader&)>& change) {
  Parts p = Parts::of(valid_stream());
  StreamHeader h = valid_header();
  change(h);
  p.payload(kHeaderTag) = write_stream_header(h);
  return p.bytes();
}

std::vector<uint8_t> with_parts(const std::function<void(Parts&)>& change) {
  Parts p = Parts::of(valid_stream());
  change(p);
  return p.bytes();
}

std::vector<uint8_t> flipped(size_t byte_from_end_of_section, const SectionTag& tag) {
  // Flip a payload byte of the given section without fixing its checksum.
  std::vector<uint8_t> s = valid_stream();
  for (const Section& sec : read_sections(s.data(), s.size()))
    if (sec.tag == tag) {
      size_t at = size_t(sec.payload - s.data()) + sec.size - 1 - byte_from_end_of_section;
      s[at] ^= 0x10;
      return s;
    }
  throw std::logic_error("no such section");
}

// Rewrites BASE's leading varints (segment, N_B).
std::vector<uint8_t> with_basis_fields(uint64_t segment, uint64_t bases) {
  return with_parts([&](Parts& p) {
    std::vector<uint8_t>& payload = p.payload(kBasisTag);
    ByteReader in(payload.data(), payload.size(), "x");
    in.get_varint();
    in.get_varint();
    ByteWriter out;
    out.put_varint(segment);
    out.put_varint(bases);
    out.put_bytes(in.cursor(), in.remaining());
    payload = out.take();
  });
}

// Rewrites COEF's segment index and its (first cluster's) f32 step.
std::vector<uint8_t> with_coefficient_fields(uint64_t segment, float step) {
  return with_parts([&](Parts& p) {
    std::vector<uint8_t>& payload = p.payload(kCoefficientsTag);
    ByteReader in(payload.data(), payload.size(), "x");
    in.get_varint();
    in.get_f32();
    ByteWriter out;
    out.put_varint(segment);
    out.put_f32(step);
    out.put_bytes(in.cursor(), in.remaining());
    payload = out.take();
  });
}

// Rewrites BASE's COBRA constants (f32 k, q, a) and, when given, the last byte of the packed predictor orders.
std::vector<uint8_t> with_basis_law(float k, float q, float a, int last_orders_byte = -1) {
  return with_parts([&](Parts& p) {
    std::vector<uint8_t>& payload = p.payload(kBasisTag);
    ByteReader in(payload.data(), payload.size(), "x");
    uint64_t segment = in.get_varint(), bases = in.get_varint(), clusters = in.get_varint();
    const uint8_t method = in.get_u8();
    in.get_f32(), in.get_f32(), in.get_f32();
    const float means_step = in.get_f32();
    const size_t order_bytes = size_t(bases + 1 + 3) / 4;
    const uint8_t* first_order = in.get_bytes(order_bytes);
    std::vector<uint8_t> orders(first_order, first_order + order_bytes);
    if (last_orders_byte >= 0) orders.back() = uint8_t(last_orders_byte);
    ByteWriter out;
    out.put_varint(segment);
    out.put_varint(bases);
    out.put_varint(clusters);
    out.put_u8(method);
    out.put_f32(k), out.put_f32(q), out.put_f32(a), out.put_f32(means_step);
    out.put_bytes(orders);
    out.put_bytes(in.cursor(), in.remaining());
    payload = out.take();
  });
}

// The same sheet in two vertex clusters (BASE: index, N_B, cluster count, labels, then a basis per cluster),
// its BASE rebuilt by `change` from its fields and the bytes after the cluster count.
std::vector<uint8_t> with_clustered_basis(
    const std::function<void(ByteWriter&, uint64_t segment, uint64_t bases, uint64_t clusters, ByteReader& rest)>&
        change) {
  static const std::vector<uint8_t> stream = [] {
    procedural::SheetOptions o;
    o.columns = 6, o.rows = 5, o.frames = 8;
    EncodeOptions two;
    two.clusters = 2;
    return encode(procedural::make_sheet_animation(o), two);
  }();
  Parts p = Parts::of(stream);
  std::vector<uint8_t>& payload = p.payload(kBasisTag);
  ByteReader in(payload.data(), payload.size(), "x");
  const uint64_t segment = in.get_varint(), bases = in.get_varint(), clusters = in.get_varint();
  if (clusters != 2) throw std::logic_error("the clustered stream has no clusters");
  ByteWriter out;
  change(out, segment, bases, clusters, in);
  payload = out.take();
  return p.bytes();
}

void as_they_were(ByteWriter& out, uint64_t segment, uint64_t bases, uint64_t clusters, ByteReader& rest) {
  out.put_varint(segment), out.put_varint(bases), out.put_varint(clusters);
  out.put_bytes(rest.cursor(), rest.remaining());
}

std::vector<uint8_t> with_draco_byte_changed() {
  return with_parts([](Parts& p) {
    std::vector<uint8_t>& c = p.payload(kConnectivityTag);
    c[c.size() / 3] ^= 0x5a;  // inside the edgebreaker blob or the map; checksum recomputed: only decoding can tell
  });
}


}  // namespace

const std::vector<StreamCase>& stream_cases() {
  static const std::vector<StreamCase> cases = {
      {"Empty", [] { return std::vector<uint8_t>(); }, ErrorCode::kNotCobra},
      {"MagicOnlyPart", [] { return std::vector<uint8_t>(kMagic.begin(), kMagic.begin() + 7); }, ErrorCode::kNotCobra},
      {"WrongMagic", [] { auto s = valid_stream(); s[2] ^= 1; return s; }, ErrorCode::kNotCobra},
      {"TextModeDamage", [] { auto s = valid_stream(); s.erase(s.begin() + 4); return s; }, ErrorCode::kNotCobra},
      {"NewerVersion", [] { auto s = valid_stream(); s[8] = uint8_t(kFormatVersion + 1); return s; },
       ErrorCode::kUnsupportedVersion},
      {"VersionOne", [] { auto s = valid_stream(); s[8] = 1; return s; }, ErrorCode::kUnsupportedVersion},
      {"VersionSeven",  // (a u32 version then: its low byte is where format 8's u8 is)
       [] {
         auto s = valid_stream();
         const uint8_t seven[] = {7, 0, 0, 0};
         s.erase(s.begin() + 8);
         s.insert(s.begin() + 8, std::begin(seven), std::end(seven));
         return s;
       },
       ErrorCode::kUnsupportedVersion},
      {"VersionZero", [] { auto s = valid_stream(); s[8] = 0; return s; }, ErrorCode::kUnsupportedVersion},
      {"NoSections", [] { auto s = valid_stream(); s.resize(kContainerPrefixBytes); return s; }, ErrorCode::kCorrupt},
      {"TruncatedSectionHeader", [] { auto s = valid_stream(); s.resize(17); return s; }, ErrorCode::kCorrupt},
      {"TruncatedPayload", [] { auto s = valid_stream(); s.resize(s.size() - 1); return s; }, ErrorCode::kCorrupt},
      {"TrailingGarbage", [] { auto s = valid_stream(); s.push_back(0); return s; }, ErrorCode::kCorrupt},
      {"LengthTooLong",
       [] {
         auto s = valid_stream();
         s[kContainerPrefixBytes + 4] = 0xff, s[kContainerPrefixBytes + 5] = 0x7f;  // HEAD's varint length
         return s;
       },
       ErrorCode::kCorrupt},
      {"LengthAbove4GiB",
       [] {
         auto s = valid_stream();
         for (size_t i = 0; i < 4; ++i) s[kContainerPrefixBytes + 4 + i] = 0xff;
         s[kContainerPrefixBytes + 8] = 0x1f;  // 2^35 - 1
         return s;
       },
       ErrorCode::kCorrupt},
      {"FlippedHeaderBit", [] { return flipped(0, kHeaderTag); }, ErrorCode::kCorrupt},
      {"FlippedConnectivityBit", [] { return flipped(3, kConnectivityTag); }, ErrorCode::kCorrupt},
      {"FlippedBasisBit", [] { return flipped(5, kBasisTag); }, ErrorCode::kCorrupt},
      {"FlippedCoefficientBit", [] { return flipped(2, kCoefficientsTag); }, ErrorCode::kCorrupt},
      {"MissingConnectivity", [] { return with_parts([](Parts& p) { p.remove(kConnectivityTag); }); }, ErrorCode::kCorrupt},
      {"MissingBasis", [] { return with_parts([](Parts& p) { p.remove(kBasisTag); }); }, ErrorCode::kCorrupt},
      {"MissingCoefficients", [] { return with_parts([](Parts& p) { p.remove(kCoefficientsTag); }); }, ErrorCode::kCorrupt},
      {"HeaderNotFirst", [] { return with_parts([](Parts& p) { std::swap(p.sections[0], p.sections[1]); }); },
       ErrorCode::kCorrupt},
      {"DuplicateBasis",
       [] { return with_parts([](Parts& p) { p.sections.push_back({kBasisTag, p.payload(kBasisTag)}); }); },
       ErrorCode::kCorrupt},
      {"UnknownRequiredSection",
       [] { return with_parts([](Parts& p) { p.sections.push_back({{'X', 'T', 'R', 'A'}, {1, 2, 3}}); }); },
       ErrorCode::kUnsupportedVersion},
      {"UnknownOptionalSectionIsSkipped",
       [] { return with_parts([](Parts& p) { p.sections.push_back({{'x', 't', 'r', 'a'}, {1, 2, 3}}); }); },
       ErrorCode::kOk},
      {"FramesAboveLimit", [] { return with_header([](StreamHeader& h) { h.frames = (1u << 20) + 1; }); },
       ErrorCode::kLimit},
      {"VerticesAboveLimit", [] { return with_header([](StreamHeader& h) { h.vertices = (1u << 26) + 1; }); },
       ErrorCode::kLimit},
      {"OutputAboveLimit",
       [] { return with_header([](StreamHeader& h) { h.frames = 1u << 20, h.vertices = 1u << 20; }); },
       ErrorCode::kLimit, ErrorCode::kCorrupt},
      {"TrianglesAboveLimit", [] { return with_header([](StreamHeader& h) { h.triangles = (1u << 27) + 1; }); },
       ErrorCode::kLimit},
      {"ZeroFrames", [] { return with_header([](StreamHeader& h) { h.frames = 0; h.segments.clear(); }); },
       ErrorCode::kCorrupt},
      {"SegmentOfNoFrames",
       [] { return with_header([](StreamHeader& h) { h.segments.insert(h.segments.begin(), SegmentRange{0, 0}); }); },
       ErrorCode::kCorrupt},
      {"SegmentsBeyondTheFrames",
       [] { return with_header([](StreamHeader& h) { h.segments.push_back({h.frames, 1}); }); }, ErrorCode::kCorrupt},
      {"UnknownHeaderFlags",
       [] {
         return with_parts([](Parts& p) {
           std::vector<uint8_t>& head = p.payload(kHeaderTag);
           ByteReader in(head.data(), head.size(), "x");
           for (int i = 0; i < 3; ++i) in.get_varint();
           head[in.position()] |= 4;
         });
       },
       ErrorCode::kCorrupt},
      {"NoSegments", [] { return with_header([](StreamHeader& h) { h.segments.clear(); }); }, ErrorCode::kCorrupt},
      {"TriangleCountDisagrees", [] { return with_header([](StreamHeader& h) { h.triangles += 1; }); },
       ErrorCode::kCorrupt},
      {"VertexCountDisagrees", [] { return with_header([](StreamHeader& h) { h.vertices -= 1; }); },
       ErrorCode::kCorrupt},
      {"HeaderTrailingBytes",
       [] { return with_parts([](Parts& p) { p.payload(kHeaderTag).push_back(0); }); }, ErrorCode::kCorrupt},
      {"BasisSegmentOutOfRange", [] { return with_basis_fields(1, Decoder(valid_stream()).bases()); },
       ErrorCode::kCorrupt},
      {"BasisCountAboveThreeF", [] { return with_basis_fields(0, 25); }, ErrorCode::kCorrupt},
      {"CoefficientSegmentOutOfRange", [] { return with_coefficient_fields(1, 0.01f); }, ErrorCode::kCorrupt},
      {"ValidCoefficientFieldsAreRead", [] { return with_coefficient_fields(0, 0.01f); }, ErrorCode::kOk},
      {"NegativeCoefficientStep", [] { return with_coefficient_fields(0, -1); }, ErrorCode::kCorrupt},
      {"NaNCoefficientStep", [] { return with_coefficient_fields(0, std::nanf("")); }, ErrorCode::kCorrupt},
      {"NegativeBasisSteps", [] { return with_basis_law(-1, 1, 0); }, ErrorCode::kCorrupt},
      {"InfiniteBasisSteps", [] { return with_basis_law(INFINITY, 1, 0); }, ErrorCode::kCorrupt},
      {"ValidBasisLawIsRead", [] { return with_basis_law(1e-3f, 1, 1e-4f); }, ErrorCode::kOk},
      {"PredictorOrdersUnusedBitsSet", [] { return with_basis_law(1e-3f, 1, 1e-4f, 0xff); }, ErrorCode::kCorrupt},
      {"ConnectivityContentDamaged", with_draco_byte_changed, ErrorCode::kCorrupt},
      {"UnknownBasisMethod",
       [] {
         return with_parts([](Parts& p) {
           std::vector<uint8_t>& b = p.payload(kBasisTag);
           b[3] = 9;  // after the one-byte segment index, basis count and cluster count
         });
       },
       ErrorCode::kCorrupt},
      {"UnknownConnectivityMethod",
       [] { return with_parts([](Parts& p) { p.payload(kConnectivityTag)[0] = 7; }); }, ErrorCode::kCorrupt},
      {"ClipBeyondTheFrames",
       [] { return with_parts([](Parts& p) { p.sections.push_back({kClipsTag, write_clip_table({{"a", 5, 4, 30}})}); }); },
       ErrorCode::kCorrupt},
      {"ClipsOverlapping",
       [] {
         return with_parts([](Parts& p) {
           p.sections.push_back({kClipsTag, write_clip_table({{"a", 0, 5, 30}, {"b", 4, 4, 30}})});
         });
       },
       ErrorCode::kCorrupt},
      {"SecondClipTable",
       [] {
         return with_parts([](Parts& p) {
           p.sections.push_back({kClipsTag, write_clip_table({{"a", 0, 8, 30}})});
           p.sections.push_back({kClipsTag, write_clip_table({{"a", 0, 8, 30}})});
         });
       },
       ErrorCode::kCorrupt},
      {"ClipTableTruncated",
       [] {
         return with_parts([](Parts& p) {
           std::vector<uint8_t> table = write_clip_table({{"walk", 0, 8, 30}});
           table.resize(table.size() - 2);
           p.sections.push_back({kClipsTag, table});
         });
       },
       ErrorCode::kCorrupt},
      {"ValidClipTableIsRead",
       [] { return with_parts([](Parts& p) { p.sections.push_back({kClipsTag, write_clip_table({{"a", 0, 8, 30}})}); }); },
       ErrorCode::kOk},
      {"AttributesNotDraco",
       [] {
         return with_parts([](Parts& p) {
           ByteWriter w;
           w.put_varint(1), w.put_u8(0), w.put_blob({1, 2, 3, 4, 5, 6, 7, 8}), w.put_varint(0);
           p.sections.push_back({kAttributesTag, w.take()});
         });
       },
       ErrorCode::kCorrupt},
      {"AttributesUnknownFlags",
       [] {
         return with_parts([](Parts& p) {
           ByteWriter w;
           w.put_varint(0), w.put_u8(9), w.put_blob({}), w.put_varint(0);
           p.sections.push_back({kAttributesTag, w.take()});
         });
       },
       ErrorCode::kCorrupt},
      {"PartsOverlapping",
       [] {
         return with_parts([](Parts& p) {
           p.sections.push_back({kPartsTag, write_mesh_parts({{"a", 0, 20, -1, 0}, {"b", 10, 10, -1, 0}})});
         });
       },
       ErrorCode::kCorrupt},
      {"PartBeyondTheVertices",
       [] { return with_parts([](Parts& p) { p.sections.push_back({kPartsTag, write_mesh_parts({{"a", 25, 6, 0, 0}})}); }); },
       ErrorCode::kCorrupt},
      {"ClusteredStreamIsValid", [] { return with_clustered_basis(as_they_were); }, ErrorCode::kOk},
      {"NoClusters",
       [] {
         return with_clustered_basis([](ByteWriter& out, uint64_t segment, uint64_t bases, uint64_t, ByteReader& rest) {
           as_they_were(out, segment, bases, 0, rest);
         });
       },
       ErrorCode::kCorrupt},
      {"TooManyClusters",
       [] {
         return with_clustered_basis([](ByteWriter& out, uint64_t segment, uint64_t bases, uint64_t, ByteReader& rest) {
           as_they_were(out, segment, bases, 65, rest);
         });
       },
       ErrorCode::kCorrupt},
      {"ClusterBasisCountsFallShort",
       [] {
         return with_clustered_basis([](ByteWriter& out, uint64_t segment, uint64_t bases, uint64_t clusters,
                                        ByteReader& rest) { as_they_were(out, segment, bases + 1, clusters, rest); });
       },
       ErrorCode::kCorrupt},
      {"ClusterLabelsCutShort",
       [] {
         return with_clustered_basis([](ByteWriter& out, uint64_t segment, uint64_t bases, uint64_t clusters,
                                        ByteReader& rest) {
           out.put_varint(segment), out.put_varint(bases), out.put_varint(clusters);
           ByteReader labels = rest.get_blob("labels");
           out.put_blob(std::vector<uint8_t>(labels.cursor(), labels.cursor() + labels.remaining() / 2));
           out.put_bytes(rest.cursor(), rest.remaining());
         });
       },
       ErrorCode::kCorrupt},
      {"ClustersWhereThereAreNone",
       [] {
         return with_parts([](Parts& p) {
           std::vector<uint8_t>& payload = p.payload(kBasisTag);
           ByteReader in(payload.data(), payload.size(), "x");
           const uint64_t segment = in.get_varint(), bases = in.get_varint();
           in.get_varint();
           ByteWriter out;
           out.put_varint(segment), out.put_varint(bases), out.put_varint(2);
           out.put_bytes(in.cursor(), in.remaining());
           payload = out.take();
         });
       },
       ErrorCode::kCorrupt},
      {"EmptyCoefficientPayload",
       [] { return with_parts([](Parts& p) { p.payload(kCoefficientsTag).clear(); }); }, ErrorCode::kCorrupt},
  };
  return cases;
}

}  // namespace cobra
