#include "analysis/dense_product.hpp"

#include <stdexcept>

#ifdef COBRA_HAVE_OPENBLAS
#include <cblas.h>
#include <omp.h>
#endif

namespace cobra {
namespace {

#ifdef COBRA_HAVE_OPENBLAS
// Only an OpenMP build of OpenBLAS can be kept to one thread per call without touching the process's settings (it
// runs serially inside a parallel region); a pthreads build found at run time instead (Debian's alternatives pick
// the installed variant) would thread each tile, so Eigen is used then.
bool openblas_usable() {
  static const bool usable = openblas_get_parallel() == 2;
  return usable;
}

CBLAS_TRANSPOSE blas_op(Op op) { return op == Op::kTransposed ? CblasTrans : CblasNoTrans; }

template <class Call>
void on_one_thread(const Call& call) {
  if (omp_in_parallel()) {
    call();  // OpenBLAS runs serially inside a parallel region
  } else {
    // Outside one it would use every core (and other bits): a team of one whose own thread count is one.
#pragma omp parallel num_threads(1)
    {
      omp_set_num_threads(1);
      call();
    }
  }
}
#endif

template <class A, class B, class C, class Scalar>
void eigen_multiply(const A& a, const B& b, C& c, Scalar beta) {
  if (beta == Scalar(0)) {
    c.noalias() = a * b;
  } else {
    if (beta != Scalar(1)) c *= beta;
    c.noalias() += a * b;
  }
}

#ifdef COBRA_HAVE_OPENBLAS
void blas_gemm(CBLAS_TRANSPOSE ta, CBLAS_TRANSPOSE tb, int m, int n, int k, const double* a, int lda, const double* b,
               int ldb, double beta, double* c, int ldc) {
  cblas_dgemm(CblasColMajor, ta, tb, m, n, k, 1.0, a, lda, b, ldb, beta, c, ldc);
}
void blas_gemm(CBLAS_TRANSPOSE ta, CBLAS_TRANSPOSE tb, int m, int n, int k, const float* a, int lda, const float* b,
               int ldb, float beta, float* c, int ldc) {
  cblas_sgemm(CblasColMajor, ta, tb, m, n, k, 1.0f, a, lda, b, ldb, beta, c, ldc);
}
void blas_syrk(int n, int k, const double* a, int lda, double* c, int ldc) {
  cblas_dsyrk(CblasColMajor, CblasLower, CblasNoTrans, n, k, 1.0, a, lda, 1.0, c, ldc);
}
void blas_syrk(int n, int k, const float* a, int lda, float* c, int ldc) {
  cblas_ssyrk(CblasColMajor, CblasLower, CblasNoTrans, n, k, 1.0f, a, lda, 1.0f, c, ldc);
}
#endif

template <class Matrix>
void multiply_any(const Eigen::Ref<const Matrix>& a, Op op_a, const Eigen::Ref<const Matrix>& b, Op op_b,
                  Eigen::Ref<Matrix> c, typename Matrix::Scalar beta) {
  const Eigen::Index m = op_a == Op::kPlain ? a.rows() : a.cols(), k = op_a == Op::kPlain ? a.cols() : a.rows();
  const Eigen::Index n = op_b == Op::kPlain ? b.cols() : b.rows();
  if ((op_b == Op::kPlain ? b.rows() : b.cols()) != k || c.rows() != m || c.cols() != n)
    throw std::invalid_argument("multiply: the shapes do not match");
  if (m == 0 || n == 0) return;
#ifdef COBRA_HAVE_OPENBLAS
  if (openblas_usable() && k > 0) {
    on_one_thread([&] {
      blas_gemm(blas_op(op_a), blas_op(op_b), int(m), int(n), int(k), a.data(), int(a.outerStride()), b.data(),
                int(b.outerStride()), beta, c.data(), int(c.outerStride()));
    });
    return;
  }
#endif
  if (op_a == Op::kPlain && op_b == Op::kPlain) eigen_multiply(a, b, c, beta);
  if (op_a == Op::kPlain && op_b == Op::kTransposed) eigen_multiply(a, b.transpose(), c, beta);
  if (op_a == Op::kTransposed && op_b == Op::kPlain) eigen_multiply(a.transpose(), b, c, beta);
  if (op_a == Op::kTransposed && op_b == Op::kTransposed) eigen_multiply(a.transpose(), b.transpose(), c, beta);
}

template <class Matrix>
void add_lower_row_gram_any(const Eigen::Ref<const Matrix>& a, Eigen::Ref<Matrix> c) {
  if (c.rows() != a.rows() || c.cols() != a.rows())
    throw std::invalid_argument("add_lower_row_gram: the shapes do not match");
  if (a.rows() == 0 || a.cols() == 0) return;
#ifdef COBRA_HAVE_OPENBLAS
  if (openblas_usable()) {
    on_one_thread(
        [&] { blas_syrk(int(a.rows()), int(a.cols()), a.data(), int(a.outerStride()), c.data(), int(c.outerStride())); });
    return;
  }
#endif
  c.template selfadjointView<Eigen::Lower>().rankUpdate(a);
}

}  // namespace

void multiply(const Eigen::Ref<const Eigen::MatrixXd>& a, Op op_a, const Eigen::Ref<const Eigen::MatrixXd>& b, Op op_b,
              Eigen::Ref<Eigen::MatrixXd> c, double beta) {
  multiply_any<Eigen::MatrixXd>(a, op_a, b, op_b, c, beta);
}

void multiply(const Eigen::Ref<const Eigen::MatrixXf>& a, Op op_a, const Eigen::Ref<const Eigen::MatrixXf>& b, Op op_b,
              Eigen::Ref<Eigen::MatrixXf> c, float beta) {
  multiply_any<Eigen::MatrixXf>(a, op_a, b, op_b, c, beta);
}

void add_lower_row_gram(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Ref<Eigen::MatrixXd> c) {
  add_lower_row_gram_any<Eigen::MatrixXd>(a, c);
}

void add_lower_row_gram(const Eigen::Ref<const Eigen::MatrixXf>& a, Eigen::Ref<Eigen::MatrixXf> c) {
  add_lower_row_gram_any<Eigen::MatrixXf>(a, c);
}

void multiply(const Eigen::Ref<const Eigen::MatrixXd>& a, Op op_a, const Eigen::Ref<const Eigen::VectorXd>& x,
              Eigen::Ref<Eigen::VectorXd> y) {
  const Eigen::Index m = op_a == Op::kPlain ? a.rows() : a.cols(), k = op_a == Op::kPlain ? a.cols() : a.rows();
  if (x.size() != k || y.size() != m) throw std::invalid_argument("multiply: the shapes do not match");
  if (m == 0) return;
#ifdef COBRA_HAVE_OPENBLAS
  if (openblas_usable() && k > 0) {
    on_one_thread([&] {
      cblas_dgemv(CblasColMajor, blas_op(op_a), int(a.rows()), int(a.cols()), 1.0, a.data(), int(a.outerStride()),
                  x.data(), 1, 0.0, y.data(), 1);
    });
    return;
  }
#endif
  if (op_a == Op::kPlain) {
    y.noalias() = a * x;
  } else {
    y.noalias() = a.transpose() * x;
  }
}

bool using_openblas() {
#ifdef COBRA_HAVE_OPENBLAS
  return openblas_usable();
#else
  return false;
#endif
}

void on_one_blas_thread(const std::function<void()>& fn) {
#ifdef COBRA_HAVE_OPENBLAS
  on_one_thread(fn);
#else
  fn();
#endif
}

}  // namespace cobra
