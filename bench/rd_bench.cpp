// Rate-distortion against the peers, on every animation in COBRA_DATA (COBRA_BENCH_ONLY=a,b restricts): cobra at
// KG targets 1.0, 0.5, 0.3, 0.1 and 0.05 (and the same with a raw float32 basis); Draco per frame and meshoptimizer (per frame and on deltas) at 8-16 bits.
// Each point's counters: bpfv, KG, STED, max error, encode and decode time. The run also writes every point to a CSV
// (COBRA_RD_CSV, default rd_results.csv) for scripts/rd_report.py.
//   build/bench/cobra_rd_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "peer_codecs.hpp"

namespace cobra::bench {
namespace {

struct Loaded {
  Animation animation;
  double sted_scale = 0;
};

const Loaded& load(const std::string& name) {
  static std::map<std::string, Loaded> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::string base = (data_directory() / name / name).string();
    Loaded l;
    l.animation = read_animation(base + ".pc2", base + ".obj");
    l.sted_scale = sted_normalisation(l.animation);
    it = cache.emplace(name, std::move(l)).first;
  }
  return it->second;
}

std::ofstream& csv() {
  static std::ofstream out = [] {
    const char* path = std::getenv("COBRA_RD_CSV");
    std::ofstream f(path ? path : "rd_results.csv");
    f << "animation,codec,setting,frames,vertices,bytes,bpfv,kg,sted,max_error,max_error_rel,encode_s,decode_s\n";
    return f;
  }();
  return out;
}

void record(benchmark::State& state, const std::string& name, const std::string& codec, const std::string& setting,
            size_t bytes, const std::vector<float>& decoded, double encode_s, double decode_s) {
  const Loaded& l = load(name);
  const Animation& a = l.animation;
  Animation b;
  b.frames = a.frames, b.vertices = a.vertices, b.positions = decoded, b.triangles = a.triangles;
  StedParameters p;
  p.normalisation = l.sted_scale;
  const double bpfv = 8.0 * double(bytes) / (double(a.frames) * a.vertices);
  const double kg = kg_error(a, b), max_error = max_vertex_error(a, b), sted_value = sted(a, b, p).combined;
  const double relative = max_error / bounding_box_diagonal(a);
  state.counters["bpfv"] = bpfv;
  state.counters["KG"] = kg;
  state.counters["STED"] = sted_value;
  state.counters["max_err"] = max_error;
  state.counters["enc_s"] = encode_s;
  state.counters["dec_s"] = decode_s;
  char line[512];
  std::snprintf(line, sizeof line, "%s,%s,%s,%u,%u,%zu,%.6f,%.6f,%.6g,%.6g,%.6g,%.4f,%.4f\n", name.c_str(), codec.c_str(),
                setting.c_str(), a.frames, a.vertices, bytes, bpfv, kg, sted_value, max_error, relative, encode_s, decode_s);
  csv() << line << std::flush;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void cobra_point(benchmark::State& state, const std::string& name, double target_kg, BasisCoding coding) {
  const Animation& a = load(name).animation;
  EncodeOptions o;
  o.target_kg = target_kg;
  o.basis_coding = coding;
  std::vector<uint8_t> stream;
  Animation decoded;
  double encode_s = 0, decode_s = 0;
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    stream = encode(a, o);
    encode_s = seconds_since(t);
    t = std::chrono::steady_clock::now();
    decoded = Decoder(stream).decode_all();
    decode_s = seconds_since(t);
  }
  char setting[32];
  std::snprintf(setting, sizeof setting, "kg%g", target_kg);
  record(state, name, coding == BasisCoding::kCobra ? "cobra" : "cobra_float_basis", setting, stream.size(),
         decoded.positions, encode_s, decode_s);
}

void draco_point(benchmark::State& state, const std::string& name, int bits, bool once) {
  PeerResult r;
  for (auto _ : state) r = draco_per_frame(load(name).animation, bits, once);
  record(state, name, once ? "draco_connectivity_once" : "draco_per_frame", "q" + std::to_string(bits), r.bytes,
         r.decoded, r.encode_seconds, r.decode_seconds);
}

void meshopt_point(benchmark::State& state, const std::string& name, int bits, bool deltas) {
  PeerResult r;
  for (auto _ : state) r = meshopt_frames(load(name).animation, bits, deltas);
  record(state, name, deltas ? "meshopt_deltas" : "meshopt_per_frame", "q" + std::to_string(bits), r.bytes, r.decoded,
         r.encode_seconds, r.decode_seconds);
}

}  // namespace
}  // namespace cobra::bench

int main(int argc, char** argv) {
  using namespace cobra::bench;
  std::vector<std::string> names = data_set_names();
  if (names.empty()) {
    std::fprintf(stderr, "no animations found in %s: set COBRA_DATA\n", data_directory().string().c_str());
    return 1;
  }
  for (const std::string& n : names) {
    for (double kg : {1.0, 0.5, 0.3, 0.1, 0.05}) {
      benchmark::RegisterBenchmark(("cobra/" + n + "/kg" + std::to_string(kg).substr(0, 4)).c_str(), cobra_point, n, kg,
                                   cobra::BasisCoding::kCobra)
          ->Iterations(1)->Unit(benchmark::kMillisecond);
      // The same codec with the basis stored as float32, as most PCA codecs ship it.
      benchmark::RegisterBenchmark(("cobra_float_basis/" + n + "/kg" + std::to_string(kg).substr(0, 4)).c_str(),
                                   cobra_point, n, kg, cobra::BasisCoding::kFloat32)
          ->Iterations(1)->Unit(benchmark::kMillisecond);
    }
    for (int bits = 8; bits <= 16; ++bits) {
      for (bool once : {false, true})
        benchmark::RegisterBenchmark(("draco" + std::string(once ? "_once/" : "/") + n + "/q" + std::to_string(bits)).c_str(),
                                     draco_point, n, bits, once)
            ->Iterations(1)->Unit(benchmark::kMillisecond);
      for (bool deltas : {false, true})
        benchmark::RegisterBenchmark(("meshopt" + std::string(deltas ? "_deltas/" : "/") + n + "/q" + std::to_string(bits)).c_str(),
                                     meshopt_point, n, bits, deltas)
            ->Iterations(1)->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
