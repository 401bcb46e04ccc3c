#include "analysis/trajectory_pca.hpp"

#include <Eigen/QR>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>

#include "analysis/blocked_products.hpp"
#include "analysis/dense_product.hpp"
#include "analysis/symmetric_eigen.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

// Output tiles of the Gram: larger than kRowTile, as BLAS runs small products below its speed (31 against 41 GFMA/s
// on 2 threads at 3F = 3000 with 192 and 384: cobra_dense_bench's BM_GramTiles).
constexpr Eigen::Index kGramTile = 384;
constexpr Eigen::Index kFillColumns = 128;  // X's columns are built in pieces this wide, side by side

struct Eigenpairs {
  Eigen::VectorXd values;   // decreasing
  Eigen::MatrixXd vectors;  // matching columns
};

// y = G x for Spectra's Lanczos, in fixed blocks of rows on up to `threads` threads: Lanczos spends its time here,
// and Spectra's own product is serial. G is symmetric, so a block of rows is a block of columns transposed, read
// contiguously; each block is one product whoever runs it, so the vectors are the same for any thread count.
class SymmetricProduct {
 public:
  using Scalar = double;
  SymmetricProduct(const Eigen::MatrixXd& gram, int threads) : gram_(gram), threads_(threads) {}
  Eigen::Index rows() const { return gram_.rows(); }
  Eigen::Index cols() const { return gram_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, gram_.cols());
    Eigen::Map<Eigen::VectorXd> y(y_out, gram_.rows());
    const Eigen::Index n = gram_.rows();
    parallel_for((n + kRowTile - 1) / kRowTile, threads_, [&](int64_t b) {
      const Eigen::Index first = Eigen::Index(b) * kRowTile, count = std::min(kRowTile, n - first);
      multiply(gram_.middleCols(first, count), Op::kTransposed, x, y.segment(first, count));
    });
  }

 private:
  const Eigen::MatrixXd& gram_;
  int threads_;
};

// The k leading pairs; empty if Lanczos did not converge (the caller then solves fully). A Krylov space of 1.5 k + 8
// vectors, not the 2 k + 1 Spectra suggests: a few more restarts, but fewer products in all and a cheaper
// orthogonalisation (n ncv^2 per restart): chickenCrossing's window, its 100 leading eigenvalues, 62-83 -> 57-59 ms
// (cobra_dense_bench BM_LeadingEigenvalues, three runs each in turn).
Eigenpairs partial_solve(const Eigen::MatrixXd& gram, Eigen::Index k, int threads) {
  SymmetricProduct op(gram, threads);
  const Eigen::Index n = gram.rows();
  Spectra::SymEigsSolver<SymmetricProduct> solver(op, k, std::min(n, k + k / 2 + 8));
  solver.init();  // fixed seed: the same vectors on every run
  solver.compute(Spectra::SortRule::LargestAlge, 1000, 1e-10, Spectra::SortRule::LargestAlge);
  if (solver.info() != Spectra::CompInfo::Successful) return {};
  return {solver.eigenvalues().cwiseMax(0.0), solver.eigenvectors()};
}

// How many vectors the request asks for, given the leading eigenvalues known so far (-1: more are needed to tell).
Eigen::Index wanted_count(const Eigen::VectorXd& values, double energy, const PcaRequest& r, Eigen::Index rank) {
  const Eigen::Index most = std::min(r.max_bases, rank);
  if (r.residual_energy <= 0) return most;
  double tail = energy;
  Eigen::Index n = 0;
  while (n < values.size() && n < most && tail > r.residual_energy) tail -= values(n++);
  if (tail > r.residual_energy && n < most) return -1;
  return std::min(most, Eigen::Index(std::ceil(double(std::max<Eigen::Index>(n, 1)) * r.headroom)));
}

}  // namespace

TrajectoryView::TrajectoryView(const float* frames, uint32_t frame_count, uint32_t vertices)
    : data_(frames), frames_(frame_count), vertices_(vertices), means_(Eigen::VectorXd::Zero(3 * Eigen::Index(frame_count))) {
  for (uint32_t f = 0; f < frame_count; ++f)
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      for (uint32_t v = 0; v < vertices; ++v) sum += data_[(size_t(f) * vertices + v) * 3 + k];
      means_(k * Eigen::Index(frame_count) + f) = vertices ? sum / vertices : 0.0;
    }
}

Eigen::MatrixXd TrajectoryView::block(Eigen::Index first_row, Eigen::Index rows, Eigen::Index first_col,
                                      Eigen::Index cols) const {
  Eigen::MatrixXd out(rows, cols);
  fill(first_row, first_col, out);
  return out;
}

namespace {
// A transpose (a row of X is strided in the frames): a few vertices at a time, so the columns being written stay in
// cache while every row passes. Centred in double, then stored as the output's scalar.
template <class Matrix>
void fill_centred(const float* data, uint32_t frames, uint32_t vertices, const Eigen::VectorXd& means,
                  Eigen::Index first_row, Eigen::Index first_col, Eigen::Ref<Matrix> out) {
  using Scalar = typename Matrix::Scalar;
  constexpr Eigen::Index kVertices = 16;
  for (Eigen::Index c0 = 0; c0 < out.cols(); c0 += kVertices) {
    const Eigen::Index width = std::min(kVertices, out.cols() - c0);
    for (Eigen::Index r = 0; r < out.rows(); ++r) {
      const Eigen::Index row = first_row + r, axis = row / frames, frame = row % frames;
      const float* p = data + (size_t(frame) * vertices + size_t(first_col + c0)) * 3 + axis;
      const double mean = means(row);
      for (Eigen::Index c = 0; c < width; ++c) out(r, c0 + c) = Scalar(double(p[3 * c]) - mean);
    }
  }
}
}  // namespace

void TrajectoryView::fill(Eigen::Index first_row, Eigen::Index first_col, Eigen::Ref<Eigen::MatrixXd> out) const {
  fill_centred<Eigen::MatrixXd>(data_, frames_, vertices_, means_, first_row, first_col, out);
}

void TrajectoryView::fill(Eigen::Index first_row, Eigen::Index first_col, Eigen::Ref<Eigen::MatrixXf> out) const {
  fill_centred<Eigen::MatrixXf>(data_, frames_, vertices_, means_, first_row, first_col, out);
}

Eigen::MatrixXd transposed_product(const Eigen::MatrixXd& a, const TrajectoryView& x, int threads) {
  Eigen::MatrixXd out(a.cols(), x.cols());
  for_column_tiles(x.cols(), threads, [&](Eigen::Index first, Eigen::Index width) {
    multiply(a, Op::kTransposed, x.columns(first, width), Op::kPlain, out.middleCols(first, width));
  });
  return out;
}

namespace {
// X X^T in the given scalar: vertex tiles in order, each tile's columns of X built once (X is never held whole); the
// output's lower tiles in parallel, each summed over the vertex tiles in order: deterministic for any thread count.
template <class Matrix>
Matrix lower_trajectory_row_gram(const TrajectoryView& x, int threads) {
  Matrix gram = Matrix::Zero(x.rows(), x.rows());
  Matrix columns(x.rows(), kColumnTile);
  for (Eigen::Index v = 0; v < x.cols(); v += kColumnTile) {
    const Eigen::Index width = std::min(kColumnTile, x.cols() - v);
    parallel_for(int64_t((width + kFillColumns - 1) / kFillColumns), threads, [&](int64_t part) {
      const Eigen::Index first = Eigen::Index(part) * kFillColumns;
      x.fill(0, v + first, columns.middleCols(first, std::min(kFillColumns, width - first)));
    });
    const auto tile_columns = columns.leftCols(width);
    for_lower_tiles(
        x.rows(), threads,
        [&](Eigen::Index r, Eigen::Index rows, Eigen::Index c, Eigen::Index cols) {
          if (r == c) {
            add_lower_row_gram(tile_columns.middleRows(r, rows), gram.block(r, r, rows, rows));
          } else {
            multiply(tile_columns.middleRows(r, rows), Op::kPlain, tile_columns.middleRows(c, cols), Op::kTransposed,
                     gram.block(r, c, rows, cols), typename Matrix::Scalar(1));
          }
        },
        kGramTile);
  }
  return gram;
}
}  // namespace

TrajectoryGram trajectory_gram(const TrajectoryView& x, int threads, GramPrecision precision) {
  TrajectoryGram g;
  g.of_rows = x.rows() <= x.cols();
  if (!g.of_rows) {  // few vertices: X is small enough to hold
    g.matrix = lower_row_gram(x.columns(0, x.cols()).transpose(), threads);
  } else if (precision == GramPrecision::kSingle) {
    g.matrix = lower_trajectory_row_gram<Eigen::MatrixXf>(x, threads).cast<double>();
  } else {
    g.matrix = lower_trajectory_row_gram<Eigen::MatrixXd>(x, threads);
  }
  mirror_lower_triangle(g.matrix);
  return g;
}

Eigen::MatrixXd sub_gram(const Eigen::MatrixXd& window, uint32_t window_frames, uint32_t first, uint32_t frames) {
  Eigen::MatrixXd out(3 * Eigen::Index(frames), 3 * Eigen::Index(frames));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out.block(a * frames, b * frames, frames, frames) =
          window.block(a * window_frames + first, b * window_frames + first, frames, frames);
  return out;
}

void find_leading_eigenvalues(TrajectoryGram& gram, Eigen::Index count, int threads) {
  const Eigen::Index n = gram.matrix.rows();
  if (n > kFullSolveSize && count < n / 2) {
    Eigenpairs pairs = partial_solve(gram.matrix, std::max<Eigen::Index>(count, 1), threads);
    if (pairs.values.size()) {
      gram.leading_eigenvalues = std::move(pairs.values);
      gram.leading_eigenvectors = std::move(pairs.vectors);
      return;
    }
  }
  gram.leading_eigenvalues = symmetric_eigenvalues(gram.matrix).cwiseMax(0.0);
  gram.leading_eigenvectors = Eigen::MatrixXd();
}

double TrajectoryPca::tail(Eigen::Index n) const {
  const Eigen::Index kept = std::min(n, eigenvalues.size());
  return std::max(0.0, energy - eigenvalues.head(kept).sum());
}

TrajectoryPca trajectory_pca(const TrajectoryView& x, const TrajectoryGram& gram, const PcaRequest& request,
                             int threads) {
  const Eigen::Index n = gram.matrix.rows();
  const Eigen::Index rank_bound = std::min(x.rows(), x.cols());
  TrajectoryPca pca;
  pca.energy = gram.matrix.diagonal().sum();

  Eigenpairs pairs;
  Eigen::Index keep = -1;
  Eigen::Index k = std::min(kFirstPartialCount, n / 2);
  if (gram.leading_eigenvalues.size()) {
    // Eigenvalues found before (the segment planner's) tell how many vectors are wanted, or that more than those
    // are: each Lanczos run costs more than the one before, so skip the doublings they rule out.
    const Eigen::Index known = wanted_count(gram.leading_eigenvalues, pca.energy, request, rank_bound);
    k = known >= 0 ? std::max<Eigen::Index>(known, 1) : 2 * gram.leading_eigenvalues.size();
    // The planner's partial solve found vectors too: they serve if they cover the request with its least headroom,
    // and spare a second Lanczos run of about the same cost (chickenCrossing: 97 vectors against 122, ~100 ms; the
    // 1000 x 35k clip: 195 against 276, 2.2 s).
    PcaRequest bare = request;
    bare.headroom = 1.0;
    const Eigen::Index needed = wanted_count(gram.leading_eigenvalues, pca.energy, bare, rank_bound);
    const Eigen::Index found = gram.leading_eigenvectors.cols();
    const double least = std::min(request.least_headroom, request.headroom);
    if (known >= 0 && found > 0 && double(found) >= least * double(needed)) {
      pairs = {gram.leading_eigenvalues, gram.leading_eigenvectors};
      keep = known;  // at most `found`: clamped to the vectors below
    }
  }
  if (pairs.values.size() == 0 && n > kFullSolveSize && k < n / 2) {
    while (true) {
      pairs = partial_solve(gram.matrix, k, threads);
      if (pairs.values.size() == 0) break;  // no convergence: fall back to the full solve
      keep = wanted_count(pairs.values, pca.energy, request, rank_bound);
      if (keep >= 0 && keep <= k) break;
      const Eigen::Index next = keep > k ? keep : 2 * k;
      if (next >= n / 2) {  // as many as a full solve gives: do that instead
        pairs = {};
        break;
      }
      k = next;
    }
  }
  if (pairs.values.size() == 0) {  // every eigenvalue, then the vectors of those kept
    auto kept = [&](const Eigen::VectorXd& values) {
      return keep = std::clamp<Eigen::Index>(wanted_count(values.cwiseMax(0.0), pca.energy, request, rank_bound), 0,
                                             std::min(n, rank_bound));
    };
    SymmetricEigenpairs all = symmetric_eigenpairs(gram.matrix, kept, gram.leading_eigenvalues);  // the planner's
    pairs = {all.values.cwiseMax(0.0), std::move(all.vectors)};
  }
  keep = std::clamp<Eigen::Index>(keep, 0, std::min<Eigen::Index>(pairs.vectors.cols(), rank_bound));
  pca.eigenvalues = pairs.values;

  if (gram.of_rows) {
    pca.basis = pairs.vectors.leftCols(keep);
  } else {
    // u = X w has the right directions but loses orthogonality where eigenvalues are tiny (centring makes at least
    // one zero): re-orthonormalise in order, which keeps the leading directions and completes the rest to a basis.
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(product(x.columns(0, x.cols()), pairs.vectors.leftCols(keep), threads));
    pca.basis = qr.householderQ() * Eigen::MatrixXd::Identity(x.rows(), keep);
  }
  // Fix each vector's sign (largest-magnitude entry positive) so results do not depend on the solver's whims.
  for (Eigen::Index i = 0; i < keep; ++i) {
    Eigen::Index at;
    pca.basis.col(i).cwiseAbs().maxCoeff(&at);
    if (pca.basis(at, i) < 0) pca.basis.col(i) *= -1.0;
  }
  return pca;
}

}  // namespace cobra
