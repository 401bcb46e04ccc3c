#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

namespace fs = std::filesystem;

void expect_same(const Animation& a, const Animation& b) {
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.positions, b.positions);  // every format stores float32 exactly
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(AnimationIo, Pc2WithObjRoundTripsExactly) {
  Animation a = procedural::make_sheet_animation();
  a.start_frame = 3, a.sample_rate = 24;
  TempDir dir;
  write_animation(dir / "a.pc2", a, dir / "a.obj");
  Animation b = read_animation(dir / "a.pc2", dir / "a.obj");
  expect_same(a, b);
  EXPECT_EQ(b.start_frame, 3.0f);
  EXPECT_EQ(b.sample_rate, 24.0f);
}

TEST(AnimationIo, MddWithObjRoundTripsExactly) {
  Animation a = procedural::make_sheet_animation();
  a.sample_rate = 30;
  TempDir dir;
  write_animation(dir / "a.mdd", a, dir / "a.obj");
  Animation b = read_animation(dir / "a.mdd", dir / "a.obj");
  expect_same(a, b);
  EXPECT_NEAR(b.sample_rate, 30.0f, 1e-3);
}

TEST(AnimationIo, ObjSequenceRoundTripsByPatternAndDirectory) {
  Animation a = procedural::make_sheet_animation({6, 5, 12});
  TempDir dir;
  write_animation(dir / "f_%03d.obj", a);
  expect_same(a, read_animation(dir / "f_%03d.obj"));
  expect_same(a, read_animation(dir.path.string()));
}

TEST(AnimationIo, DirectoryIsSortedNaturally) {
  Animation a = procedural::make_sheet_animation({4, 4, 12});
  TempDir dir;
  write_animation(dir / "frame%d.obj", a);  // frame0 .. frame11: lexical order would put frame10 before frame2
  expect_same(a, read_animation(dir.path.string()));
}

TEST(AnimationIo, ObjSequenceWithDifferentTrianglesNamesTheFrame) {
  Animation a = procedural::make_sheet_animation({4, 4, 5});
  TempDir dir;
  write_animation(dir / "f_%d.obj", a);
  Animation changed = a;
  std::swap(changed.triangles[0][0], changed.triangles[0][1]);
  write_animation(dir / "g_%d.obj", changed);
  fs::rename(dir / "g_3.obj", dir / "f_3.obj");
  try {
    read_animation(dir / "f_%d.obj");
    FAIL() << "differing triangles accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadInput);
    EXPECT_NE(std::string(e.what()).find("frame 3"), std::string::npos) << e.what();
  }
}

TEST(AnimationIo, Pc2ErrorsNameTheFileAndProblem) {
  TempDir dir;
  Animation a = procedural::make_sheet_animation({4, 4, 3});
  write_animation(dir / "a.pc2", a, dir / "a.obj");
  std::vector<uint8_t> bytes = read_file_bytes(dir / "a.pc2");
  bytes.resize(bytes.size() - 4);
  write_file_atomically(dir / "short.pc2", bytes);
  try {
    read_animation(dir / "short.pc2", dir / "a.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadInput);
    EXPECT_NE(std::string(e.what()).find("short.pc2"), std::string::npos);
  }
  bytes[0] = 'X';
  write_file_atomically(dir / "bad.pc2", bytes);
  EXPECT_THROW(read_animation(dir / "bad.pc2", dir / "a.obj"), Error);
  EXPECT_THROW(read_animation(dir / "a.pc2"), Error) << "a point cache without a mesh";
  EXPECT_THROW(read_animation(dir / "missing.pc2", dir / "a.obj"), Error);
}

TEST(AnimationIo, MeshVertexCountMustMatchTheCache) {
  TempDir dir;
  write_animation(dir / "a.pc2", procedural::make_sheet_animation({4, 4, 3}), dir / "a.obj");
  write_animation(dir / "b.pc2", procedural::make_sheet_animation({5, 4, 3}), dir / "b.obj");
  EXPECT_THROW(read_animation(dir / "a.pc2", dir / "b.obj"), Error);
}

TEST(AnimationIo, ObjAcceptsPolygonsSlashFormsAndNegativeIndices) {
  TempDir dir;
  std::ofstream(dir / "q.obj") << "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 3//3 -1\n";
  Animation a;
  a.frames = 1;
  a.vertices = 4;
  a.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  write_animation(dir / "q.pc2", a);
  Animation b = read_animation(dir / "q.pc2", dir / "q.obj");
  ASSERT_EQ(b.triangles.size(), 2u);
  EXPECT_EQ(b.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(b.triangles[1], (Triangle{0, 2, 3}));
}

TEST(AnimationIo, ObjIndexOutOfRangeIsRejected) {
  TempDir dir;
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n";
  EXPECT_THROW(read_animation(dir / "bad.obj"), Error);
  std::ofstream(dir / "s_0.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n";
  EXPECT_THROW(read_animation(dir / "s_%d.obj"), Error);
}

TEST(AnimationValidation, RejectsNonFiniteAndInconsistentInput) {
  Animation a = procedural::make_sheet_animation({4, 4, 3});
  a.positions[7] = std::nanf("");
  EXPECT_THROW(validate(a), Error);
  Animation b = procedural::make_sheet_animation({4, 4, 3});
  b.triangles[0][1] = b.vertices;
  EXPECT_THROW(validate(b), Error);
  Animation c;
  EXPECT_THROW(validate(c), Error);
}

}  // namespace
}  // namespace cobra

namespace cobra {
namespace {

TEST(AnimationIo, SequenceFileNamesAreSubstitutedSafely) {
  EXPECT_EQ(sequence_file_name("out/f_%04d.obj", 7), "out/f_0007.obj");
  EXPECT_EQ(sequence_file_name("f%d.obj", 123), "f123.obj");
  EXPECT_EQ(sequence_file_name("f_%3d.obj", 5), "f_  5.obj");
  EXPECT_EQ(sequence_file_name("50%_%s_%02d.obj", 3), "50%_%s_03.obj") << "other % text is left alone, never formatted";
  EXPECT_EQ(sequence_file_name("dir%d/f_%d.obj", 2), "dir%d/f_2.obj") << "only the file name is a pattern";
  EXPECT_THROW(sequence_file_name("f.obj", 1), Error);
}

}  // namespace
}  // namespace cobra
