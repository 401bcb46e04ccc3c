// Named clips: the clip table travels through every decoder, segments never mix clips except by sharing one PCA,
// and the tools name, pick and decode clips.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "cobra/cobra.h"
#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

// 130 frames: a walk, a run, five frames in no clip, an idle.
Animation clipped_sheet() {
  Animation a = procedural::make_sheet_animation({20, 14, 130});
  a.clips = {{"walk", 0, 45, 30}, {"run", 45, 50, 24}, {"idle", 100, 30, 30}};
  return a;
}

bool same_clips(const std::vector<Clip>& a, const std::vector<Clip>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].first_frame != b[i].first_frame || a[i].frames != b[i].frames ||
        a[i].frame_rate != b[i].frame_rate)
      return false;
  return true;
}

// The runs a segment may not cross: every clip and every gap between clips.
std::vector<std::pair<uint32_t, uint32_t>> runs_of(const Animation& a) {
  std::vector<std::pair<uint32_t, uint32_t>> runs;
  uint32_t next = 0;
  for (const Clip& c : a.clips) {
    if (c.first_frame > next) runs.push_back({next, c.first_frame});
    runs.push_back({c.first_frame, c.first_frame + c.frames});
    next = c.first_frame + c.frames;
  }
  if (next < a.frames) runs.push_back({next, a.frames});
  return runs;
}

// A segment lies inside one run, or (sharing a PCA) covers whole runs: it starts where one starts and ends where one
// ends.
bool respects_runs(const SegmentReport& s, const std::vector<std::pair<uint32_t, uint32_t>>& runs, bool may_share) {
  const uint32_t begin = s.first_frame, end = s.first_frame + s.frames;
  bool starts = false, ends = false;
  for (const auto& [b, e] : runs) {
    if (begin >= b && end <= e) return true;
    starts = starts || b == begin;
    ends = ends || e == end;
  }
  return may_share && starts && ends;
}

TEST(Clips, TravelThroughEveryDecoder) {
  const Animation a = clipped_sheet();
  const std::vector<uint8_t> stream = encode(a, EncodeOptions());
  Decoder d(stream);
  EXPECT_TRUE(same_clips(d.clips(), a.clips));
  EXPECT_TRUE(same_clips(d.decode_all().clips, a.clips));
  StreamingDecoder s(stream_in_memory(stream.data(), stream.size()));
  EXPECT_TRUE(same_clips(s.clips(), a.clips));

  cobra_decoder* c = nullptr;
  ASSERT_EQ(cobra_decoder_open(stream.data(), stream.size(), &c), COBRA_OK);
  uint32_t count = 0, index = 0;
  ASSERT_EQ(cobra_decoder_clip_count(c, &count), COBRA_OK);
  ASSERT_EQ(count, 3u);
  cobra_clip clip;
  ASSERT_EQ(cobra_decoder_clip(c, 1, &clip), COBRA_OK);
  EXPECT_STREQ(clip.name, "run");
  EXPECT_EQ(clip.first_frame, 45u);
  EXPECT_EQ(clip.frames, 50u);
  EXPECT_EQ(clip.frame_rate, 24.0f);
  ASSERT_EQ(cobra_decoder_find_clip(c, "idle", &index), COBRA_OK);
  EXPECT_EQ(index, 2u);
  EXPECT_EQ(cobra_decoder_find_clip(c, "jump", &index), COBRA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(cobra_last_error()).find("'walk', 'run', 'idle'"), std::string::npos) << cobra_last_error();
  EXPECT_EQ(cobra_decoder_clip(c, 3, &clip), COBRA_ERROR_INVALID_ARGUMENT);
  cobra_decoder_close(c);
}

TEST(Clips, WithoutATableThereAreNone) {
  const std::vector<uint8_t> stream = encode(procedural::make_sheet_animation({8, 6, 20}), EncodeOptions());
  EXPECT_TRUE(Decoder(stream).clips().empty());
  EXPECT_THROW(find_clip(Decoder(stream).clips(), "walk"), Error);
}

TEST(Clips, FoundByNameOrIndex) {
  const Animation a = clipped_sheet();
  EXPECT_EQ(find_clip(a.clips, "run").first_frame, 45u);
  EXPECT_EQ(find_clip(a.clips, "2").name, "idle");
  try {
    find_clip(a.clips, "3");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("'walk', 'run', 'idle'"), std::string::npos);
  }
}

TEST(Clips, SegmentsNeverCrossAClipUnlessTheyShareItsPca) {
  const Animation a = clipped_sheet();
  const auto runs = runs_of(a);
  for (ClipBasis basis : {ClipBasis::kAuto, ClipBasis::kShared, ClipBasis::kSeparate})
    for (uint32_t segment_frames : {0u, 20u}) {
      EncodeOptions o;
      o.clip_basis = basis;
      o.segment_frames = segment_frames;
      EncodeReport r;
      const std::vector<uint8_t> stream = encode(a, o, &r);
      const bool may_share = basis != ClipBasis::kSeparate;
      for (const SegmentReport& s : r.segments)
        EXPECT_TRUE(respects_runs(s, runs, may_share))
            << "clip basis " << int(basis) << ", segment frames " << segment_frames << ": segment at "
            << s.first_frame << " of " << s.frames << " frames";
      if (basis == ClipBasis::kSeparate) {
        EXPECT_GE(r.segments.size(), runs.size());
      }
      if (basis == ClipBasis::kShared && segment_frames == 0) {
        EXPECT_EQ(r.segments.size(), 1u);
      }
      // Every frame decodes as the encoder measured it.
      const Animation back = Decoder(stream).decode_all();
      EXPECT_LE(kg_error(a, back), r.kg_error * 1.0001 + 1e-12);
    }
}

TEST(Clips, BadTablesAreRefusedByTheEncoder) {
  const std::vector<std::vector<Clip>> bad = {
      {{"a", 0, 50, 0}, {"b", 40, 20, 0}},  // overlap
      {{"a", 120, 20, 0}},                  // beyond the frames
      {{"a", 0, 0, 0}},                     // empty
      {{"a", 0, 10, 0}, {"a", 10, 10, 0}},  // one name twice
      {{"a", 0, 10, -1}},                   // negative frame rate
  };
  for (const std::vector<Clip>& clips : bad) {
    Animation a = clipped_sheet();
    a.clips = clips;
    try {
      encode(a, EncodeOptions());
      ADD_FAILURE() << "clip " << clips.back().name << " at " << clips.back().first_frame << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
      EXPECT_NE(std::string(e.what()).find("clip"), std::string::npos) << e.what();
    }
  }
}

TEST(Clips, ClipFilesInTextAndJson) {
  TempDir dir;
  std::ofstream(dir / "clips.txt") << "# name first count fps\nwalk 0 45 30\n\nrun 45 50 24  # fast\nidle 100 30\n";
  std::ofstream(dir / "clips.json") << R"([{"name": "walk", "first": 0, "count": 45, "fps": 30},
                                           {"name": "run", "first": 45, "count": 50, "fps": 24},
                                           {"name": "idle", "first": 100, "count": 30}])";
  std::vector<Clip> expected = clipped_sheet().clips;
  expected[2].frame_rate = 0;
  EXPECT_TRUE(same_clips(read_clip_file(dir / "clips.txt"), expected));
  EXPECT_TRUE(same_clips(read_clip_file(dir / "clips.json"), expected));
  std::ofstream(dir / "bad.txt") << "walk 0\n";
  std::ofstream(dir / "bad.json") << R"([{"name": "walk"}])";
  for (const char* name : {"bad.txt", "bad.json"}) {
    try {
      read_clip_file(dir / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kBadInput);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

int run(const std::string& command) {
  const int status = std::system((command + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Clips, TheToolsNameAndDecodeClips) {
  TempDir dir;
  const Animation a = clipped_sheet();
  write_animation(dir / "in.pc2", a, dir / "in.obj");
  std::ofstream(dir / "clips.txt") << "walk 0 45\nrun 45 50\nidle 100 30\n";
  const std::string enc = std::string(COBRA_ENC_PATH) + " -q " + dir / "in.pc2" + " --mesh " + dir / "in.obj";
  const std::string dec = std::string(COBRA_DEC_PATH) + " -q " + dir / "a.cobra";
  ASSERT_EQ(run(enc + " -o " + dir / "a.cobra --clips " + dir / "clips.txt --fps 25"), 0);
  const Decoder d(read_file_bytes(dir / "a.cobra"));
  ASSERT_EQ(d.clips().size(), 3u);
  EXPECT_EQ(d.clips()[1].frame_rate, 25.0f) << "--fps fills the rates the file leaves out";
  ASSERT_EQ(run(dec + " -o " + dir / "run.pc2 --clip run"), 0);
  const Animation run_clip = read_animation(dir / "run.pc2", dir / "in.obj");
  ASSERT_EQ(run_clip.frames, 50u);
  std::vector<float> expected(size_t(50) * d.vertices() * 3);
  d.decode_frames(45, 50, expected.data());
  EXPECT_EQ(run_clip.positions, expected);
  EXPECT_EQ(run(dec + " -o " + dir / "x.pc2 --clip jump"), 1) << "no such clip";
  EXPECT_FALSE(std::filesystem::exists(dir / "x.pc2"));
  // --fps alone: one clip over everything, named after the input.
  ASSERT_EQ(run(enc + " -o " + dir / "b.cobra --fps 30"), 0);
  const Decoder b(read_file_bytes(dir / "b.cobra"));
  ASSERT_EQ(b.clips().size(), 1u);
  EXPECT_EQ(b.clips()[0].name, "in");
  EXPECT_EQ(b.clips()[0].frames, a.frames);
  std::ofstream(dir / "overlap.txt") << "walk 0 50\nrun 45 50\n";
  EXPECT_EQ(run(enc + " -o " + dir / "c.cobra --clips " + dir / "overlap.txt"), 1);
}

}  // namespace
}  // namespace cobra
