// The encoder's dense kernels against Eigen's own, on the shapes the encoder runs (src/analysis/): the figures behind
// the comments of dense_product.hpp, trajectory_pca's Gram tile, float32 Gram and Krylov size, and symmetric_eigen.hpp.
// Run: build/bench/cobra_dense_bench (counters: GFMA/s for products).
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <filesystem>

#include "analysis/blocked_products.hpp"
#include "analysis/dense_product.hpp"
#include "analysis/symmetric_eigen.hpp"
#include "analysis/trajectory_pca.hpp"
#include "bench_data.hpp"
#include "cobra/io.hpp"

namespace {

using cobra::Op;

// One vertex tile of the Gram on one thread: 3000 x 512 times its transpose.
constexpr Eigen::Index kRows = 3000, kDepth = cobra::kColumnTile;

void fma_rate(benchmark::State& state, double fmas) {
  state.counters["GFMA/s"] = benchmark::Counter(fmas * double(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}

void BM_ProductEigen(benchmark::State& state) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(kRows, kDepth);
  Eigen::MatrixXd c(kRows, kRows);
  for (auto _ : state) {
    c.noalias() = a * a.transpose();
    benchmark::DoNotOptimize(c.data());
  }
  fma_rate(state, double(kRows) * kRows * kDepth);
}

void BM_ProductMultiply(benchmark::State& state) {  // OpenBLAS where the build has it
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(kRows, kDepth);
  Eigen::MatrixXd c(kRows, kRows);
  for (auto _ : state) {
    cobra::multiply(a, Op::kPlain, a, Op::kTransposed, c);
    benchmark::DoNotOptimize(c.data());
  }
  state.SetLabel(cobra::using_openblas() ? "OpenBLAS" : "Eigen");
  fma_rate(state, double(kRows) * kRows * kDepth);
}

// The Gram's lower tiles of one vertex tile on two threads, as trajectory_gram computes them, by tile size.
void BM_GramTiles(benchmark::State& state) {
  const Eigen::Index tile = state.range(0);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(kRows, kDepth);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(kRows, kRows);
  for (auto _ : state) {
    cobra::for_lower_tiles(
        kRows, 2,
        [&](Eigen::Index r, Eigen::Index rows, Eigen::Index col, Eigen::Index cols) {
          if (r == col) {
            cobra::add_lower_row_gram(a.middleRows(r, rows), c.block(r, r, rows, rows));
          } else {
            cobra::multiply(a.middleRows(r, rows), Op::kPlain, a.middleRows(col, cols), Op::kTransposed,
                            c.block(r, col, rows, cols), 1.0);
          }
        },
        tile);
    benchmark::DoNotOptimize(c.data());
  }
  fma_rate(state, 0.5 * double(kRows) * kRows * kDepth);  // the lower half
}

Eigen::MatrixXd random_gram(Eigen::Index n) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, 3 * n);
  return x * x.transpose();
}

void BM_EigenvaluesEigen(benchmark::State& state) {
  const Eigen::MatrixXd g = random_gram(state.range(0));
  for (auto _ : state) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(g, Eigen::EigenvaluesOnly);
    benchmark::DoNotOptimize(solver.eigenvalues().data());
  }
}

void BM_EigenvaluesCobra(benchmark::State& state) {  // dsyevr where the build has OpenBLAS
  const Eigen::MatrixXd g = random_gram(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(cobra::symmetric_eigenvalues(g).data());
}

// The PCA's dense solve: every pair (Eigen) against the leading `range(1)` only.
void BM_PairsEigen(benchmark::State& state) {
  const Eigen::MatrixXd g = random_gram(state.range(0));
  for (auto _ : state) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(g);
    benchmark::DoNotOptimize(solver.eigenvectors().data());
  }
}

void BM_PairsCobra(benchmark::State& state) {
  const Eigen::MatrixXd g = random_gram(state.range(0));
  const Eigen::Index count = state.range(1);
  const auto wanted = [&](const Eigen::VectorXd&) { return count; };
  for (auto _ : state) benchmark::DoNotOptimize(cobra::symmetric_eigenpairs(g, wanted).vectors.data());
}

// trajectory_gram on chickenCrossing's shape (400 frames x 3,030 vertices: a 1200-square row Gram) on two threads,
// in double (range 0) and float32 (range 1, the segment planner's when vertex clusters follow).
void BM_TrajectoryGram(benchmark::State& state) {
  constexpr uint32_t kFrames = 400, kVertices = 3030;
  const Eigen::VectorXf frames = Eigen::VectorXf::Random(Eigen::Index(kFrames) * kVertices * 3);
  const cobra::TrajectoryView x(frames.data(), kFrames, kVertices);
  const auto precision = state.range(0) ? cobra::GramPrecision::kSingle : cobra::GramPrecision::kDouble;
  for (auto _ : state) benchmark::DoNotOptimize(cobra::trajectory_gram(x, 2, precision).matrix.data());
  state.SetLabel(state.range(0) ? "float32" : "double");
  fma_rate(state, 0.5 * 1200.0 * 1200.0 * kVertices);
}

// The leading 100 eigenvalues of chickenCrossing's 1200-square window Gram by Lanczos on two threads: what the segment
// planner asks of that window (trajectory_pca.cpp's Krylov size).
void BM_LeadingEigenvalues(benchmark::State& state) {
  const std::filesystem::path dir = cobra::bench::data_directory() / "chickenCrossing";
  if (!std::filesystem::exists(dir / "chickenCrossing.pc2")) {
    state.SkipWithError(("chickenCrossing is not in COBRA_DATA (" + dir.parent_path().string() + ")").c_str());
    return;
  }
  const cobra::Animation a =
      cobra::read_animation((dir / "chickenCrossing.pc2").string(), (dir / "chickenCrossing.obj").string());
  const cobra::TrajectoryGram window =
      cobra::trajectory_gram(cobra::TrajectoryView(a.positions.data(), a.frames, a.vertices), 2);
  for (auto _ : state) {
    cobra::TrajectoryGram g{window.matrix, true, {}, {}};
    cobra::find_leading_eigenvalues(g, 100, 2);
    benchmark::DoNotOptimize(g.leading_eigenvalues.data());
  }
}

}  // namespace

BENCHMARK(BM_TrajectoryGram)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LeadingEigenvalues)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ProductEigen)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProductMultiply)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GramTiles)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EigenvaluesEigen)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenvaluesCobra)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairsEigen)->Arg(666)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairsCobra)->Args({666, 286})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
