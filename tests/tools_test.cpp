// The tools behave like zstd / draco_encoder: -o, refuse to overwrite without -f, '-' for stdout/stdin, exit codes.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cobra/cobra.hpp"
#include "container/container.hpp"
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

TEST_F(Tools, HelpListsEnumOptionsByName) {
  const std::string help = dir / "help.txt";
  ASSERT_EQ(run(std::string(COBRA_ENC_PATH) + " --help > " + help), 0);
  std::ifstream in(help);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("--basis-coding cobra|float32|float64"), std::string::npos) << text;
  EXPECT_NE(text.find("--clip-basis auto|shared|separate"), std::string::npos);
  EXPECT_EQ(text.find("->"), std::string::npos) << "no enum numbers";
  EXPECT_EQ(run(enc + dir / "in.pc2 --mesh " + dir / "in.obj -o " + dir / "e.cobra --basis-coding FLOAT32"), 0)
      << "names in any case";
  EXPECT_EQ(run(enc + dir / "in.pc2 --mesh " + dir / "in.obj -o " + dir / "f.cobra --basis-coding bogus"), 2);
}

// A progress line (stage, percent, elapsed, estimate) on a terminal only: util-linux's `script` gives the tool one.
TEST_F(Tools, ShowProgressOnATerminalOnly) {
  Animation a = procedural::make_sheet_animation({60, 50, 150});
  write_animation(dir / "big.pc2", a, dir / "big.obj");
  const std::string encode = std::string(COBRA_ENC_PATH) + " " + dir / "big.pc2 --mesh " + dir / "big.obj -f -o " + dir / "big.cobra";
  ASSERT_EQ(run("script -qfec '" + encode + "' /dev/null > " + dir / "tty.txt"), 0);
  std::ifstream tty(dir / "tty.txt");
  const std::string shown((std::istreambuf_iterator<char>(tty)), std::istreambuf_iterator<char>());
  EXPECT_NE(shown.find("encoding 150 frames x 3000 vertices: "), std::string::npos) << shown;
  EXPECT_NE(shown.find("%"), std::string::npos) << shown;
  ASSERT_EQ(std::system((encode + " 2> " + dir / "pipe.txt").c_str()), 0);
  std::ifstream pipe(dir / "pipe.txt");
  const std::string piped((std::istreambuf_iterator<char>(pipe)), std::istreambuf_iterator<char>());
  EXPECT_EQ(piped.find("%"), std::string::npos) << "no progress when stderr is not a terminal: " << piped;
  ASSERT_EQ(run("script -qfec '" + encode + " -q' /dev/null > " + dir / "quiet.txt"), 0);
  std::ifstream quiet(dir / "quiet.txt");
  const std::string quiet_text((std::istreambuf_iterator<char>(quiet)), std::istreambuf_iterator<char>());
  EXPECT_EQ(quiet_text.find("%"), std::string::npos) << "-q: " << quiet_text;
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

TEST_F(Tools, DecodesAPreviewFromTheFirstBasisVectors) {
  ASSERT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + dir / "a.cobra"), 0);
  ASSERT_EQ(run(dec + dir / "a.cobra" + " -o " + dir / "preview.pc2" + " --bases 2"), 0);
  const Decoder d(read_file_bytes(dir / "a.cobra"));
  ASSERT_GT(d.bases(), 2u);
  std::vector<float> expected(size_t(d.frames()) * d.vertices() * 3);
  d.decode_frames(0, d.frames(), expected.data(), 2);
  EXPECT_EQ(read_animation(dir / "preview.pc2", dir / "in.obj").positions, expected);
  EXPECT_NE(d.decode_all().positions, expected);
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

// Starts a tool, signals it after `delay_ms`, waits for it; returns its wait status.
int run_and_signal(const std::vector<std::string>& args, int signal_number, int delay_ms) {
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  usleep(useconds_t(delay_ms) * 1000);
  kill(pid, signal_number);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST_F(Tools, InterruptedEncodeLeavesNoPartialOutput) {
  procedural::SheetOptions big;
  big.columns = 120, big.rows = 100, big.frames = 150;
  write_animation(dir / "big.pc2", procedural::make_sheet_animation(big), dir / "big.obj");
  const std::string out = dir / "big.cobra";
  for (int signal_number : {SIGTERM, SIGINT, SIGKILL})
    for (int delay_ms : {5, 60, 250, 700}) {
      std::filesystem::remove(out);
      run_and_signal({COBRA_ENC_PATH, "-q", dir / "big.pc2", "--mesh", dir / "big.obj", "-o", out}, signal_number,
                     delay_ms);
      if (std::filesystem::exists(out)) {
        EXPECT_NO_THROW(Decoder(read_file_bytes(out))) << "a complete stream or none";
      }
      if (signal_number != SIGKILL) {
        for (const auto& entry : std::filesystem::directory_iterator(dir.path))
          EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind";
      }
    }
}

TEST_F(Tools, KilledOverwriteKeepsTheOldFileWhole) {
  const std::string out = dir / "a.cobra";
  ASSERT_EQ(run(enc + dir / "in.pc2" + " --mesh " + dir / "in.obj" + " -o " + out + " --kg 1"), 0);
  std::vector<uint8_t> before = read_file_bytes(out);
  for (int delay_ms : {1, 10, 40}) {
    run_and_signal({COBRA_ENC_PATH, "-q", "-f", dir / "in.pc2", "--mesh", dir / "in.obj", "-o", out, "--kg", "0.01"},
                   SIGKILL, delay_ms);
    std::vector<uint8_t> after = read_file_bytes(out);
    EXPECT_NO_THROW(Decoder{after}) << "the old stream or the new one, never a mix";
  }
}

// cobra_dec decodes segment by segment; its output is the Decoder's, and a corrupt segment met half-way leaves
// nothing behind.
TEST_F(Tools, DecodesSegmentBySegmentAndLeavesNothingOnALateCorruptSegment) {
  procedural::SheetOptions o;
  o.columns = 20, o.rows = 16, o.frames = 120;
  write_animation(dir / "long.pc2", procedural::make_sheet_animation(o), dir / "long.obj");
  ASSERT_EQ(run(enc + dir / "long.pc2" + " --mesh " + dir / "long.obj" + " --segment-frames 30 -o " +
                dir / "long.cobra"),
            0);
  const std::vector<uint8_t> stream = read_file_bytes(dir / "long.cobra");
  ASSERT_EQ(Decoder(stream).segment_count(), 4u);
  ASSERT_EQ(run(dec + dir / "long.cobra" + " -o " + dir / "long_out.pc2"), 0);
  EXPECT_EQ(read_animation(dir / "long_out.pc2", dir / "long.obj").positions, Decoder(stream).decode_all().positions);

  std::vector<uint8_t> bad = stream;
  const Section last = read_sections(stream.data(), stream.size()).back();
  bad[size_t(last.payload - stream.data()) + last.size / 2] ^= 0x10;
  write_file_atomically(dir / "bad.cobra", bad);
  EXPECT_EQ(run(dec + dir / "bad.cobra" + " -o " + dir / "bad_out.pc2" + " --mesh " + dir / "bad_out.obj"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad_out.pc2"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad_out.obj"));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind";
}

TEST_F(Tools, InterruptedDecodeLeavesAWholeOutputOrNone) {
  procedural::SheetOptions big;
  big.columns = 100, big.rows = 80, big.frames = 300;
  EncodeOptions o;
  o.target_kg = 1;
  o.segment_frames = 75;
  write_file_atomically(dir / "big.cobra", encode(procedural::make_sheet_animation(big), o));
  ASSERT_EQ(run(dec + dir / "big.cobra" + " -o " + dir / "whole.mdd" + " --mesh " + dir / "big.obj"), 0);
  const std::string out = dir / "big_out.mdd";
  for (int signal_number : {SIGTERM, SIGINT})
    for (int delay_ms : {2, 20, 60, 150}) {
      std::filesystem::remove(out);
      run_and_signal({COBRA_DEC_PATH, "-q", dir / "big.cobra", "-o", out}, signal_number, delay_ms);
      if (std::filesystem::exists(out)) {
        EXPECT_EQ(read_animation(out, dir / "big.obj").frames, big.frames) << "a whole file or none";
      }
      for (const auto& entry : std::filesystem::directory_iterator(dir.path))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind";
    }
}

TEST_F(Tools, UnknownOptionIsAUsageError) {
  EXPECT_EQ(run(enc + "--no-such-option x -o y"), 2);
  EXPECT_EQ(run(dec + "in.cobra"), 2) << "missing -o";
}

}  // namespace
}  // namespace cobra
