// One dense product c = op(a) op(b) + beta c, on the calling thread. With OpenBLAS (an OpenMP build, as Debian's
// libopenblas-openmp-dev) it runs the kernels for the CPU at hand, which on AVX2 and AVX-512 machines are 4-5x
// Eigen's products compiled for baseline x86-64 (cobra_dense_bench); otherwise Eigen's. It never threads itself:
// callers cut their work into fixed tiles (blocked_products.hpp), and a tile must come out the same whichever thread
// computes it.
#pragma once
#include <Eigen/Dense>
#include <functional>

namespace cobra {

enum class Op { kPlain, kTransposed };

// c must already have op(a)'s rows and op(b)'s columns; with beta = 0 its contents are ignored.
void multiply(const Eigen::Ref<const Eigen::MatrixXd>& a, Op op_a, const Eigen::Ref<const Eigen::MatrixXd>& b, Op op_b,
              Eigen::Ref<Eigen::MatrixXd> c, double beta = 0.0);

// The same in float32 (sgemm): twice the double rate, for products whose result only feeds an estimate.
void multiply(const Eigen::Ref<const Eigen::MatrixXf>& a, Op op_a, const Eigen::Ref<const Eigen::MatrixXf>& b, Op op_b,
              Eigen::Ref<Eigen::MatrixXf> c, float beta = 0.0f);
// The lower triangle of c += a a^T (the strict upper triangle is left as it was), the same way: half a product's work.
void add_lower_row_gram(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Ref<Eigen::MatrixXd> c);
void add_lower_row_gram(const Eigen::Ref<const Eigen::MatrixXf>& a, Eigen::Ref<Eigen::MatrixXf> c);

// y = op(a) x, the same way.
void multiply(const Eigen::Ref<const Eigen::MatrixXd>& a, Op op_a, const Eigen::Ref<const Eigen::VectorXd>& x,
              Eigen::Ref<Eigen::VectorXd> y);

// Whether these products run on OpenBLAS in this process (else Eigen's), and fn() run so that OpenBLAS keeps to the
// calling thread: for its LAPACK, whose calls thread through BLAS.
bool using_openblas();
void on_one_blas_thread(const std::function<void()>& fn);

}  // namespace cobra
