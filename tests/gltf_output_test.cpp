// glTF output: what a viewer plays back from the written file equals the decoded frames (to float32 rounding), with
// the PCA model as morph targets and with one target per frame; parts, attributes and materials come back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

// The played-back frames, baked by cobra's own glTF reader at the clips' rates, against the decoder's.
void expect_plays_back(const std::string& stream_path, const std::string& gltf_path, double rate) {
  const Decoder d(read_file_bytes(stream_path));
  GltfReadOptions o;
  o.frame_rate = rate;
  const Animation played = read_gltf(gltf_path, o);
  ASSERT_EQ(played.frames, d.frames()) << gltf_path;
  const Animation decoded = d.decode_all();
  // The parts come back in order; each output vertex is a decoded vertex (no OBJ corners here: one each).
  ASSERT_EQ(played.vertices, decoded.vertices) << gltf_path;
  float lo = INFINITY, hi = -INFINITY;
  for (float x : decoded.positions) lo = std::min(lo, x), hi = std::max(hi, x);
  double worst = 0;
  for (size_t i = 0; i < decoded.positions.size(); ++i)
    worst = std::max(worst, std::fabs(double(played.positions[i]) - decoded.positions[i]));
  // float32 rounding of a sum of N_B + 1 terms of the positions' magnitude, and of the times' float steps.
  const double tolerance = 1e-5 * (double(hi) - lo);
  EXPECT_LE(worst, tolerance) << gltf_path << ": largest difference " << worst << " of extent " << hi - lo;
  std::printf("%s: %u frames played back, largest difference %.3g (%.2g of the extent)\n", gltf_path.c_str(),
              played.frames, worst, worst / (double(hi) - lo));
  ASSERT_EQ(played.clips.size(), std::max<size_t>(1, d.clips().size()));
  for (size_t c = 0; c < d.clips().size(); ++c) {
    EXPECT_EQ(played.clips[c].name, d.clips()[c].name);
    EXPECT_EQ(played.clips[c].frames, d.clips()[c].frames);
  }
}

int run(const std::string& command) {
  const int status = std::system((command + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(GltfOutput, PlaysBackTheDecodedFramesAsPcaAndAsFrameTargets) {
  TempDir dir;
  Animation a = procedural::make_sheet_animation({14, 10, 90});
  a.clips = {{"wave", 0, 50, 30}, {"drift", 50, 40, 30}};
  write_file_atomically(dir / "a.cobra", [&] {
    EncodeOptions o;
    o.segment_frames = 25;  // several segments: each its own targets
    return encode(a, o);
  }());
  const std::string dec = std::string(COBRA_DEC_PATH) + " -q " + dir / "a.cobra";
  ASSERT_EQ(run(dec + " -o " + dir / "pca.glb"), 0);
  ASSERT_EQ(run(dec + " -o " + dir / "frames.gltf --gltf-frames"), 0);
  expect_plays_back(dir / "a.cobra", dir / "pca.glb", 30);
  expect_plays_back(dir / "a.cobra", dir / "frames.gltf", 30);
  EXPECT_EQ(run(dec + " -o " + dir / "x.glb --clip wave"), 2) << "--clip is for point caches";
  EXPECT_EQ(run(dec + " -o " + dir / "pca.glb"), 2) << "exists without -f";
}

TEST(GltfOutput, KhronosSamplesRoundTripWithTheirPartsAndAttributes) {
  for (const char* name : {"CesiumMan", "Fox", "RiggedSimple"}) {
    const std::filesystem::path glb = data_directory() / "gltf" / (std::string(name) + ".glb");
    if (!std::filesystem::exists(glb)) GTEST_SKIP() << glb << " is missing: set COBRA_DATA";
    TempDir dir;
    ASSERT_EQ(run(std::string(COBRA_ENC_PATH) + " -q " + glb.string() + " -o " + dir / "a.cobra"), 0) << name;
    ASSERT_EQ(run(std::string(COBRA_DEC_PATH) + " -q " + dir / "a.cobra -o " + dir / "out.glb --images-from " + glb.string()), 0);
    expect_plays_back(dir / "a.cobra", dir / "out.glb", 30);
    const Animation source = read_gltf(glb.string()), back = read_gltf(dir / "out.glb");
    ASSERT_EQ(back.parts.size(), source.parts.size()) << name;
    EXPECT_EQ(back.attributes.texcoords.size(), source.attributes.texcoords.size()) << name;
    EXPECT_EQ(back.attributes.normals.empty(), source.attributes.normals.empty()) << name;
    EXPECT_EQ(back.materials.find("\"images\"") != std::string::npos, source.materials.find("\"images\"") != std::string::npos) << name;
    EXPECT_EQ(back.materials.find("\"materials\"") != std::string::npos, !source.materials.empty()) << name;
    for (size_t s = 0; s < source.attributes.texcoords.size(); ++s)
      for (size_t i = 0; i < source.attributes.texcoords[s].size(); ++i)
        ASSERT_NEAR(back.attributes.texcoords[s][i], source.attributes.texcoords[s][i], 0.5 / 4096 + 1e-6) << name;
  }
}

}  // namespace
}  // namespace cobra
