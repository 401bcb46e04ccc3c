// Writes seed corpora for the fuzz targets from procedural animations (never from research data):
//   cobra_fuzz_corpus DIR  ->  DIR/decode_stream, DIR/read_pc2, DIR/read_mdd, DIR/read_obj, DIR/roundtrip
#include <cmath>
#include <filesystem>
#include <string>

#include "cobra/cobra.hpp"
#include "io/obj_file.hpp"
#include "io/point_cache.hpp"
#include "procedural_animation.hpp"

namespace fs = std::filesystem;
using namespace cobra;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const fs::path root = argv[1];
  for (const char* d : {"decode_stream", "read_pc2", "read_mdd", "read_obj", "roundtrip"}) fs::create_directories(root / d);
  int n = 0;
  for (uint32_t frames : {1u, 3u, 9u})
    for (uint32_t side : {2u, 4u, 7u}) {
      procedural::SheetOptions o;
      o.columns = side, o.rows = side, o.frames = frames;
      o.components = 1 + n % 2, o.unreferenced = n % 3, o.degenerate = n % 2, o.bow_tie = n % 4 == 1;
      Animation a = procedural::make_sheet_animation(o);
      const std::string name = "seed" + std::to_string(n++);
      EncodeOptions options;
      options.target_kg = n % 2 ? 0.5 : 0.05;
      options.segment_frames = frames == 9 && n % 2 ? 3 : 0;  // some streams of several segments
      write_file_atomically((root / "decode_stream" / name).string(), encode(a, options));
      write_file_atomically((root / "read_pc2" / name).string(), point_cache_bytes(AnimationFormat::kPc2, a));
      write_file_atomically((root / "read_mdd" / name).string(), point_cache_bytes(AnimationFormat::kMdd, a));
      write_file_atomically((root / "read_obj" / name).string(), obj_bytes(a.vertex(0, 0), a.vertices, a.triangles));
      // The round-trip target's own layout: F-1, V-1, T, indices, int8 positions.
      if (a.vertices <= 64 && a.frames <= 16) {
        std::vector<uint8_t> seed = {uint8_t(a.frames - 1), uint8_t(a.vertices - 1),
                                     uint8_t(std::min<size_t>(a.triangles.size(), 127))};
        for (size_t t = 0; t < seed[2]; ++t)
          for (uint32_t i : a.triangles[t]) seed.push_back(uint8_t(i));
        for (float p : a.positions) seed.push_back(uint8_t(int8_t(std::lround(p * 16))));
        write_file_atomically((root / "roundtrip" / name).string(), seed);
      }
    }
  return 0;
}
