// A table of hostile inputs for the decoder, the readers and the encoder, each with the error category it must get.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include "bad_streams.hpp"
#include "cobra/cobra.hpp"
#include "common/byte_stream.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

class BadStream : public ::testing::TestWithParam<StreamCase> {};

TEST_P(BadStream, IsRefusedWithItsCategory) {
  const StreamCase& c = GetParam();
  std::vector<uint8_t> stream = c.make();
  try {
    Decoder d(stream);
    d.decode_all();
    EXPECT_EQ(c.expected, ErrorCode::kOk) << c.name << " was decoded";
  } catch (const Error& e) {
    EXPECT_EQ(error_code_name(e.code()), std::string(error_code_name(c.expected))) << e.what();
  }
}

// The same streams through the segment-at-a-time decoder, every frame asked for: the same category of refusal.
TEST_P(BadStream, IsRefusedByTheStreamingDecoderToo) {
  const StreamCase& c = GetParam();
  const ErrorCode expected = c.streaming_expected.value_or(c.expected);
  std::vector<uint8_t> stream = c.make();
  try {
    StreamingDecoder d(stream_in_memory(stream.data(), stream.size()));
    std::vector<float> frame(size_t(d.vertices()) * 3);
    for (uint32_t f = 0; f < d.frames(); ++f) d.decode_frame(f, frame.data());
    EXPECT_EQ(expected, ErrorCode::kOk) << c.name << " was decoded";
  } catch (const Error& e) {
    EXPECT_EQ(error_code_name(e.code()), std::string(error_code_name(expected))) << e.what();
  }
}

std::string stream_case_name(const ::testing::TestParamInfo<StreamCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Table, BadStream, ::testing::ValuesIn(stream_cases()), stream_case_name);

// ---- files: the readers ----

struct FileCase {
  const char* name;
  const char* file;       // file name in the temp folder: its extension picks the reader
  std::function<std::vector<uint8_t>()> bytes;
  ErrorCode expected;
};

std::vector<uint8_t> text(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }

std::vector<uint8_t> pc2_header(int32_t version, int32_t points, int32_t samples, size_t payload_floats) {
  ByteWriter w;
  const char sig[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
  w.put_bytes(reinterpret_cast<const uint8_t*>(sig), 12);
  w.put_u32(uint32_t(version)), w.put_u32(uint32_t(points)), w.put_f32(0), w.put_f32(1), w.put_u32(uint32_t(samples));
  for (size_t i = 0; i < payload_floats; ++i) w.put_f32(0.5f);
  return w.take();
}

std::vector<uint8_t> mdd_header(int32_t frames, int32_t points, size_t extra_bytes) {
  std::vector<uint8_t> b;
  for (int32_t v : {frames, points})
    for (int s = 24; s >= 0; s -= 8) b.push_back(uint8_t(uint32_t(v) >> s));
  b.resize(b.size() + extra_bytes, 0);
  return b;
}

const std::vector<FileCase>& file_cases() {
  static const std::vector<FileCase> cases = {
      {"Pc2Empty", "a.pc2", [] { return std::vector<uint8_t>(); }, ErrorCode::kBadInput},
      {"Pc2BadSignature", "a.pc2", [] { auto b = pc2_header(1, 4, 1, 12); b[0] = 'Q'; return b; }, ErrorCode::kBadInput},
      {"Pc2VersionTwo", "a.pc2", [] { return pc2_header(2, 4, 1, 12); }, ErrorCode::kBadInput},
      {"Pc2ZeroPoints", "a.pc2", [] { return pc2_header(1, 0, 1, 0); }, ErrorCode::kBadInput},
      {"Pc2NegativeSamples", "a.pc2", [] { return pc2_header(1, 4, -3, 12); }, ErrorCode::kBadInput},
      {"Pc2Short", "a.pc2", [] { return pc2_header(1, 4, 2, 23); }, ErrorCode::kBadInput},
      {"Pc2Long", "a.pc2", [] { return pc2_header(1, 4, 1, 13); }, ErrorCode::kBadInput},
      {"Pc2HugeCountsSmallFile", "a.pc2", [] { return pc2_header(1, INT32_MAX, INT32_MAX, 3); }, ErrorCode::kBadInput},
      {"MddEmpty", "a.mdd", [] { return std::vector<uint8_t>(); }, ErrorCode::kBadInput},
      {"MddZeroFrames", "a.mdd", [] { return mdd_header(0, 4, 0); }, ErrorCode::kBadInput},
      {"MddShort", "a.mdd", [] { return mdd_header(2, 4, 2 * 4 + 2 * 4 * 12 - 1); }, ErrorCode::kBadInput},
      {"MddHugeCountsSmallFile", "a.mdd", [] { return mdd_header(INT32_MAX, INT32_MAX, 16); }, ErrorCode::kBadInput},
      {"ObjVertexWithTwoCoordinates", "a_%d.obj", [] { return text("v 1 2\nv 0 0 0\nv 1 1 1\nf 1 2 3\n"); },
       ErrorCode::kBadInput},
      {"ObjFaceIndexZero", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"); },
       ErrorCode::kBadInput},
      {"ObjFaceIndexOutOfRange", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"); },
       ErrorCode::kBadInput},
      {"ObjFaceIndexHuge", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967298\n"); },
       ErrorCode::kBadInput},
      {"ObjFaceWithTwoCorners", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"); },
       ErrorCode::kBadInput},
      {"ObjFaceNotANumber", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n"); },
       ErrorCode::kBadInput},
      {"ObjNegativeIndexBeforeFirst", "a_%d.obj", [] { return text("v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"); },
       ErrorCode::kBadInput},
      {"ObjNaNVertex", "a_%d.obj", [] { return text("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
       ErrorCode::kInvalidArgument},
      {"ObjNoVertices", "a_%d.obj", [] { return text("# nothing\n"); }, ErrorCode::kInvalidArgument},
  };
  return cases;
}

class BadFile : public ::testing::TestWithParam<FileCase> {};

TEST_P(BadFile, IsRefusedWithItsCategoryAndName) {
  const FileCase& c = GetParam();
  TempDir dir;
  std::string file = c.file;
  std::string path = dir / file;
  std::string on_disk = path;
  if (file.find('%') != std::string::npos) on_disk = dir / "a_0.obj";
  write_file_atomically(on_disk, c.bytes());
  // Point caches take a valid 4-vertex mesh so that only the cache is at fault.
  write_file_atomically(dir / "mesh.obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n"));
  try {
    read_animation(path, file.find('%') == std::string::npos ? dir / "mesh.obj" : "");
    FAIL() << c.name << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(error_code_name(e.code()), std::string(error_code_name(c.expected))) << e.what();
    if (c.expected == ErrorCode::kBadInput) {
      const std::string named = std::filesystem::path(on_disk).filename().string();
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << "the message names the file: " << e.what();
    }
  }
}

std::string file_case_name(const ::testing::TestParamInfo<FileCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Table, BadFile, ::testing::ValuesIn(file_cases()), file_case_name);

TEST(BadFile, MissingFileIsAnIoError) {
  TempDir dir;
  try {
    read_animation(dir / "nope.pc2", dir / "nope.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("nope.pc2"), std::string::npos);
  }
  EXPECT_THROW(read_animation(dir.path.string()), Error) << "an empty directory";
}

// ---- the encoder's input checks ----

struct EncoderCase {
  const char* name;
  std::function<void(Animation&, EncodeOptions&)> damage;
};

const std::vector<EncoderCase>& encoder_cases() {
  static const std::vector<EncoderCase> cases = {
      {"NaNPosition", [](Animation& a, EncodeOptions&) { a.positions[10] = std::nanf(""); }},
      {"InfinitePosition", [](Animation& a, EncodeOptions&) { a.positions.back() = -INFINITY; }},
      {"ZeroFrames", [](Animation& a, EncodeOptions&) { a.frames = 0, a.positions.clear(); }},
      {"ZeroVertices", [](Animation& a, EncodeOptions&) { a.vertices = 0, a.positions.clear(), a.triangles.clear(); }},
      {"IndexOutOfRange", [](Animation& a, EncodeOptions&) { a.triangles[3][2] = a.vertices + 5; }},
      {"PositionCountMismatch", [](Animation& a, EncodeOptions&) { a.positions.pop_back(); }},
      {"ZeroTarget", [](Animation&, EncodeOptions& o) { o.target_kg = 0; }},
      {"NaNTarget", [](Animation&, EncodeOptions& o) { o.target_kg = std::nan(""); }},
      {"NegativeStep", [](Animation&, EncodeOptions& o) { o.coefficient_step = -1; }},
      {"CoefficientStepTooFine", [](Animation&, EncodeOptions& o) { o.coefficient_step = 1e-300; }},
  };
  return cases;
}

class BadEncoderInput : public ::testing::TestWithParam<EncoderCase> {};

TEST_P(BadEncoderInput, IsAnInvalidArgument) {
  Animation a = procedural::make_sheet_animation({5, 4, 6});
  EncodeOptions o;
  GetParam().damage(a, o);
  try {
    encode(a, o);
    FAIL() << GetParam().name << " was encoded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
  }
}

std::string encoder_case_name(const ::testing::TestParamInfo<EncoderCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Table, BadEncoderInput, ::testing::ValuesIn(encoder_cases()), encoder_case_name);

TEST(EncoderInput, HugeCoordinatesRoundTripWithRelativeError) {
  // Documented behaviour: scale does not matter, the error is relative to the animation's own spread.
  Animation a = procedural::make_sheet_animation({5, 4, 6});
  for (float& p : a.positions) p *= 1e30f;
  EncodeReport r;
  Animation back = decode(encode(a, EncodeOptions(), &r));
  EXPECT_LE(r.kg_error, EncodeOptions().target_kg);
  EXPECT_LE(kg_error(a, back), EncodeOptions().target_kg);
}

}  // namespace
}  // namespace cobra
