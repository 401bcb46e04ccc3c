// cobra_dec: decode a cobra stream into a PC2 or MDD point cache (plus an OBJ with the triangles) or OBJ frames.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cobra/cobra.hpp"
#include "tool_support.hpp"

using namespace cobra;
using namespace cobra::tools;

namespace {

// Frames decoded and written at a time: 4 M floats (16 MB) or one frame.
constexpr size_t kChunkValues = size_t(1) << 22;

// The first file a write would create, for the overwrite check of OBJ sequences.
std::string first_output_file(const std::string& output, bool gltf) {
  if (gltf || format_from_path(output) != AnimationFormat::kObjSequence) return output;
  return sequence_file_name(output, 0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cobra_dec: decompress a cobra stream.\n"
      "OUTPUT ending in .pc2 or .mdd writes a point cache (and --mesh an OBJ of frame 0 with the triangles); a printf\n"
      "pattern such as out/f_%04d.obj writes one OBJ per frame (numbered from 0); .glb or .gltf writes glTF: the\n"
      "mesh with its parts, attributes and materials, each clip an animation of morph targets.\n"
      "Decodes segment by segment: memory is one temporal segment and 16 MB of frames, however long the animation.\n"
      "Exit codes: 0 success, 1 corrupt stream or I/O error, 2 bad usage or output exists (use -f)."};
  std::string input, output, mesh;
  bool force = false, quiet = false;
  app.add_option("INPUT", input, "cobra stream, '-' for standard input")->required();
  app.add_option("-o,--output", output, "decoded animation (.pc2, .mdd, or an OBJ pattern)")->required();
  app.add_option("--mesh", mesh, "also write the triangles and frame 0 as this OBJ (point caches)");
  bool gltf_frames = false;
  std::string images_from;
  app.add_flag("--gltf-frames", gltf_frames,
               "glTF: one morph target per frame (default: the PCA model, 3 N_B targets and their weight tracks)");
  app.add_option("--images-from", images_from,
                 "glTF: copy the images from this glTF file (the stream's source) into the output (default: refer to "
                 "them by file name)");
  std::string clip_name;
  app.add_option("--clip", clip_name, "decode only this clip (its name, or its index in the clip table)");
  uint32_t max_bases = 0;
  app.add_option("--bases", max_bases,
                 "a preview from the first K basis vectors of each segment (cheaper, coarser; default 0: all)")
      ->check(CLI::NonNegativeNumber);
  int threads = 0;
  app.add_option("--threads", threads, "threads to use (default 0: every core; the output is the same)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("-f,--force", force, "overwrite existing output files");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return run_tool("cobra_dec", [&] {
    const std::string extension = std::filesystem::path(output).extension().string();
    const bool gltf = extension == ".glb" || extension == ".gltf";
    if (gltf && (!clip_name.empty() || max_bases || !mesh.empty()))
      throw UsageError{"--clip, --bases and --mesh are for point-cache and OBJ outputs (a glTF output holds every clip)"};
    if (!gltf && (gltf_frames || !images_from.empty())) throw UsageError{"--gltf-frames and --images-from are for glTF outputs"};
    if (!gltf) format_from_path(output);  // reject an unknown output kind before doing any work
    refuse_to_overwrite(first_output_file(output, gltf), force);
    if (!mesh.empty()) refuse_to_overwrite(mesh, force);
    Progress progress(quiet);
    progress.stage("decoding " + input);
    const auto start = std::chrono::steady_clock::now();
    // Segment by segment: memory is one segment's model and a chunk of frames, whatever the animation's length.
    std::vector<uint8_t> standard_input;
    std::unique_ptr<StreamSource> source;
    if (input == "-") {
      standard_input = read_input_bytes(input);
      source = stream_in_memory(standard_input.data(), standard_input.size(), "standard input");
    } else {
      source = open_stream_file(input);
    }
    StreamingDecoder decoder(std::move(source));
    decoder.set_threads(threads);
    if (gltf) {
      if (output == "-") throw UsageError{"a glTF output needs a file name"};
      GltfWriteOptions o;
      o.frame_targets = gltf_frames;
      o.images_from = images_from;
      progress.stage("writing " + output);
      write_gltf(output, decoder, o);
      progress.done();
      if (!quiet)
        std::fprintf(stderr, "%s: %u frames x %u vertices, %zu clips -> %s\n", input.c_str(), decoder.frames(),
                     decoder.vertices(), decoder.clips().size(), output.c_str());
      return kExitOk;
    }
    uint32_t first_frame = 0, frames = decoder.frames();
    if (!clip_name.empty()) {
      const Clip& clip = find_clip(decoder.clips(), clip_name);
      first_frame = clip.first_frame;
      frames = clip.frames;
    }
    const uint32_t vertices = decoder.vertices();
    const size_t frame_values = size_t(vertices) * 3;
    const uint32_t chunk = uint32_t(std::clamp<size_t>(kChunkValues / frame_values, 1, frames));
    std::vector<float> positions(chunk * frame_values);
    {
      DeferInterrupts hold;  // an interrupt stops at the next chunk; the unwinding removes the unfinished output
      AnimationWriter writer(output, frames, vertices, decoder.triangles(),
                             decoder.start_frame() + float(first_frame) * decoder.sample_rate(), decoder.sample_rate(),
                             mesh, decoder.attributes());
      for (uint32_t first = 0; first < frames; first += chunk) {
        hold.stop_if_interrupted();
        const uint32_t count = std::min(chunk, frames - first);
        decoder.decode_frames(first_frame + first, count, positions.data(), max_bases ? max_bases : UINT32_MAX);
        writer.write(positions.data(), count);
        progress.update("decoding " + input, double(first + count) / frames);
      }
      writer.commit();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.done();
    if (!quiet)
      std::fprintf(stderr, "%s: %u frames x %u vertices, %zu triangles, %u segments (%.3f s)\n", input.c_str(), frames,
                   vertices, decoder.triangles().size(), decoder.segment_count(), seconds);
    return kExitOk;
  });
}
