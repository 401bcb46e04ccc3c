// Building the traversal plan from the connectivity, what opening a stream does before any coefficient: per shared
// animation, its connectivity coded and decoded as a stream carries it, then plan_traversal timed alone (plan/), and
// its two parts: the half-edge mesh (half_edges/) and the walk over one already built (walk/), which is what each
// vertex cluster costs.
// Run: COBRA_DATA=../shared/data build/bench/cobra_traversal_bench
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "coders/coefficients/traversal_plan.hpp"
#include "coders/connectivity/connectivity.hpp"

namespace {

void register_animation(const std::string& name) {
  const std::filesystem::path base = cobra::bench::data_directory() / name / name;
  const cobra::Animation a = cobra::read_animation(base.string() + ".pc2", base.string() + ".obj");
  cobra::ByteWriter out;
  cobra::encode_connectivity(a.vertices, a.triangles, out);
  auto bytes = std::make_shared<std::vector<uint8_t>>(out.take());
  const uint32_t vertices = a.vertices;
  const uint64_t triangles = a.triangles.size();
  benchmark::RegisterBenchmark(("plan/" + name).c_str(), [=](benchmark::State& state) {
    cobra::ByteReader in(bytes->data(), bytes->size(), "CONN");
    const cobra::Connectivity c = cobra::decode_connectivity(in, vertices, triangles);
    for (auto _ : state) {
      cobra::TraversalPlan plan = cobra::plan_traversal(c);
      benchmark::DoNotOptimize(plan.order.data());
    }
    state.counters["vertices"] = vertices;
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("half_edges/" + name).c_str(), [=](benchmark::State& state) {
    cobra::ByteReader in(bytes->data(), bytes->size(), "CONN");
    const cobra::Connectivity c = cobra::decode_connectivity(in, vertices, triangles);
    for (auto _ : state) {
      cobra::HalfEdgeMesh mesh(c);
      benchmark::DoNotOptimize(&mesh);
    }
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("walk/" + name).c_str(), [=](benchmark::State& state) {
    cobra::ByteReader in(bytes->data(), bytes->size(), "CONN");
    const cobra::Connectivity c = cobra::decode_connectivity(in, vertices, triangles);
    const cobra::HalfEdgeMesh mesh(c);
    for (auto _ : state) {
      cobra::TraversalPlan plan = cobra::plan_traversal(c, mesh);
      benchmark::DoNotOptimize(plan.order.data());
    }
  })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  for (const std::string& name : cobra::bench::data_set_names()) register_animation(name);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
