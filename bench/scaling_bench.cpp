// Speed and memory as F and V grow, and segment-by-segment playback. Clips are built from the shared data (a clip looped back and forth to F frames,
// tiled side by side with time offsets to multiply V) and from the procedural wave sheet. Each encode runs in a
// child process so its peak memory (ru_maxrss) can be read against the raw input size.
//   build/bench/cobra_scaling_bench [--benchmark_filter=...]
//   COBRA_SCALING_LARGE=1 adds 2000/4000 frames and 99k vertices.
// After the run it prints the growth exponents of encode and decode time in F and in V (log-log least squares).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <type_traits>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"

using namespace cobra;

namespace {

Animation shared_clip(const std::string& name) {
  const std::string base = (bench::data_directory() / name / name).string();
  return read_animation(base + ".pc2", base + ".obj");
}

// `copies` copies of a shared clip side by side, each starting 37 frames later, played back and forth to `frames`.
Animation tiled_clip(const std::string& name, uint32_t frames, uint32_t copies) {
  const Animation clip = shared_clip(name);
  float lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < clip.positions.size(); i += 3) lo = std::min(lo, clip.positions[i]), hi = std::max(hi, clip.positions[i]);
  Animation a;
  a.frames = frames;
  a.vertices = clip.vertices * copies;
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  for (uint32_t c = 0; c < copies; ++c) {
    const Animation copy = procedural::played_back_and_forth(clip, frames, 37 * c);
    for (uint32_t f = 0; f < frames; ++f)
      for (uint32_t v = 0; v < clip.vertices; ++v)
        for (int k = 0; k < 3; ++k)
          a.vertex(f, c * clip.vertices + v)[k] = copy.vertex(f, v)[k] + (k == 0 ? 1.1f * (hi - lo) * c : 0.0f);
    for (const Triangle& t : clip.triangles)
      a.triangles.push_back({t[0] + c * clip.vertices, t[1] + c * clip.vertices, t[2] + c * clip.vertices});
  }
  return a;
}

// Runs `work` in a child process and returns what it returned, with the child's peak resident memory in MB (0 and
// a default Result if the child failed). Every measurement runs in a child: the parent never starts OpenMP threads,
// after which forked children that use OpenMP could hang.
template <class Result, class Work>
std::pair<Result, double> in_child(Work work) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const Result r = work();
    if (write(fds[1], &r, sizeof r) != ssize_t(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Result r;
  const bool got = read(fds[0], &r, sizeof r) == ssize_t(sizeof r);
  close(fds[0]);
  int status = 0;
  struct rusage usage;
  wait4(pid, &status, 0, &usage);
  if (!got) return {};
  return {r, double(usage.ru_maxrss) / 1e3};  // kilobytes on Linux
}

struct ChildResult {
  double seconds = 0, decode_seconds = 0, peak_mb = 0, decode_peak_mb = 0, raw_mb = 0, bpfv = 0, kg = 0;
  uint32_t segments = 0, bases = 0;
};

struct DecodeResult {
  double seconds = 0;
};

// Builds the clip and encodes it in a child process; then, in another, opens the stream and decodes every frame
// (every core). Each child's peak memory is its own.
template <class Make>
ChildResult encode_in_child(Make make, const EncodeOptions& options, const std::string& kept_stream_path = "") {
  const std::string path = kept_stream_path.empty() ? "/tmp/cobra_scaling_child.cobra" : kept_stream_path;
  auto [r, peak_mb] = in_child<ChildResult>([&] {
    Animation a = make();
    ChildResult c;
    c.raw_mb = double(a.positions.size()) * 4 / 1e6;
    EncodeReport report;
    const auto start = std::chrono::steady_clock::now();
    std::vector<uint8_t> stream = encode(a, options, &report);
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    c.bpfv = report.bpfv, c.kg = report.kg_error;
    c.segments = uint32_t(report.segments.size()), c.bases = report.bases;
    write_file_atomically(path, stream);
    return c;
  });
  r.peak_mb = peak_mb;
  auto [decoded, decode_peak_mb] = in_child<DecodeResult>([&] {
    const auto start = std::chrono::steady_clock::now();
    Decoder decoder(read_file_bytes(path));
    decoder.set_threads(0);
    benchmark::DoNotOptimize(decoder.decode_all().positions.data());
    return DecodeResult{std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  });
  r.decode_seconds = decoded.seconds;
  r.decode_peak_mb = decode_peak_mb;
  if (kept_stream_path.empty()) std::remove(path.c_str());
  return r;
}

std::map<std::string, std::vector<std::pair<double, double>>> growth;  // series -> (size, encode s)
std::map<std::string, std::vector<std::pair<double, double>>> decode_growth;  // series -> (size, decode s)

void report(benchmark::State& state, const ChildResult& r) {
  state.SetIterationTime(r.seconds);
  state.counters["encode_s"] = r.seconds;
  state.counters["decode_s"] = r.decode_seconds;  // open and decode every frame
  state.counters["decode_peak_MB"] = r.decode_peak_mb;
  state.counters["peak_MB"] = r.peak_mb;
  state.counters["raw_MB"] = r.raw_mb;
  state.counters["memory_over_raw"] = r.peak_mb / std::max(r.raw_mb, 1e-9);
  state.counters["bpfv"] = r.bpfv;
  state.counters["kg"] = r.kg;
  state.counters["segments"] = r.segments;
  state.counters["bases"] = r.bases;
}

EncodeOptions at_kg(double kg) {
  EncodeOptions o;
  o.target_kg = kg;
  return o;
}

void BM_EncodeFrames(benchmark::State& state) {
  const uint32_t frames = uint32_t(state.range(0));
  for (auto _ : state) {
    ChildResult r = encode_in_child([&] { return tiled_clip("pdance", frames, 1); }, at_kg(0.1));
    report(state, r);
    growth["F (pdance, V 7061)"].push_back({double(frames), r.seconds});
    decode_growth["F (pdance, V 7061)"].push_back({double(frames), r.decode_seconds});
  }
}

void BM_EncodeVertices(benchmark::State& state) {
  const uint32_t copies = uint32_t(state.range(0));
  for (auto _ : state) {
    ChildResult r = encode_in_child([&] { return tiled_clip("pdance", 200, copies); }, at_kg(0.1));
    report(state, r);
    growth["V (pdance tiled, F 200)"].push_back({7061.0 * copies, r.seconds});
    decode_growth["V (pdance tiled, F 200)"].push_back({7061.0 * copies, r.decode_seconds});
  }
}

void BM_EncodeWaveSheet(benchmark::State& state) {
  const uint32_t side = uint32_t(state.range(0));
  for (auto _ : state) {
    ChildResult r = encode_in_child([&] { return procedural::make_sheet_animation({side, side, 300}); }, at_kg(0.1));
    report(state, r);
    growth["V (wave sheet, F 300)"].push_back({double(side) * side, r.seconds});
    decode_growth["V (wave sheet, F 300)"].push_back({double(side) * side, r.decode_seconds});
  }
}

struct DecodeSpeed {
  double all_frames_s = 0, vertex_positions_per_s = 0, one_frame_ms = 0, one_frame_ms_1_thread = 0, gemm_bound = 0;
};

// Full and single-frame decode of a stream file, and the GEMM bound of the decode. Run in a child: a process whose
// OpenMP threads have run cannot fork children that use OpenMP (libgomp is not fork-safe), and later benchmarks
// fork.
DecodeSpeed decode_speed(const std::string& path) {
  DecodeSpeed speed;
  Decoder d(read_file_bytes(path));
  d.set_threads(0);
  std::vector<float> all(size_t(d.frames()) * d.vertices() * 3);
  double full = INFINITY;
  for (int run = 0; run < 3; ++run) {  // the best of three (this machine's memory bandwidth varies)
    const auto start = std::chrono::steady_clock::now();
    d.decode_frames(0, d.frames(), all.data());
    full = std::min(full, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  speed.all_frames_s = full;
  speed.vertex_positions_per_s = double(d.frames()) * d.vertices() / full;
  for (int threads : {1, 0}) {
    d.set_threads(threads);
    std::mt19937 rng(1);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 50; ++i) d.decode_frame(uint32_t(rng() % d.frames()), all.data());
    (threads == 1 ? speed.one_frame_ms_1_thread : speed.one_frame_ms) =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 50 * 1e3;
  }
  // The decode's GEMM bound: Eigen's float GEMM rate (threaded by OpenMP here) on the decode's shapes, as
  // vertex-positions per second.
  const Eigen::Index n = d.bases(), V = d.vertices();
  Eigen::MatrixXf basis = Eigen::MatrixXf::Random(3 * 100, n), coefficients = Eigen::MatrixXf::Random(n, V);
  Eigen::MatrixXf out(3 * 100, V);
  double gemm = INFINITY;
  for (int run = 0; run < 4; ++run) {  // the best of four, the first also touching `out`
    const auto start = std::chrono::steady_clock::now();
    out.noalias() = basis * coefficients;
    gemm = std::min(gemm, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    benchmark::DoNotOptimize(out.data());
  }
  speed.gemm_bound = 100.0 * double(V) / gemm;
  return speed;
}

// The figure: 1000 frames x 35k vertices at KG 0.1; then decoding it, and one PCA over the whole clip.
void BM_Clip1000x35k(benchmark::State& state) {
  const std::string path = "/tmp/cobra_scaling_1000x35k.cobra";
  auto make = [] { return tiled_clip("pdance", 1000, 5); };
  for (auto _ : state) {
    ChildResult r = encode_in_child(make, at_kg(0.1), path);
    report(state, r);
    EncodeOptions one_pca = at_kg(0.1);
    one_pca.segment_frames = 1000;
    ChildResult whole = encode_in_child(make, one_pca);
    state.counters["one_pca_bpfv"] = whole.bpfv;
    const DecodeSpeed speed = in_child<DecodeSpeed>([&] { return decode_speed(path); }).first;
    state.counters["decode_all_frames_s"] = speed.all_frames_s;
    state.counters["decode_Mvertex_per_s"] = speed.vertex_positions_per_s / 1e6;
    state.counters["one_frame_ms_1_thread"] = speed.one_frame_ms_1_thread;
    state.counters["one_frame_ms"] = speed.one_frame_ms;
    state.counters["gemm_bound_Mvertex_per_s"] = speed.gemm_bound / 1e6;
    state.counters["decode_over_gemm_bound"] = speed.vertex_positions_per_s / speed.gemm_bound;
  }
  std::remove(path.c_str());
}

// Playing a long stream of several segments frame by frame from its file: the StreamingDecoder (one segment held)
// against the Decoder (the stream and every segment's model held). Each in a child process, for its peak memory.
struct PlaybackResult {
  double seconds = 0, held_mb = 0;
  uint32_t frames = 0, segments = 0;
};

template <class Open>
PlaybackResult play_every_frame(Open open) {
  const auto start = std::chrono::steady_clock::now();  // opening counts: the Decoder decodes every segment there
  auto decoder = open();
  std::vector<float> frame(size_t(decoder->vertices()) * 3);
  PlaybackResult r;
  for (uint32_t f = 0; f < decoder->frames(); ++f) {
    decoder->decode_frame(f, frame.data());
    if constexpr (std::is_same_v<std::decay_t<decltype(*decoder)>, StreamingDecoder>)
      r.held_mb = std::max(r.held_mb, double(decoder->resident_bytes()) / 1e6);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.frames = decoder->frames();
  r.segments = decoder->segment_count();
  return r;
}

void BM_StreamedPlayback(benchmark::State& state) {
  const std::string path = "/tmp/cobra_scaling_playback.cobra";
  EncodeOptions o = at_kg(0.1);
  o.segment_frames = 125;
  for (auto _ : state) {
    const ChildResult encoded = encode_in_child([] { return tiled_clip("pdance", 1000, 5); }, o, path);
    state.counters["raw_MB"] = encoded.raw_mb;
    state.counters["stream_MB"] = double(std::filesystem::file_size(path)) / 1e6;
    auto [streamed, streamed_peak] = in_child<PlaybackResult>(
        [&] { return play_every_frame([&] { return std::make_unique<StreamingDecoder>(open_stream_file(path)); }); });
    auto [whole, whole_peak] = in_child<PlaybackResult>(
        [&] { return play_every_frame([&] { return std::make_unique<Decoder>(read_file_bytes(path)); }); });
    state.SetIterationTime(streamed.seconds);
    state.counters["segments"] = streamed.segments;
    state.counters["streaming_peak_MB"] = streamed_peak;
    state.counters["decoder_peak_MB"] = whole_peak;
    state.counters["streaming_held_MB"] = streamed.held_mb;  // its own count: triangles, traversal, one model
    state.counters["streaming_fps"] = streamed.frames / streamed.seconds;
    state.counters["decoder_fps"] = whole.frames / whole.seconds;
  }
  std::remove(path.c_str());
}

// Segments where the motion changes: the fox walking (back and forth) for 200 frames, then surveying for 200, on one
// mesh; the automatic choice, one PCA, and fixed segments of 200 and 100 frames, at KG 0.1.
struct ChangingMotionRates {
  double automatic = 0, one_pca = 0, fixed200 = 0, fixed100 = 0;
  uint32_t automatic_segments = 0;
};

void BM_ChangingMotion(benchmark::State& state) {
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const ChangingMotionRates rates = in_child<ChangingMotionRates>([] {
      const Animation clip =
          procedural::concatenated(procedural::played_back_and_forth(shared_clip("fox_walk"), 200),
                                   procedural::played_back_and_forth(shared_clip("fox_survey"), 200));
      ChangingMotionRates r;
      for (auto [segment_frames, bpfv] : {std::pair{0u, &r.automatic}, std::pair{clip.frames, &r.one_pca},
                                          std::pair{200u, &r.fixed200}, std::pair{100u, &r.fixed100}}) {
        EncodeOptions o = at_kg(0.1);
        o.segment_frames = segment_frames;
        EncodeReport report;
        encode(clip, o, &report);
        *bpfv = report.bpfv;
        if (segment_frames == 0) r.automatic_segments = uint32_t(report.segments.size());
      }
      return r;
    }).first;
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    state.counters["auto_bpfv"] = rates.automatic;
    state.counters["auto_segments"] = rates.automatic_segments;
    state.counters["one_pca_bpfv"] = rates.one_pca;
    state.counters["fixed200_bpfv"] = rates.fixed200;
    state.counters["fixed100_bpfv"] = rates.fixed100;
  }
}

// Copies of pdance side by side: 7k, 14k, 35k vertices; 99k with COBRA_SCALING_LARGE.
std::vector<int64_t> copy_counts() {
  std::vector<int64_t> c{1, 2, 5};
  if (std::getenv("COBRA_SCALING_LARGE")) c.push_back(14);
  return c;
}

std::vector<int64_t> frame_counts() {
  std::vector<int64_t> f{100, 250, 500, 1000};
  if (std::getenv("COBRA_SCALING_LARGE")) f.insert(f.end(), {2000, 4000});
  return f;
}

}  // namespace

BENCHMARK(BM_EncodeFrames)->ArgsProduct({frame_counts()})->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_EncodeVertices)->ArgsProduct({copy_counts()})->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_EncodeWaveSheet)->Arg(32)->Arg(100)->Arg(200)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Clip1000x35k)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_StreamedPlayback)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_ChangingMotion)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  for (const auto& [what, series_points] : {std::pair{"encode", &growth}, std::pair{"decode", &decode_growth}})
    for (const auto& [series, points] : *series_points) {
      if (points.size() < 2) continue;
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (const auto& [size, seconds] : points) {
        const double x = std::log(size), y = std::log(std::max(seconds, 1e-9));
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double n = double(points.size());
      std::printf("%s time grows as %s^%.2f\n", what, series.c_str(), (n * sxy - sx * sy) / (n * sxx - sx * sx));
    }
  benchmark::Shutdown();
  return 0;
}
