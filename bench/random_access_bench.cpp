// Random access: one frame decoded on its own against the whole animation divided by F, and a preview with the first
// N_B/4 basis vectors, at KG 0.1, for chickenCrossing and pjump (COBRA_BENCH_ONLY overrides the list).
// Run: build/bench/cobra_random_access_bench
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"

namespace cobra::bench {
namespace {

struct Opened {
  std::vector<uint8_t> stream;
  std::unique_ptr<Decoder> decoder;
};

Opened& opened(const std::string& name) {
  static std::map<std::string, Opened> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::string base = (data_directory() / name / name).string();
    Animation a = read_animation(base + ".pc2", base + ".obj");
    EncodeOptions options;
    options.target_kg = 0.1;
    Opened o;
    o.stream = encode(a, options);
    o.decoder = std::make_unique<Decoder>(o.stream);
    it = cache.emplace(name, std::move(o)).first;
  }
  return it->second;
}

void frame_counters(benchmark::State& state, const Decoder& d, uint32_t bases) {
  state.counters["frames"] = d.frames();
  state.counters["vertices"] = d.vertices();
  state.counters["N_B"] = d.bases();
  state.counters["bases_used"] = bases;
}

void single_frame(benchmark::State& state, const std::string& name, bool preview) {
  const Decoder& d = *opened(name).decoder;
  const uint32_t bases = preview ? std::max(1u, d.bases() / 4) : d.bases();
  std::vector<float> out(size_t(d.vertices()) * 3);
  uint32_t frame = 0;
  for (auto _ : state) {
    d.decode_frame(frame, out.data(), bases);
    benchmark::DoNotOptimize(out.data());
    frame = (frame * 7919u + 13u) % d.frames();  // jump around: no frame-to-frame cache reuse
  }
  frame_counters(state, d, bases);
}

void whole_animation_per_frame(benchmark::State& state, const std::string& name) {
  const Decoder& d = *opened(name).decoder;
  std::vector<float> out(size_t(d.frames()) * d.vertices() * 3);
  for (auto _ : state) {
    d.decode_frames(0, d.frames(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  // Frames per second, to compare with single_frame (1 / its time) directly.
  state.counters["frames_per_s"] = benchmark::Counter(d.frames(), benchmark::Counter::kIsIterationInvariantRate);
  frame_counters(state, d, d.bases());
}

void open_stream(benchmark::State& state, const std::string& name) {
  const std::vector<uint8_t>& stream = opened(name).stream;
  for (auto _ : state) {
    Decoder d(stream);
    benchmark::DoNotOptimize(&d);
  }
  state.counters["bytes"] = double(stream.size());
}

}  // namespace
}  // namespace cobra::bench

int main(int argc, char** argv) {
  using namespace cobra::bench;
  if (!std::getenv("COBRA_BENCH_ONLY")) setenv("COBRA_BENCH_ONLY", "chickenCrossing,pjump", 1);
  std::vector<std::string> names = data_set_names();
  if (names.empty()) {
    std::fprintf(stderr, "no animations found in %s: set COBRA_DATA\n", data_directory().string().c_str());
    return 1;
  }
  for (const std::string& n : names) {
    benchmark::RegisterBenchmark(("open/" + n).c_str(), open_stream, n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("frame/" + n).c_str(), single_frame, n, false)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("preview_quarter_bases/" + n).c_str(), single_frame, n, true)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("all_frames/" + n).c_str(), whole_animation_per_frame, n)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
