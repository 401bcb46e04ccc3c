// Rate, error, section sizes and speed of cobra on every animation in COBRA_DATA, at the defaults and two other
// targets. Counters: bpfv, KG, max error (scene units and / bbox diagonal), bytes of each section, and the time
// of one encode or decode. Run: build/bench/cobra_codec_bench [--benchmark_format=csv]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"

namespace cobra::bench {
namespace {

struct Setting {
  const char* name;
  double target_kg;
};
const Setting kSettings[] = {{"default", EncodeOptions().target_kg}, {"kg0.3", 0.3}, {"kg0.05", 0.05}};

const Animation& load(const std::string& name) {
  static std::map<std::string, Animation> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::string base = (data_directory() / name / name).string();
    it = cache.emplace(name, read_animation(base + ".pc2", base + ".obj")).first;
  }
  return it->second;
}

void encode_benchmark(benchmark::State& state, const std::string& name, Setting setting) {
  const Animation& a = load(name);
  EncodeOptions options;
  options.target_kg = setting.target_kg;
  EncodeReport report;
  std::vector<uint8_t> stream;
  for (auto _ : state) {
    stream = encode(a, options, &report);
    benchmark::DoNotOptimize(stream.data());
  }
  state.counters["bpfv"] = report.bpfv;
  state.counters["KG"] = report.kg_error;
  state.counters["max_err"] = report.max_error;
  state.counters["max_err_rel"] = report.max_error / bounding_box_diagonal(a);
  state.counters["N_B"] = report.bases;
  state.counters["bytes"] = double(report.total_bytes);
  for (const auto& [section, bytes] : report.section_bytes) state.counters["B_" + section] = double(bytes);
  state.counters["frames"] = a.frames;
  state.counters["vertices"] = a.vertices;
}

void decode_benchmark(benchmark::State& state, const std::string& name, Setting setting) {
  const Animation& a = load(name);
  EncodeOptions options;
  options.target_kg = setting.target_kg;
  std::vector<uint8_t> stream = encode(a, options);
  for (auto _ : state) {
    Animation decoded = Decoder(stream).decode_all();
    benchmark::DoNotOptimize(decoded.positions.data());
  }
  state.counters["bpfv"] = 8.0 * double(stream.size()) / (double(a.frames) * a.vertices);
  state.counters["vertex_positions_per_s"] =
      benchmark::Counter(double(a.frames) * a.vertices, benchmark::Counter::kIsIterationInvariantRate);
}

void register_all() {
  for (const std::string& name : data_set_names())
    for (const Setting& s : kSettings) {
      benchmark::RegisterBenchmark(("encode/" + name + "/" + s.name).c_str(), encode_benchmark, name, s)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
      benchmark::RegisterBenchmark(("decode/" + name + "/" + s.name).c_str(), decode_benchmark, name, s)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.3);
    }
}

}  // namespace
}  // namespace cobra::bench

int main(int argc, char** argv) {
  if (cobra::bench::data_set_names().empty()) {
    std::fprintf(stderr, "no animations found in %s: set COBRA_DATA to the shared data folder\n",
                 cobra::bench::data_directory().string().c_str());
    return 1;
  }
  cobra::bench::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
