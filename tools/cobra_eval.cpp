// cobra_eval: compare a decoded animation with its original: KG, STED, maximum and RMS vertex error, and the rate.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cobra/cobra.hpp"
#include "tool_support.hpp"

using namespace cobra;
using namespace cobra::tools;

namespace {

bool is_stream(const std::string& path) { return std::filesystem::path(path).extension() == ".cobra"; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cobra_eval: error measures between ORIGINAL and DECODED (each .pc2/.mdd with a mesh, an OBJ directory or\n"
      "pattern; DECODED may also be a .cobra stream, decoded in memory). With a stream (DECODED or --stream) the rate\n"
      "is printed too. STED follows docs/METRICS.md (window 5, dt 0.0003, c = 0.3048 dt).\n"
      "Exit codes: 0 success, 1 bad input, 2 bad usage."};
  std::string original_path, decoded_path, mesh, decoded_mesh, stream_path;
  bool json = false;
  app.add_option("ORIGINAL", original_path, "the input animation")->required();
  app.add_option("DECODED", decoded_path, "the decoded animation, or a .cobra stream")->required();
  app.add_option("--mesh", mesh, "OBJ with the triangles of ORIGINAL (point caches)");
  app.add_option("--decoded-mesh", decoded_mesh, "OBJ of DECODED (default: --mesh)");
  app.add_option("--stream", stream_path, "the stream DECODED came from, for the rate");
  app.add_flag("--json", json, "print JSON instead of text");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return run_tool("cobra_eval", [&] {
    Animation original = read_animation(original_path, mesh);
    Animation decoded;
    size_t stream_bytes = 0;
    if (is_stream(decoded_path)) {
      std::vector<uint8_t> stream = read_input_bytes(decoded_path);
      stream_bytes = stream.size();
      decoded = Decoder(stream).decode_all();
    } else {
      decoded = read_animation(decoded_path, decoded_mesh.empty() ? mesh : decoded_mesh);
    }
    if (!stream_path.empty()) stream_bytes = std::filesystem::file_size(stream_path);
    if (decoded.frames != original.frames || decoded.vertices != original.vertices)
      throw Error(ErrorCode::kBadInput, decoded_path + ": " + std::to_string(decoded.frames) + " frames of " +
                                            std::to_string(decoded.vertices) + " vertices, the original has " +
                                            std::to_string(original.frames) + " of " + std::to_string(original.vertices));
    const double diagonal = bounding_box_diagonal(original);
    const Sted s = sted(original, decoded);
    nlohmann::json j;
    j["frames"] = original.frames;
    j["vertices"] = original.vertices;
    j["kg_error"] = kg_error(original, decoded);
    j["sted"] = {{"spatial", s.spatial}, {"temporal", s.temporal}, {"combined", s.combined}};
    j["max_error"] = max_vertex_error(original, decoded);
    j["rms_error"] = rms_vertex_error(original, decoded);
    j["bbox_diagonal"] = diagonal;
    j["max_error_relative"] = j["max_error"].get<double>() / diagonal;
    j["rms_error_relative"] = j["rms_error"].get<double>() / diagonal;
    if (stream_bytes) {
      j["bytes"] = stream_bytes;
      j["bpfv"] = 8.0 * double(stream_bytes) / (double(original.frames) * original.vertices);
    }
    if (json) {
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("frames %u, vertices %u\n", original.frames, original.vertices);
      std::printf("KG error          %.6f\n", j["kg_error"].get<double>());
      std::printf("STED              %.6g (spatial %.6g, temporal %.6g)\n", s.combined, s.spatial, s.temporal);
      std::printf("max vertex error  %.6g  (%.3e of the bbox diagonal %.6g)\n", j["max_error"].get<double>(),
                  j["max_error_relative"].get<double>(), diagonal);
      std::printf("RMS vertex error  %.6g  (%.3e of the bbox diagonal)\n", j["rms_error"].get<double>(),
                  j["rms_error_relative"].get<double>());
      if (stream_bytes) std::printf("rate              %.4f bpfv (%zu bytes)\n", j["bpfv"].get<double>(), stream_bytes);
    }
    return kExitOk;
  });
}
