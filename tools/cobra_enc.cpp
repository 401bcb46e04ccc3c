// cobra_enc: encode an animation (PC2 / MDD with an OBJ, or an OBJ sequence) into a cobra stream.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "cobra/cobra.hpp"
#include "tool_support.hpp"

using namespace cobra;
using namespace cobra::tools;

namespace {

nlohmann::json stats_json(const EncodeReport& r, const EncodeOptions& o, double seconds, double read_seconds) {
  nlohmann::json j;
  j["frames"] = r.frames;
  j["vertices"] = r.vertices;
  j["triangles"] = r.triangles;
  j["total_bytes"] = r.total_bytes;
  j["section_bytes"] = r.section_bytes;
  j["bpfv"] = r.bpfv;
  j["kg_error"] = r.kg_error;
  j["max_error"] = r.max_error;
  j["target_kg"] = r.target.rfind("kg<=", 0) == 0 ? o.target_kg : 0.0;  // 0: the target was another, or none
  j["bases"] = r.bases;
  j["clusters"] = r.clusters;
  j["coefficient_step"] = r.coefficient_step;
  j["basis_step"] = r.basis_step;
  j["means_step"] = r.means_step;
  j["power_law"] = {{"k", r.power_law_k}, {"q", r.power_law_q}, {"a", r.power_law_a}};
  j["basis_coding"] = o.basis_coding == BasisCoding::kCobra ? "cobra" : o.basis_coding == BasisCoding::kFloat32 ? "float32" : "float64";
  j["predictor_orders"] = r.predictor_orders;
  j["means_predictor_order"] = r.means_predictor_order;
  j["means_bytes"] = r.means_bytes;
  j["target"] = r.target;
  j["target_met"] = r.target_met;
  j["search"] = {{"trial_encodes", r.trial_encodes},
                 {"bases_tried", r.bases_tried},
                 {"bases_estimated", r.bases_estimated},
                 {"bases_out_of_reach", r.bases_out_of_reach}};
  j["segments"] = nlohmann::json::array();
  for (const SegmentReport& s : r.segments)
    j["segments"].push_back({{"first_frame", s.first_frame}, {"frames", s.frames}, {"bases", s.bases},
                             {"bytes", s.bytes}, {"kg_error", s.kg_error}, {"max_error", s.max_error},
                             {"first_frame_max_error", s.first_frame_max_error},
                             {"last_frame_max_error", s.last_frame_max_error}, {"seam_jump", s.seam_jump},
                             {"search_start_bases", s.search_start_bases},
                             {"highest_bases_weighed", s.highest_bases_weighed},
                             {"basis_refits", s.basis_refits}});
  j["clips"] = nlohmann::json::array();
  for (const Clip& c : r.clips) j["clips"].push_back({{"name", c.name}, {"first_frame", c.first_frame}, {"frames", c.frames}, {"frame_rate", c.frame_rate}});
  j["clip_basis"] = o.clip_basis == ClipBasis::kShared ? "shared" : o.clip_basis == ClipBasis::kSeparate ? "separate" : "auto";
  j["coefficient_rounding"] = o.coefficient_rounding == CoefficientRounding::kNearest ? "nearest" : "rd";
  if (o.basis_refits == kBasisRefitsBySize)
    j["basis_refits"] = "auto";
  else
    j["basis_refits"] = o.basis_refits;
  j["encode_seconds"] = seconds;      // reading (and baking a glTF) included
  j["read_seconds"] = read_seconds;   // reading the input, or baking a glTF, alone
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cobra_enc: compress an animated triangle mesh (PCA + COBRA basis coding).\n"
      "INPUT is a .pc2 or .mdd point cache (with --mesh for the triangles), a directory of per-frame .obj files, a\n"
      "printf pattern such as frames/f_%04d.obj, or a glTF file (.glb, .gltf: every animation baked, each a clip).\n"
      "Give one target: --kg (default 0.15), --max-error, --bpfv or --size. The encoder searches N_B and both\n"
      "quantisation steps for the lowest rate that meets it (for --bpfv/--size: the lowest error that fits); each of\n"
      "--bases, --coef-step, --basis-step fixes that knob instead.\n"
      "Exit codes: 0 success, 1 bad input or I/O error, 2 bad usage or output exists (use -f)."};
  std::string input, mesh, output, stats_path;
  EncodeOptions options;
  bool force = false, quiet = false;
  app.add_option("INPUT", input, "animation to encode")->required();
  app.add_option("--mesh", mesh, "OBJ with the triangles (and frame 0) of a point cache");
  app.add_option("-o,--output", output, "output stream, '-' for standard output")->required();
  auto* kg = app.add_option("--kg", options.target_kg, "target: KG error at most this (default 0.15)")
                 ->check(CLI::PositiveNumber);
  auto* max_error = app.add_option("--max-error", options.target_max_error,
                                   "target: no vertex further than this from its input, scene units")
                        ->check(CLI::PositiveNumber);
  auto* bpfv = app.add_option("--bpfv", options.target_bpfv, "target: at most this many bits per frame per vertex")
                   ->check(CLI::PositiveNumber);
  auto* size = app.add_option("--size", options.target_bytes, "target: a stream of at most this many bytes")
                   ->check(CLI::PositiveNumber);
  kg->excludes(max_error)->excludes(bpfv)->excludes(size);
  max_error->excludes(bpfv)->excludes(size);
  bpfv->excludes(size);
  app.add_option("--bases", options.bases, "number of PCA basis vectors N_B")->check(CLI::PositiveNumber);
  app.add_option("--coef-step", options.coefficient_step, "coefficient quantisation step, scene units")
      ->check(CLI::PositiveNumber);
  app.add_option("--basis-step", options.basis_step, "COBRA basis quantisation constant Q (Eq. 19)")
      ->check(CLI::PositiveNumber);
  add_enum_option(app, "--basis-coding", options.basis_coding,
                  {{"cobra", BasisCoding::kCobra}, {"float32", BasisCoding::kFloat32}, {"float64", BasisCoding::kFloat64}},
                  "cobra (default), or float32/float64: the basis stored raw, as most PCA codecs do");
  add_enum_option(app, "--basis-quantisation", options.basis_quantisation,
                  {{"cobra", BasisQuantisation::kCobra}, {"cobra-exact", BasisQuantisation::kCobraExact},
                   {"uniform", BasisQuantisation::kUniform}, {"inverse-eigenvalue", BasisQuantisation::kInverseEigenvalue}},
                  "cobra (default: Eq. 19 through the power law), cobra-exact, uniform (Amjoun) or inverse-eigenvalue "
                  "(Heu)");
  add_enum_option(app, "--basis-prediction", options.basis_prediction,
                  {{"cobra", BasisPrediction::kCobra}, {"cob1", BasisPrediction::kPhysical1},
                   {"cob2", BasisPrediction::kPhysical2}, {"cob3", BasisPrediction::kPhysical3},
                   {"cob4", BasisPrediction::kPhysical4}, {"lpc1", BasisPrediction::kLpc1}, {"lpc2", BasisPrediction::kLpc2},
                   {"lpc3", BasisPrediction::kLpc3}, {"lpc4", BasisPrediction::kLpc4}, {"none", BasisPrediction::kNone}},
                  "cobra (default: per vector the best physical predictor), cob1..cob4 (one physical predictor), "
                  "lpc1..lpc4, or none");
  add_enum_option(app, "--coefficient-rounding", options.coefficient_rounding,
                  {{"rd", CoefficientRounding::kRateDistortion}, {"nearest", CoefficientRounding::kNearest}},
                  "rd (default: towards the prediction where rate and distortion say so) or nearest");
  // A count, or "auto": kBasisRefitsBySize, which no count spells.
  app.add_option_function<std::string>(
         "--basis-refits",
         [&](const std::string& value) {
           options.basis_refits = value == "auto" ? kBasisRefitsBySize : uint32_t(std::stoul(value));
         },
         "fit the basis and means again to the quantised coefficients this many times, 0.." +
             std::to_string(kMaxBasisRefits) +
             " (default: auto, by the segment's size: 16 on the smallest clips, 2 from 2^19 samples 3FV up; 0: "
             "the PCA basis, as the paper codes it)")
      ->check(CLI::IsMember({"auto"}) | CLI::Range(0u, kMaxBasisRefits));
  app.add_option("--segment-frames", options.segment_frames,
                 "cut temporal segments of about this many frames, each its own PCA (default: chosen per window of "
                 "up to 1024 frames by a rate model)")
      ->check(CLI::PositiveNumber);
  app.add_option("--clusters", options.clusters,
                 "group the vertices into up to this many clusters, each with a PCA of its own (default: one per "
                 "800 vertices, none when a knob is given; 1: one PCA over all vertices)")
      ->check(CLI::Range(1u, 64u));
  std::string clips_path;
  float fps = 0;
  app.add_option("--clips", clips_path,
                 "name the clips of a point cache: a file of lines 'name first count [fps]', or a JSON array of "
                 "{name, first, count, fps}");
  app.add_option("--fps", fps,
                 "glTF: sampling rate of its animations (default 30); point caches: their frames per second "
                 "(default: unknown)")
      ->check(CLI::PositiveNumber);
  GltfReadOptions gltf;
  app.add_option("--mesh-node", gltf.mesh_nodes, "glTF: bake only this mesh node (repeatable; default: every one)");
  app.add_option("--animation", gltf.animations,
                 "glTF: bake only this animation, by name or index (repeatable; default: all, each a clip)");
  add_enum_option(app, "--clip-basis", options.clip_basis,
                  {{"auto", ClipBasis::kAuto}, {"shared", ClipBasis::kShared}, {"separate", ClipBasis::kSeparate}},
                  "auto (default: whichever the rate model prefers), shared (one PCA over whole clips) or separate");
  std::string frame_range;
  app.add_option("--frames", frame_range,
                 "encode frames A to B (A:B, B excluded) only, as a stream of their own for cobra_cat to join; KG stays "
                 "relative to the whole input (which is scanned for it), so ranges along the encoder's windows join "
                 "into the whole encode's stream");
  app.add_option("--threads", options.threads, "threads to use (default 0: every core; the stream is the same)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--stats", stats_path, "write encoding statistics as JSON ('-' for standard output)");
  app.add_flag("-f,--force", force, "overwrite existing output files");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return run_tool("cobra_enc", [&] {
    refuse_to_overwrite(output, force);
    if (!stats_path.empty()) refuse_to_overwrite(stats_path, force);
    Progress progress(quiet);
    progress.stage("reading " + input);
    auto start = std::chrono::steady_clock::now();
    EncodeReport report;
    std::vector<uint8_t> stream;
    double read_seconds = 0;
    auto encoding = [&](uint32_t frames, uint32_t vertices) {
      read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string what = std::to_string(frames) + " frames x " + std::to_string(vertices) + " vertices";
      progress.stage("encoding " + what);
      options.progress = [&progress, what](double done, const char* stage) { progress.update(std::string(stage) + " " + what, done); };
    };
    // The clips: from --clips, or with --fps one over every frame, named after the input. With --frames, the range
    // encode takes the clips' parts within it.
    auto name_clips = [&](Animation& a, uint32_t frames) {
      if (!clips_path.empty()) a.clips = read_clip_file(clips_path);
      else if (fps > 0) a.clips = {Clip{input_stem(input), 0, frames, 0}};
      for (Clip& c : a.clips)
        if (c.frame_rate == 0) c.frame_rate = fps;
    };
    // --frames A:B: the range, and the whole input's statistics (a scan of every frame).
    auto take_range = [&](FrameSource& source, Animation& a) {
      if (frame_range.empty()) return;
      const size_t colon = frame_range.find(':');
      char* end = nullptr;
      const unsigned long first = colon == std::string::npos ? 0 : std::strtoul(frame_range.c_str(), &end, 10);
      const unsigned long last = colon == std::string::npos ? 0 : std::strtoul(frame_range.c_str() + colon + 1, &end, 10);
      if (colon == std::string::npos || !(first < last) || last > source.frames() || (end && *end))
        throw UsageError{"--frames takes A:B with 0 <= A < B <= " + std::to_string(source.frames()) + ", not " + frame_range};
      options.first_frame = uint32_t(first);
      options.frame_count = uint32_t(last - first);
      options.whole = whole_statistics({scan_frames(source)});
      a.clips = clips_in_range(a.clips, options.first_frame, options.frame_count);
    };
    if (input != "-" && is_gltf_file(input)) {
      if (fps > 0) gltf.frame_rate = fps;
      if (!clips_path.empty()) throw UsageError{"--clips is for point caches: a glTF's animations are its clips"};
      Animation animation = read_gltf(input, gltf);
      encoding(animation.frames, animation.vertices);
      if (!frame_range.empty()) throw UsageError{"--frames is for point caches and OBJ sequences"};
      stream = encode(animation, options, &report);
    } else if (format_from_path(input) == AnimationFormat::kObjSequence) {
      Animation animation = read_animation(input, mesh);
      name_clips(animation, animation.frames);
      encoding(animation.frames, animation.vertices);
      const std::unique_ptr<FrameSource> source = animation_frames(animation);
      take_range(*source, animation);
      stream = encode(*source, animation, options, &report);
    } else {
      // Point caches stream: the encoder reads a window of frames at a time, never the whole file.
      std::unique_ptr<FrameSource> frames = open_point_cache(input);
      Animation layout = point_cache_mesh(input, mesh, frames->vertices());
      name_clips(layout, frames->frames());
      encoding(frames->frames(), frames->vertices());
      take_range(*frames, layout);
      stream = encode(*frames, layout, options, &report);
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.stage("writing " + output);
    write_output_bytes(output, stream);
    if (!stats_path.empty()) {
      std::string text = stats_json(report, options, seconds, read_seconds).dump(2) + "\n";
      write_output_bytes(stats_path, std::vector<uint8_t>(text.begin(), text.end()));
    }
    progress.done();
    if (!report.target_met)
      std::fprintf(stderr, "cobra_enc: warning: %s: target %s cannot be reached; wrote the closest (KG %.4g, max error %.4g)\n",
                   input.c_str(), report.target.c_str(), report.kg_error, report.max_error);
    if (!quiet)
      std::fprintf(stderr, "%s: %u frames x %u vertices -> %zu bytes, %.4f bpfv, KG %.4f, max error %.4g, N_B %u%s (%.2f s)\n",
                   input.c_str(), report.frames, report.vertices, report.total_bytes, report.bpfv, report.kg_error,
                   report.max_error, report.bases,
                   report.segments.size() > 1 ? (" at most, " + std::to_string(report.segments.size()) + " segments").c_str() : "",
                   seconds);
    return kExitOk;
  });
}
