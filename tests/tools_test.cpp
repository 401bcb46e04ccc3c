// The tools behave like zstd / draco_encoder: -o, refuse to overwrite without -f, '-' for stdout/stdin, exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

int run(const std::string& command) {
  int status = std::system((command + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Tools : public ::testing::Test {
 protected:
  void SetUp() override {
    write_animation(dir / "in.pc2", procedural::make_sheet_animation(), dir / "in.obj");
    enc = std::string(COBRA_ENC_PATH) + " -q ";
    dec = std::string(COBRA_DEC_PATH) + " -q ";
  }
  TempDir dir;
  std::string enc, dec;
};

TEST_F(Tools, HelpExitsZero) {
  EXPECT_EQ(run(std::string(COBRA_ENC_PATH) + " --help >/dev/null"), 0);
  EXPECT_EQ(run(std::string(COBRA_DEC_PATH) + " --help >/dev/null"), 0);
}

TEST_F(Tools, RefusesToOverwriteWithoutForce) {
  const std::string out = dir / "a.cobra";
  ASSERT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + out), 0);
  auto size = std::filesystem::file_size(out);
  EXPECT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + out + " --kg 1"), 2);
  EXPECT_EQ(std::filesystem::file_size(out), size);
  EXPECT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + out + " --kg 1 -f"), 0);
  EXPECT_NE(std::filesystem::file_size(out), size);
}

TEST_F(Tools, StdoutAndStdinPipe) {
  ASSERT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o - | " + dec + "- -o " + dir / "out.pc2"), 0);
  Animation back = read_animation(dir / "out.pc2", dir / "in.obj");
  EXPECT_LE(kg_error(read_animation(dir / "in.pc2", dir / "in.obj"), back), EncodeOptions().target_kg);
}

TEST_F(Tools, WritesEveryOutputFormat) {
  ASSERT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + dir / "a.cobra"), 0);
  EXPECT_EQ(run(dec + dir / "a.cobra" + " -o " + dir / "o.mdd" + " --mesh " + dir / "o.obj"), 0);
  EXPECT_EQ(run(dec + dir / "a.cobra" + " -o " + dir / "seq_%04d.obj"), 0);
  Animation a = read_animation(dir / "o.mdd", dir / "o.obj");
  Animation b = read_animation(dir / "seq_%04d.obj");
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST_F(Tools, BadInputFailsWithCodeOneAndLeavesNoOutput) {
  std::ofstream(dir / "junk.cobra") << "this is not a cobra stream";
  EXPECT_EQ(run(dec + dir / "junk.cobra" + " -o " + dir / "x.pc2"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.pc2"));
  EXPECT_EQ(run(enc + dir / "in.pc2" + " -o " + dir / "y.cobra"), 1) << "point cache without --mesh";
  EXPECT_FALSE(std::filesystem::exists(dir / "y.cobra"));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind";
}

TEST_F(Tools, UnknownOptionIsAUsageError) {
  EXPECT_EQ(run(enc + "--no-such-option x -o y"), 2);
  EXPECT_EQ(run(dec + "in.cobra"), 2) << "missing -o";
}

}  // namespace
}  // namespace cobra
