// Trajectory PCA (paper section 3): the 3F x V matrix of vertex trajectories, its row means and leading eigenvectors.
#pragma once
#include <Eigen/Dense>
#include <cstdint>

#include "cobra/animation.hpp"

namespace cobra {

// The centred 3F x V trajectory matrix X of a run of frames, read on demand from the float frames (frame-major xyz,
// kept alive by the caller): column v is vertex v's trajectory [x_1..x_F, y_1..y_F, z_1..z_F] minus the row means.
// Products stream X in column tiles, so a segment never holds 3F x V doubles.
class TrajectoryView {
 public:
  TrajectoryView(const float* frames, uint32_t frame_count, uint32_t vertices);  // computes the row means, O(F*V)

  Eigen::Index rows() const { return 3 * Eigen::Index(frames_); }
  Eigen::Index cols() const { return vertices_; }
  const Eigen::VectorXd& means() const { return means_; }
  // Rows [first_row, first_row + rows) x columns [first_col, first_col + cols) of X.
  Eigen::MatrixXd block(Eigen::Index first_row, Eigen::Index rows, Eigen::Index first_col, Eigen::Index cols) const;
  // The same into `out` (rows x cols), which may be a block of a larger matrix.
  void fill(Eigen::Index first_row, Eigen::Index first_col, Eigen::Ref<Eigen::MatrixXd> out) const;
  void fill(Eigen::Index first_row, Eigen::Index first_col, Eigen::Ref<Eigen::MatrixXf> out) const;
  Eigen::MatrixXd columns(Eigen::Index first_col, Eigen::Index cols) const { return block(0, rows(), first_col, cols); }

 private:
  const float* data_;
  uint32_t frames_, vertices_;
  Eigen::VectorXd means_;  // 3F
};

// a^T X, tiled over X's columns (deterministic for any thread count).
Eigen::MatrixXd transposed_product(const Eigen::MatrixXd& a, const TrajectoryView& x, int threads);

// The smaller Gram matrix of the centred trajectories: X X^T (3F x 3F, the autocorrelation), or X^T X (V x V) when
// V < 3F. Both share the non-zero eigenvalues. Cost O(min(3F, V)^2 * max(3F, V)) for the lower triangle, which is
// then mirrored: the eigensolvers read rows as contiguous columns.
struct TrajectoryGram {
  Eigen::MatrixXd matrix;  // symmetric, both triangles filled
  bool of_rows = true;     // X X^T
  Eigen::VectorXd leading_eigenvalues;  // decreasing, as many as were computed so far (none yet: empty)
  Eigen::MatrixXd leading_eigenvectors;  // theirs, when a partial solve found them (a full one: empty)
};
// kSingle: X X^T's products in float32, about twice as fast (chickenCrossing's shape, 1200^2 over 3,030 vertices:
// 73.6 -> 39.3 ms, cobra_dense_bench BM_TrajectoryGram), for a Gram whose eigenvalues only feed a model (the segment
// planner's when vertex clusters make their own). Its entries are then good to about 1e-6 of the largest; X^T X is
// always summed in double.
enum class GramPrecision { kDouble, kSingle };
TrajectoryGram trajectory_gram(const TrajectoryView& x, int threads, GramPrecision precision = GramPrecision::kDouble);

// The Gram matrix of a run of frames [first, first + frames) inside the window `window_frames` long whose row Gram
// this is: its rows are {axis * window_frames + f}. Centring is per row, so this is exactly that run's own Gram.
Eigen::MatrixXd sub_gram(const Eigen::MatrixXd& window, uint32_t window_frames, uint32_t first, uint32_t frames);


struct TrajectoryPca {
  Eigen::MatrixXd basis;        // 3F x K, orthonormal columns, by decreasing eigenvalue
  Eigen::VectorXd eigenvalues;  // the leading eigenvalues, at least K of them
  double energy = 0;            // ||X||^2, the sum of all eigenvalues
  // Energy left outside the first n basis vectors (the truncation error of N_B = n).
  double tail(Eigen::Index n) const;
};

struct PcaRequest {
  Eigen::Index max_bases = 0;   // never more vectors than this
  double residual_energy = 0;   // enough vectors that at most this much energy is left out (0: max_bases of them)
  double headroom = 1.0;        // then this many times as many (rate control searches above its first guess)
  // Vectors the segment planner already found serve when they are at least this many times the count before
  // headroom: fewer than `headroom` asks for, but a second Lanczos run costs about as much as the first.
  double least_headroom = 1.0;
};

// The leading eigenvectors of the Gram. Small Grams (n <= kFullSolveSize) get a full self-adjoint solve,
// O(n^3); larger ones a partial Lanczos solve of only the vectors needed (Spectra), O(n^2 k) per restart, with k
// doubled until the request holds. Through X^T X the vectors are mapped back by u = X w and re-orthonormalised.
// Vertex clusters of ~800 vertices make Grams of 300-900 where tens of vectors are wanted: Lanczos there took the
// twelve shared animations' encodes at KG 0.3 from 6.6-6.9 to 5.0-5.2 s (pjump 2.4-2.6 -> 1.6-1.7 s) against a
// full solve from 900 down; 150 was no faster than 300.
constexpr Eigen::Index kFullSolveSize = 300;
constexpr Eigen::Index kFirstPartialCount = 48;  // Lanczos starts with this many vectors, doubling as needed
// Sets gram.leading_eigenvalues: at least `count` of them (every one for a small Gram), and with a partial solve
// their vectors, which trajectory_pca then uses instead of solving again when they are enough. Lanczos's products run
// on up to `threads` threads, with the same result for any count.
void find_leading_eigenvalues(TrajectoryGram& gram, Eigen::Index count, int threads);

TrajectoryPca trajectory_pca(const TrajectoryView& x, const TrajectoryGram& gram, const PcaRequest& request,
                             int threads);

}  // namespace cobra
