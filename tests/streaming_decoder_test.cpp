// The segment-at-a-time decoder: the Decoder's floats, one segment held, only that segment's sections read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cobra/cobra.h"
#include "cobra/cobra.hpp"
#include "container/container.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

struct SegmentedStream {
  Animation input;
  std::vector<uint8_t> bytes;
};

// 150 frames in segments of about 40: four segments.
const SegmentedStream& segmented_stream() {
  static const SegmentedStream s = [] {
    SegmentedStream made;
    made.input = procedural::make_sheet_animation({18, 14, 150});
    EncodeOptions o;
    o.segment_frames = 40;
    made.bytes = encode(made.input, o);
    return made;
  }();
  return s;
}

std::unique_ptr<StreamSource> memory_source(const std::vector<uint8_t>& bytes) {
  return stream_in_memory(bytes.data(), bytes.size(), "test.cobra");
}

// Stream bytes of segment `index`'s two sections, headers included, from the container itself.
uint64_t segment_section_bytes(const std::vector<uint8_t>& stream, uint32_t index) {
  uint64_t bytes = 0;
  for (const Section& s : read_sections(stream.data(), stream.size()))
    if ((s.tag == kBasisTag || s.tag == kCoefficientsTag) && s.size > 0 && s.payload[0] == index)
      bytes += section_header_bytes(s.size) + s.size;
  return bytes;
}

TEST(StreamingDecoder, FramesEqualTheDecodersInAnyOrder) {
  const SegmentedStream& s = segmented_stream();
  Decoder whole(s.bytes);
  StreamingDecoder streaming(memory_source(s.bytes));
  ASSERT_EQ(streaming.segment_count(), 4u);
  EXPECT_EQ(streaming.frames(), whole.frames());
  EXPECT_EQ(streaming.vertices(), whole.vertices());
  EXPECT_EQ(streaming.bases(), whole.bases());
  EXPECT_EQ(streaming.triangles(), whole.triangles());
  const Animation all = whole.decode_all();
  const size_t frame_values = size_t(all.vertices) * 3;
  std::vector<float> frame(frame_values);
  for (uint32_t f : {149u, 0u, 80u, 39u, 40u, 120u, 119u, 1u}) {
    streaming.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.vertex(f, 0))) << "frame " << f;
  }
  // A range across three segments, and a coarse preview.
  std::vector<float> range(70 * frame_values), expected(70 * frame_values);
  streaming.decode_frames(30, 70, range.data());
  EXPECT_TRUE(std::equal(range.begin(), range.end(), all.vertex(30, 0)));
  streaming.decode_frames(30, 70, range.data(), 2);
  whole.decode_frames(30, 70, expected.data(), 2);
  EXPECT_EQ(range, expected);
  for (uint32_t i = 0; i < 4; ++i) {
    const StreamingDecoder::FrameRange r = streaming.segment_range(i);
    EXPECT_EQ(r.first_frame, whole.segment(i).first_frame);
    EXPECT_EQ(streaming.segment_of(r.first_frame), i);
    EXPECT_EQ(streaming.segment_of(r.first_frame + r.frames - 1), i);
  }
}

TEST(StreamingDecoder, HoldsOneSegmentAndReadsOnlyItsSections) {
  const SegmentedStream& s = segmented_stream();
  StreamingDecoder streaming(memory_source(s.bytes));
  const uint64_t opened_read = streaming.bytes_read();
  const size_t opened_resident = streaming.resident_bytes();
  // Opening reads the head, the connectivity and a prefix of each segment section, not the segments: each of the
  // ten sections' first read is its header and 20 bytes, which may reach into the next.
  uint64_t segments_bytes = 0;
  for (uint32_t i = 0; i < 4; ++i) segments_bytes += segment_section_bytes(s.bytes, i);
  EXPECT_LE(opened_read, s.bytes.size() - segments_bytes + 10 * (kMaxSectionHeaderBytes + 20));

  std::vector<float> frame(size_t(streaming.vertices()) * 3);
  for (uint32_t index : {2u, 0u, 3u}) {
    const uint64_t before = streaming.bytes_read();
    streaming.decode_frame(streaming.segment_range(index).first_frame + 3, frame.data());
    EXPECT_EQ(streaming.bytes_read() - before, segment_section_bytes(s.bytes, index)) << "segment " << index;
    const size_t decoding_resident = streaming.resident_bytes();
    const Decoder::Segment held = streaming.segment(index);
    const size_t coefficients = size_t(held.bases) * streaming.vertices();
    const bool narrow = std::all_of(held.coefficients, held.coefficients + coefficients,
                                    [](float c) { return std::fabs(c) <= 32767; });
    // One model: basis and means in float, the coefficients in int16 when they fit (else float).
    const size_t model_bytes =
        4 * (size_t(3) * held.frames * held.bases + size_t(3) * held.frames) + (narrow ? 2 : 4) * coefficients;
    EXPECT_EQ(decoding_resident, opened_resident + model_bytes) << "segment " << index;
    // segment() adds the float copy of int16 coefficients that renderers are handed.
    EXPECT_EQ(streaming.resident_bytes(), decoding_resident + (narrow ? 4 * coefficients : 0)) << "segment " << index;
  }
  // Frames of the held segment cost no reads.
  const uint64_t before = streaming.bytes_read();
  streaming.decode_frame(streaming.segment_range(3).first_frame, frame.data());
  EXPECT_EQ(streaming.bytes_read(), before);
}

TEST(StreamingDecoder, CorruptSegmentIsReportedWhenLoadedNamingTheSource) {
  const SegmentedStream& s = segmented_stream();
  std::vector<uint8_t> bad = s.bytes;
  // Flip a byte inside segment 2's COEF payload.
  for (const Section& sec : read_sections(s.bytes.data(), s.bytes.size()))
    if (sec.tag == kCoefficientsTag && sec.payload[0] == 2) bad[size_t(sec.payload - s.bytes.data()) + sec.size / 2] ^= 0x40;
  StreamingDecoder streaming(memory_source(bad));
  std::vector<float> frame(size_t(streaming.vertices()) * 3);
  EXPECT_NO_THROW(streaming.decode_frame(0, frame.data()));
  try {
    streaming.decode_frame(streaming.segment_range(2).first_frame, frame.data());
    FAIL() << "a corrupt segment decoded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCorrupt);
    EXPECT_NE(std::string(e.what()).find("test.cobra"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("COEF"), std::string::npos) << e.what();
  }
  // The decoder is still usable on the intact segments.
  streaming.decode_frame(streaming.segment_range(3).first_frame, frame.data());
  EXPECT_TRUE(std::equal(frame.begin(), frame.end(),
                         Decoder(s.bytes).decode_all().vertex(streaming.segment_range(3).first_frame, 0)));
}

TEST(StreamingDecoder, RefusesTruncatedAndForeignStreams) {
  const SegmentedStream& s = segmented_stream();
  for (size_t cut : {size_t(0), size_t(5), size_t(12), size_t(30), s.bytes.size() / 2, s.bytes.size() - 1}) {
    std::vector<uint8_t> truncated(s.bytes.begin(), s.bytes.begin() + cut);
    try {
      StreamingDecoder streaming(memory_source(truncated));
      FAIL() << "a stream cut at " << cut << " opened";
    } catch (const Error& e) {
      EXPECT_TRUE(e.code() == ErrorCode::kCorrupt || e.code() == ErrorCode::kNotCobra) << e.what();
      EXPECT_NE(std::string(e.what()).find("test.cobra"), std::string::npos) << e.what();
    }
  }
  // A stream that names a segment twice.
  std::vector<uint8_t> doubled = s.bytes;
  const std::vector<Section> sections = read_sections(s.bytes.data(), s.bytes.size());
  const Section& last = sections.back();
  const size_t last_begin = size_t(last.payload - s.bytes.data()) - section_header_bytes(last.size);
  doubled.insert(doubled.end(), s.bytes.begin() + last_begin, s.bytes.end());
  EXPECT_THROW(StreamingDecoder(memory_source(doubled)), Error);
}

TEST(StreamingDecoder, ReadsFilesAndRefusesMissingOnes) {
  const SegmentedStream& s = segmented_stream();
  TempDir dir;
  write_file_atomically(dir / "clip.cobra", s.bytes);
  StreamingDecoder streaming(open_stream_file(dir / "clip.cobra"));
  std::vector<float> frame(size_t(streaming.vertices()) * 3);
  streaming.decode_frame(77, frame.data());
  EXPECT_TRUE(std::equal(frame.begin(), frame.end(), Decoder(s.bytes).decode_all().vertex(77, 0)));
  try {
    open_stream_file(dir / "missing.cobra");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("missing.cobra"), std::string::npos);
  }
}

struct Bytes {
  const std::vector<uint8_t>* bytes;
  int reads = 0;
};

int read_bytes(void* user, uint64_t offset, size_t size, uint8_t* out) {
  Bytes* b = static_cast<Bytes*>(user);
  ++b->reads;
  std::memcpy(out, b->bytes->data() + offset, size);
  return 0;
}

int failing_read(void*, uint64_t, size_t, uint8_t*) { return -1; }

TEST(StreamingDecoder, CAbiReadsThroughACallback) {
  const SegmentedStream& s = segmented_stream();
  Bytes source{&s.bytes};
  cobra_stream_decoder* d = nullptr;
  ASSERT_EQ(cobra_stream_decoder_open_reader(read_bytes, &source, s.bytes.size(), &d), COBRA_OK) << cobra_last_error();
  cobra_stream_info info;
  ASSERT_EQ(cobra_stream_decoder_info(d, &info), COBRA_OK);
  EXPECT_EQ(info.frames, 150u);
  EXPECT_EQ(info.segments, 4u);
  std::vector<float> frame(size_t(info.vertices) * 3);
  ASSERT_EQ(cobra_stream_decoder_frames(d, 100, 1, 0, frame.data(), frame.size()), COBRA_OK);
  EXPECT_TRUE(std::equal(frame.begin(), frame.end(), Decoder(s.bytes).decode_all().vertex(100, 0)));
  cobra_segment segment;
  ASSERT_EQ(cobra_stream_decoder_segment(d, 1, &segment), COBRA_OK);
  EXPECT_EQ(segment.first_frame, Decoder(s.bytes).segment(1).first_frame);
  EXPECT_GT(segment.first_frame, 0u);
  EXPECT_EQ(cobra_stream_decoder_frames(d, 150, 1, 0, frame.data(), frame.size()), COBRA_ERROR_INVALID_ARGUMENT);
  EXPECT_GT(source.reads, 0);
  cobra_stream_decoder_close(d);

  EXPECT_EQ(cobra_stream_decoder_open_reader(failing_read, nullptr, s.bytes.size(), &d), COBRA_ERROR_IO);
  EXPECT_EQ(d, nullptr);
  EXPECT_EQ(cobra_stream_decoder_open_file("/nonexistent/clip.cobra", &d), COBRA_ERROR_IO);
}

// A segment's vertex clusters as the Decoder gives them (the same models, floats and vertices), for clustered
// segments and for one-cluster ones, through the C ABI too.
TEST(StreamingDecoder, ClustersEqualTheDecoders) {
  for (uint32_t asked : {3u, 1u}) {
    const Animation input = procedural::make_sheet_animation({18, 14, 80});
    EncodeOptions o;
    o.segment_frames = 40;
    o.clusters = asked;
    const std::vector<uint8_t> bytes = encode(input, o);
    const Decoder whole(bytes);
    StreamingDecoder streaming(memory_source(bytes));
    for (uint32_t i : {1u, 0u}) {
      ASSERT_EQ(streaming.cluster_count(i), asked);
      ASSERT_EQ(whole.cluster_count(i), asked);
      const uint32_t rows = 3 * streaming.segment_range(i).frames;
      for (uint32_t k = 0; k < asked; ++k) {
        const Decoder::Cluster a = whole.cluster(i, k), b = streaming.cluster(i, k);
        ASSERT_EQ(a.vertices, b.vertices);
        ASSERT_EQ(a.bases, b.bases);
        EXPECT_EQ(a.vertex == nullptr, asked == 1);
        if (a.vertex) {
          EXPECT_TRUE(std::equal(a.vertex, a.vertex + a.vertices, b.vertex));
        }
        EXPECT_TRUE(std::equal(a.basis, a.basis + size_t(rows) * a.bases, b.basis));
        EXPECT_TRUE(std::equal(a.means, a.means + rows, b.means));
        EXPECT_TRUE(std::equal(a.coefficients, a.coefficients + size_t(a.bases) * a.vertices, b.coefficients));
      }
      EXPECT_THROW(streaming.cluster(i, asked), Error);
    }
    EXPECT_THROW(streaming.cluster_count(2), Error);

    Bytes source{&bytes};
    cobra_stream_decoder* c = nullptr;
    ASSERT_EQ(cobra_stream_decoder_open_reader(read_bytes, &source, bytes.size(), &c), COBRA_OK) << cobra_last_error();
    uint32_t count = 0;
    ASSERT_EQ(cobra_stream_decoder_cluster_count(c, 1, &count), COBRA_OK);
    EXPECT_EQ(count, asked);
    cobra_cluster cluster;
    ASSERT_EQ(cobra_stream_decoder_cluster(c, 1, count - 1, &cluster), COBRA_OK);
    EXPECT_EQ(cluster.vertices, whole.cluster(1, count - 1).vertices);
    EXPECT_EQ(cobra_stream_decoder_cluster(c, 1, count, &cluster), COBRA_ERROR_INVALID_ARGUMENT);
    cobra_stream_decoder_close(c);
  }
}

}  // namespace
}  // namespace cobra
