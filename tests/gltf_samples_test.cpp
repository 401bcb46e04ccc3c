// The baking against the independent bakes of the Khronos samples in COBRA_DATA (../shared/data/gltf/README.md):
// every vertex of every frame within 1e-5 of the bounding-box diagonal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "cobra/cobra.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

double diagonal(const Animation& a) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < a.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], a.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], a.positions[i]);
  }
  return std::sqrt(double(hi[0] - lo[0]) * (hi[0] - lo[0]) + double(hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   double(hi[2] - lo[2]) * (hi[2] - lo[2]));
}

// The largest distance between a baked clip's vertices and the reference's, each baked vertex compared with
// reference vertex map[v].
double largest_difference(const Animation& baked, const Clip& clip, const Animation& reference,
                          const std::vector<uint32_t>& map) {
  EXPECT_EQ(clip.frames, reference.frames);
  double worst = 0;
  for (uint32_t f = 0; f < std::min(clip.frames, reference.frames); ++f)
    for (uint32_t v = 0; v < baked.vertices; ++v) {
      const float* a = baked.vertex(clip.first_frame + f, v);
      const float* b = reference.vertex(f, map[v]);
      worst = std::max(worst, std::sqrt(double(a[0] - b[0]) * (a[0] - b[0]) + double(a[1] - b[1]) * (a[1] - b[1]) +
                                        double(a[2] - b[2]) * (a[2] - b[2])));
    }
  return worst;
}

// The reference set's vertex with the same frame-0 position (the fox sets are welded: README of data/gltf).
std::vector<uint32_t> weld_map(const Animation& baked, const Clip& clip, const Animation& reference) {
  std::map<std::array<float, 3>, uint32_t> at;
  for (uint32_t v = 0; v < reference.vertices; ++v) {
    const float* p = reference.vertex(0, v);
    at.emplace(std::array<float, 3>{p[0], p[1], p[2]}, v);
  }
  std::vector<uint32_t> map(baked.vertices);
  for (uint32_t v = 0; v < baked.vertices; ++v) {
    const float* p = baked.vertex(clip.first_frame, v);
    // Nearest by frame-0 position (the two bakes may round the last bit differently).
    uint32_t best = 0;
    double best_d = INFINITY;
    auto it = at.find({p[0], p[1], p[2]});
    if (it != at.end()) {
      map[v] = it->second;
      continue;
    }
    for (uint32_t r = 0; r < reference.vertices; ++r) {
      const float* q = reference.vertex(0, r);
      const double d = double(p[0] - q[0]) * (p[0] - q[0]) + double(p[1] - q[1]) * (p[1] - q[1]) + double(p[2] - q[2]) * (p[2] - q[2]);
      if (d < best_d) best_d = d, best = r;
    }
    map[v] = best;
  }
  return map;
}

struct Sample {
  const char* file;
  const char* animation;
  const char* reference;
  bool welded;
};

class GltfSample : public ::testing::TestWithParam<Sample> {};

TEST_P(GltfSample, BakesAsTheIndependentReferenceDoes) {
  const Sample& s = GetParam();
  const std::filesystem::path glb = data_directory() / "gltf" / s.file;
  const std::filesystem::path ref = data_directory() / s.reference / s.reference;
  if (!std::filesystem::exists(glb) || !std::filesystem::exists(ref.string() + ".pc2"))
    GTEST_SKIP() << glb << " or " << ref << ".pc2 is missing: set COBRA_DATA";
  GltfReadOptions options;
  options.animations = {s.animation};
  const Animation baked = read_gltf(glb.string(), options);
  const Animation reference = read_animation(ref.string() + ".pc2", ref.string() + ".obj");
  ASSERT_EQ(baked.clips.size(), 1u);
  ASSERT_EQ(baked.frames, reference.frames);
  std::vector<uint32_t> map(baked.vertices);
  if (s.welded) {
    map = weld_map(baked, baked.clips[0], reference);
  } else {
    ASSERT_EQ(baked.vertices, reference.vertices);
    for (uint32_t v = 0; v < baked.vertices; ++v) map[v] = v;
  }
  const double worst = largest_difference(baked, baked.clips[0], reference, map);
  const double tolerance = 1e-5 * diagonal(reference);
  EXPECT_LE(worst, tolerance) << s.file << " " << s.animation << ": largest difference " << worst;
  std::printf("%s '%s': %u frames x %u vertices, largest difference %.3g (%.2g of the diagonal)\n", s.file,
              baked.clips[0].name.c_str(), baked.frames, baked.vertices, worst, worst / diagonal(reference));
}

INSTANTIATE_TEST_SUITE_P(Khronos, GltfSample,
                         ::testing::Values(Sample{"CesiumMan.glb", "0", "cesiumman", false},
                                           Sample{"Fox.glb", "Survey", "fox_survey", true},
                                           Sample{"Fox.glb", "Walk", "fox_walk", true}),
                         [](const auto& sample) { return std::string(sample.param.reference); });

}  // namespace
}  // namespace cobra
