// Writes seed corpora for the fuzz targets from procedural animations (never from research data):
//   cobra_fuzz_corpus DIR  ->  DIR/decode_stream, DIR/read_pc2, DIR/read_mdd, DIR/read_obj, DIR/roundtrip
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "cobra/cobra.hpp"
#include "io/obj_file.hpp"
#include "io/point_cache.hpp"
#include "procedural_animation.hpp"

namespace fs = std::filesystem;
using namespace cobra;

// The first sheet cut along column `cut` as exporters cut UV seams: the cells right of it use copies of that column's
// vertices (appended after the others), so its streams carry a twin map and predictions across the seam.
Animation with_seam(const Animation& a, uint32_t columns, uint32_t rows, uint32_t cut) {
  Animation b = a;
  b.vertices = a.vertices + rows;
  b.positions.assign(size_t(a.frames) * b.vertices * 3, 0.0f);
  for (uint32_t f = 0; f < a.frames; ++f) {
    for (uint32_t v = 0; v < a.vertices; ++v) std::copy_n(a.vertex(f, v), 3, b.vertex(f, v));
    for (uint32_t r = 0; r < rows; ++r) std::copy_n(a.vertex(f, r * columns + cut), 3, b.vertex(f, a.vertices + r));
  }
  for (Triangle& t : b.triangles) {
    bool right_of_cut = true, on_cut = false;
    for (uint32_t i : t) {
      right_of_cut = right_of_cut && i < columns * rows && i % columns >= cut;
      on_cut = on_cut || (i < columns * rows && i % columns == cut);
    }
    if (!right_of_cut || !on_cut) continue;
    for (uint32_t& i : t)
      if (i % columns == cut) i = a.vertices + i / columns;
  }
  return b;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const fs::path root = argv[1];
  for (const char* d : {"decode_stream", "read_pc2", "read_mdd", "read_obj", "read_gltf", "roundtrip"})
    fs::create_directories(root / d);
  int n = 0;
  for (uint32_t frames : {1u, 3u, 9u})
    for (uint32_t side : {2u, 4u, 7u}) {
      procedural::SheetOptions o;
      o.columns = side, o.rows = side, o.frames = frames;
      o.components = 1 + n % 2, o.unreferenced = n % 3, o.degenerate = n % 2, o.bow_tie = n % 4 == 1;
      Animation a = procedural::make_sheet_animation(o);
      if (side >= 4 && n % 2 == 0 && !o.bow_tie) a = with_seam(a, side, side, side / 2);
      const std::string name = "seed" + std::to_string(n++);
      // Some with what the optional sections carry: clips, attributes (per vertex, or per corner), parts, materials.
      if (n % 3 == 1 && frames > 1) a.clips = {{"a", 0, frames / 2 + 1, 30}, {"b", frames / 2 + 1, frames - frames / 2 - 1, 24}};
      if (!a.clips.empty() && a.clips.back().frames == 0) a.clips.pop_back();
      if (n % 2 == 0) {
        a.attributes.texcoords.push_back(std::vector<float>(size_t(a.vertices) * 2));
        for (size_t i = 0; i < a.attributes.texcoords[0].size(); ++i) a.attributes.texcoords[0][i] = float(i % 7) / 7;
        a.attributes.colors.assign(size_t(a.vertices) * 4, 0.5f);
        a.attributes.normals.assign(size_t(a.vertices) * 3, 0.0f);
        for (size_t v = 0; v < a.vertices; ++v) a.attributes.normals[3 * v + 2] = 1;
        a.parts = {{"p", 0, a.vertices, 0, 1u | MeshPart::kHasColors | MeshPart::kHasNormals}};
        a.materials = R"({"materials":[{"name":"m"}]})";
      } else if (n % 3 == 0) {
        a.attributes.corner_texcoords = {0, 0, 1, 0, 0, 1};
        for (size_t t = 0; t < a.triangles.size(); ++t) a.attributes.corner_texcoord_indices.insert(a.attributes.corner_texcoord_indices.end(), {0, 1, 2});
      }
      EncodeOptions options;
      options.target_kg = n % 2 ? 0.5 : 0.05;
      options.segment_frames = frames == 9 && n % 2 ? 3 : 0;  // some streams of several segments
      options.clusters = side >= 4 && n % 3 != 1 ? 2 + n % 2 : 0;  // some with vertex clusters
      const std::vector<uint8_t> stream = encode(a, options);
      write_file_atomically((root / "decode_stream" / name).string(), stream);
      // The stream written back as glTF: binary and JSON seeds for the glTF reader.
      if (frames > 1) {
        StreamingDecoder decoder(stream_in_memory(stream.data(), stream.size()));
        const fs::path glb = root / "read_gltf" / (name + ".glb");
        write_gltf(glb.string(), decoder, GltfWriteOptions{n % 2 == 0, ""});
        write_gltf((root / "read_gltf" / (name + ".gltf")).string(), decoder);
      }
      write_file_atomically((root / "read_pc2" / name).string(), point_cache_bytes(AnimationFormat::kPc2, a));
      write_file_atomically((root / "read_mdd" / name).string(), point_cache_bytes(AnimationFormat::kMdd, a));
      write_file_atomically((root / "read_obj" / name).string(),
                            obj_bytes(a.vertex(0, 0), a.vertices, a.triangles, &a.attributes));
      // The round-trip target's own layout: F-1, V-1, T, indices, int8 positions.
      if (a.vertices <= 64 && a.frames <= 16) {
        std::vector<uint8_t> seed = {uint8_t((a.frames - 1) | (n % 4) << 4), uint8_t(a.vertices - 1),
                                     uint8_t(std::min<size_t>(a.triangles.size(), 127))};
        for (size_t t = 0; t < seed[2]; ++t)
          for (uint32_t i : a.triangles[t]) seed.push_back(uint8_t(i));
        for (float p : a.positions) seed.push_back(uint8_t(int8_t(std::lround(p * 16))));
        write_file_atomically((root / "roundtrip" / name).string(), seed);
      }
    }
  return 0;
}
