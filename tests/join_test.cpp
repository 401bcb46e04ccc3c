// Ranges encoded apart and joined: byte for byte the whole encode when they follow its windows, and a correct stream
// whatever the ranges; streams of another mesh refused.
#include <gtest/gtest.h>

#include <fstream>

#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

// Long enough for three windows of the encoder (at most 1024 frames each for so few vertices).
const Animation& long_clip() {
  static const Animation a = [] {
    Animation sheet = procedural::make_sheet_animation({8, 6, 2300});
    sheet.clips = {{"walk", 0, 900, 30}, {"run", 900, 1400, 30}};
    return sheet;
  }();
  return a;
}

// Each window encoded as a range with the whole's statistics (each range scanned on its own, as a worker would).
std::vector<std::vector<uint8_t>> encode_by_windows(const Animation& a, const EncodeOptions& base) {
  const std::vector<FrameRange> windows = encode_windows(a.frames, a.vertices, a.clips);
  std::vector<RangeStatistics> scans;
  const std::unique_ptr<FrameSource> source = animation_frames(a);
  for (const FrameRange& w : windows) scans.push_back(scan_frames(*source, w.first_frame, w.frames));
  const AnimationStatistics whole = whole_statistics(scans);
  std::vector<std::vector<uint8_t>> streams;
  for (const FrameRange& w : windows) {
    EncodeOptions o = base;
    o.first_frame = w.first_frame;
    o.frame_count = w.frames;
    o.whole = whole;
    Animation range_mesh;  // the triangles, and the clips' parts within the range
    range_mesh.triangles = a.triangles;
    range_mesh.clips = clips_in_range(a.clips, w.first_frame, w.frames);
    streams.push_back(encode(*source, range_mesh, o));
  }
  return streams;
}

TEST(Join, RangesAlongTheWindowsJoinIntoTheWholeEncode) {
  const Animation& a = long_clip();
  const std::vector<FrameRange> windows = encode_windows(a.frames, a.vertices, a.clips);
  ASSERT_GE(windows.size(), 3u);
  for (double kg : {0.15, 0.05}) {
    EncodeOptions o;
    o.target_kg = kg;
    const std::vector<uint8_t> whole = encode(a, o);
    const std::vector<std::vector<uint8_t>> parts = encode_by_windows(a, o);
    const std::vector<uint8_t> joined = join_streams(parts);
    EXPECT_EQ(joined, whole) << "KG " << kg << ": " << joined.size() << " bytes joined, " << whole.size() << " whole";
    const Decoder d(joined);
    ASSERT_EQ(d.clips().size(), 2u) << "a clip cut at a window comes back whole";
    EXPECT_EQ(d.clips()[1].frames, 1400u);
  }
}

// With vertex clusters too: each segment clusters its vertices by its own frames, so a range clusters as the whole
// encode does and the join is the whole encode.
TEST(Join, ClusteredRangesJoinIntoTheWholeEncode) {
  const Animation& a = long_clip();
  EncodeOptions o;
  o.clusters = 3;
  const std::vector<uint8_t> whole = encode(a, o);
  const std::vector<uint8_t> joined = join_streams(encode_by_windows(a, o));
  EXPECT_EQ(joined, whole) << joined.size() << " bytes joined, " << whole.size() << " whole";
  EXPECT_EQ(Decoder(joined).decode_all().positions, decode(whole).positions);
}

TEST(Join, AnyRangesJoinIntoAStreamOfTheirFrames) {
  const Animation a = procedural::make_sheet_animation({10, 8, 90});
  std::vector<std::vector<uint8_t>> parts;
  std::vector<float> expected;
  for (auto [first, count] : {std::pair<uint32_t, uint32_t>{0, 30}, {30, 17}, {47, 43}}) {
    EncodeOptions o;
    o.first_frame = first;
    o.frame_count = count;
    parts.push_back(encode(*animation_frames(a), a, o));
    const Animation part = decode(parts.back());
    ASSERT_EQ(part.frames, count);
    expected.insert(expected.end(), part.positions.begin(), part.positions.end());
  }
  const Decoder joined(join_streams(parts));
  ASSERT_EQ(joined.frames(), 90u);
  EXPECT_EQ(joined.segment_count(), 3u);
  EXPECT_EQ(joined.decode_all().positions, expected);
}

TEST(Join, StreamsOfAnotherMeshAreRefused) {
  const Animation a = procedural::make_sheet_animation({10, 8, 20});
  Animation b = procedural::make_sheet_animation({10, 8, 20});
  std::swap(b.triangles[0], b.triangles[5]);
  b.triangles[3] = {b.triangles[3][0], b.triangles[3][2], b.triangles[3][1]};  // one triangle turned over
  try {
    join_streams({encode(a, EncodeOptions()), encode(b, EncodeOptions())});
    FAIL() << "joined";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("stream 1 is of another mesh"), std::string::npos) << e.what();
  }
  Animation c = procedural::make_sheet_animation({11, 8, 20});
  EXPECT_THROW(join_streams({encode(a, EncodeOptions()), encode(c, EncodeOptions())}), Error);
  std::vector<uint8_t> corrupt = encode(a, EncodeOptions());
  corrupt[corrupt.size() / 2] ^= 1;
  try {
    join_streams({encode(a, EncodeOptions()), corrupt});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCorrupt);
    EXPECT_NE(std::string(e.what()).find("stream 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(join_streams({}), Error);
}

int run(const std::string& command) {
  const int status = std::system((command + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Join, TheToolsEncodeRangesAndJoinThem) {
  TempDir dir;
  const Animation& a = long_clip();
  write_animation(dir / "in.pc2", a, dir / "in.obj");
  std::ofstream(dir / "clips.txt") << "walk 0 900 30\nrun 900 1400 30\n";
  const std::string enc = std::string(COBRA_ENC_PATH) + " -q " + dir / "in.pc2 --mesh " + dir / "in.obj --clips " +
                          dir / "clips.txt";
  ASSERT_EQ(run(enc + " -o " + dir / "whole.cobra"), 0);
  std::string cat = std::string(COBRA_CAT_PATH) + " -q";
  size_t i = 0;
  for (const FrameRange& w : encode_windows(a.frames, a.vertices, a.clips)) {
    const std::string part = dir / ("part" + std::to_string(i++) + ".cobra");
    ASSERT_EQ(run(enc + " --frames " + std::to_string(w.first_frame) + ":" + std::to_string(w.first_frame + w.frames) +
                  " -o " + part),
              0);
    cat += " " + part;
  }
  ASSERT_EQ(run(cat + " -o " + dir / "joined.cobra"), 0);
  EXPECT_EQ(read_file_bytes(dir / "joined.cobra"), read_file_bytes(dir / "whole.cobra"));
  EXPECT_EQ(run(cat + " -o " + dir / "joined.cobra"), 2) << "exists without -f";
  EXPECT_EQ(run(enc + " --frames 10:5 -o " + dir / "bad.cobra"), 2) << "a range backwards";
  // Another mesh: refused naming the file.
  write_animation(dir / "other.pc2", procedural::make_sheet_animation({5, 5, 10}), dir / "other.obj");
  ASSERT_EQ(run(std::string(COBRA_ENC_PATH) + " -q " + dir / "other.pc2 --mesh " + dir / "other.obj -o " + dir / "other.cobra"), 0);
  const std::string err = dir / "err.txt";
  EXPECT_EQ(std::system((std::string(COBRA_CAT_PATH) + " " + dir / "part0.cobra " + dir / "other.cobra -o " +
                         dir / "x.cobra 2> " + err).c_str()) >> 8, 1);
  std::ifstream in(err);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("other.cobra is of another mesh"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.cobra"));
}

}  // namespace
}  // namespace cobra
