// cobra_dec: decode a cobra stream into a PC2 or MDD point cache (plus an OBJ with the triangles) or OBJ frames.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "cobra/cobra.hpp"
#include "tool_support.hpp"

using namespace cobra;
using namespace cobra::tools;

namespace {

// The first file a write would create, for the overwrite check of OBJ sequences.
std::string first_output_file(const std::string& output) {
  if (format_from_path(output) != AnimationFormat::kObjSequence) return output;
  return sequence_file_name(output, 0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cobra_dec: decompress a cobra stream.\n"
      "OUTPUT ending in .pc2 or .mdd writes a point cache (and --mesh an OBJ of frame 0 with the triangles); a printf\n"
      "pattern such as out/f_%04d.obj writes one OBJ per frame (numbered from 0).\n"
      "Exit codes: 0 success, 1 corrupt stream or I/O error, 2 bad usage or output exists (use -f)."};
  std::string input, output, mesh;
  bool force = false, quiet = false;
  app.add_option("INPUT", input, "cobra stream, '-' for standard input")->required();
  app.add_option("-o,--output", output, "decoded animation (.pc2, .mdd, or an OBJ pattern)")->required();
  app.add_option("--mesh", mesh, "also write the triangles and frame 0 as this OBJ (point caches)");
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
    format_from_path(output);  // reject an unknown output kind before doing any work
    refuse_to_overwrite(first_output_file(output), force);
    if (!mesh.empty()) refuse_to_overwrite(mesh, force);
    Progress progress(quiet);
    progress.stage("decoding " + input);
    auto start = std::chrono::steady_clock::now();
    std::vector<uint8_t> stream = read_input_bytes(input);
    Animation animation;
    try {
      Decoder decoder(stream);
      decoder.set_threads(threads);
      animation = decoder.decode_all();
    } catch (const Error& e) {
      throw Error(e.code(), (input == "-" ? std::string("standard input") : input) + ": " + e.what());
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.stage("writing " + output);
    {
      DeferInterrupts hold;
      write_animation(output, animation, mesh);
    }
    progress.done();
    if (!quiet)
      std::fprintf(stderr, "%s: %u frames x %u vertices, %zu triangles (%.3f s)\n", input.c_str(), animation.frames,
                   animation.vertices, animation.triangles.size(), seconds);
    return kExitOk;
  });
}
