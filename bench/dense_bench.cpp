// The encoder's dense kernels against Eigen's own, on the shapes the encoder runs (src/analysis/): the figures behind
// the comments of dense_product.hpp, trajectory_pca.cpp's Gram tile and symmetric_eigen.hpp.
// Run: build/bench/cobra_dense_bench (counters: GFMA/s for products).
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include "analysis/blocked_products.hpp"
#include "analysis/dense_product.hpp"
#include "analysis/symmetric_eigen.hpp"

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

}  // namespace

BENCHMARK(BM_ProductEigen)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProductMultiply)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GramTiles)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EigenvaluesEigen)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenvaluesCobra)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairsEigen)->Arg(666)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PairsCobra)->Args({666, 286})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
