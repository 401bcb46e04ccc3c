// Decode speed of given stream files on one thread: opening (verification and entropy decoding; also on two threads),
// every frame, and one frame at a time; an open also reports the coefficients it decodes per second (each cluster's
// N_k x V_k). The native side of the WebAssembly comparison (web/bench/web_bench.js runs both on the same files).
// Run: COBRA_STREAMS=a.cobra,b.cobra build/bench/cobra_stream_decode_bench --benchmark_format=json
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "cobra/cobra.hpp"

namespace cobra::bench {
namespace {

// The coefficients a stream codes: each cluster's N_k x V_k, summed (N_B x V would count, with clusters, the zeros
// of every vertex outside each vector's cluster).
double coded_coefficients(const Decoder& d) {
  double total = 0;
  for (uint32_t s = 0; s < d.segment_count(); ++s)
    for (uint32_t k = 0; k < d.cluster_count(s); ++k) {
      const Decoder::Cluster c = d.cluster(s, k);
      total += double(c.bases) * c.vertices;
    }
  return total;
}

void counters(benchmark::State& state, const Decoder& d, size_t bytes) {
  state.counters["frames"] = d.frames();
  state.counters["vertices"] = d.vertices();
  state.counters["N_B"] = d.bases();
  state.counters["bytes"] = double(bytes);
}

void register_stream(const std::string& path) {
  auto stream = std::make_shared<std::vector<uint8_t>>(read_file_bytes(path));
  auto decoder = std::make_shared<Decoder>(*stream);
  decoder->set_threads(1);
  for (int threads : {1, 2}) {
    const std::string name = threads == 1 ? "open/" : "open_2_threads/";
    auto* open = benchmark::RegisterBenchmark((name + path).c_str(), [=](benchmark::State& state) {
      for (auto _ : state) {
        Decoder d(*stream, DecodeLimits(), threads);
        benchmark::DoNotOptimize(&d);
      }
      counters(state, *decoder, stream->size());
      // The measure of an open: coefficients decoded per second (of wall time with two threads).
      const double coefficients = coded_coefficients(*decoder);
      state.counters["coefficients"] = coefficients;
      state.counters["coefficients_per_s"] =
          benchmark::Counter(coefficients, benchmark::Counter::kIsIterationInvariantRate);
    });
    open->Unit(benchmark::kMillisecond);
    // Wall time on two threads (the second thread's work counts); one thread keeps its plain name for web_bench.js.
    if (threads > 1) open->UseRealTime();
  }
  benchmark::RegisterBenchmark(("all_frames/" + path).c_str(), [=](benchmark::State& state) {
    std::vector<float> out(size_t(decoder->frames()) * decoder->vertices() * 3);
    for (auto _ : state) {
      decoder->decode_frames(0, decoder->frames(), out.data());
      benchmark::DoNotOptimize(out.data());
    }
    state.counters["vertex_positions_per_s"] = benchmark::Counter(
        double(decoder->frames()) * decoder->vertices(), benchmark::Counter::kIsIterationInvariantRate);
    counters(state, *decoder, stream->size());
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("one_frame/" + path).c_str(), [=](benchmark::State& state) {
    std::vector<float> out(size_t(decoder->vertices()) * 3);
    uint32_t frame = 0;
    for (auto _ : state) {
      decoder->decode_frame(frame, out.data());
      benchmark::DoNotOptimize(out.data());
      frame = (frame * 7919u + 13u) % decoder->frames();  // the web bench visits frames in the same order
    }
    state.counters["vertex_positions_per_s"] =
        benchmark::Counter(double(decoder->vertices()), benchmark::Counter::kIsIterationInvariantRate);
    counters(state, *decoder, stream->size());
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace
}  // namespace cobra::bench

int main(int argc, char** argv) {
  const char* list = std::getenv("COBRA_STREAMS");
  if (!list || !*list) {
    std::fprintf(stderr, "cobra_stream_decode_bench: set COBRA_STREAMS to a comma-separated list of .cobra files\n");
    return 2;
  }
  try {
    std::stringstream paths(list);
    for (std::string path; std::getline(paths, path, ',');)
      if (!path.empty()) cobra::bench::register_stream(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cobra_stream_decode_bench: %s\n", e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
