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

template <class A, class B>
void eigen_multiply(const A& a, const B& b, Eigen::Ref<Eigen::MatrixXd> c, double beta) {
  if (beta == 0.0) {
    c.noalias() = a * b;
  } else {
    if (beta != 1.0) c *= beta;
    c.noalias() += a * b;
  }
}

}  // namespace

void multiply(const Eigen::Ref<const Eigen::MatrixXd>& a, Op op_a, const Eigen::Ref<const Eigen::MatrixXd>& b, Op op_b,
              Eigen::Ref<Eigen::MatrixXd> c, double beta) {
  const Eigen::Index m = op_a == Op::kPlain ? a.rows() : a.cols(), k = op_a == Op::kPlain ? a.cols() : a.rows();
  const Eigen::Index n = op_b == Op::kPlain ? b.cols() : b.rows();
  if ((op_b == Op::kPlain ? b.rows() : b.cols()) != k || c.rows() != m || c.cols() != n)
    throw std::invalid_argument("multiply: the shapes do not match");
  if (m == 0 || n == 0) return;
#ifdef COBRA_HAVE_OPENBLAS
  if (openblas_usable() && k > 0) {
    on_one_thread([&] {
      cblas_dgemm(CblasColMajor, blas_op(op_a), blas_op(op_b), int(m), int(n), int(k), 1.0, a.data(),
                  int(a.outerStride()), b.data(), int(b.outerStride()), beta, c.data(), int(c.outerStride()));
    });
    return;
  }
#endif
  if (op_a == Op::kPlain && op_b == Op::kPlain) eigen_multiply(a, b, c, beta);
  if (op_a == Op::kPlain && op_b == Op::kTransposed) eigen_multiply(a, b.transpose(), c, beta);
  if (op_a == Op::kTransposed && op_b == Op::kPlain) eigen_multiply(a.transpose(), b, c, beta);
  if (op_a == Op::kTransposed && op_b == Op::kTransposed) eigen_multiply(a.transpose(), b.transpose(), c, beta);
}

void add_lower_row_gram(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Ref<Eigen::MatrixXd> c) {
  if (c.rows() != a.rows() || c.cols() != a.rows())
    throw std::invalid_argument("add_lower_row_gram: the shapes do not match");
  if (a.rows() == 0 || a.cols() == 0) return;
#ifdef COBRA_HAVE_OPENBLAS
  if (openblas_usable()) {
    on_one_thread([&] {
      cblas_dsyrk(CblasColMajor, CblasLower, CblasNoTrans, int(a.rows()), int(a.cols()), 1.0, a.data(),
                  int(a.outerStride()), 1.0, c.data(), int(c.outerStride()));
    });
    return;
  }
#endif
  c.selfadjointView<Eigen::Lower>().rankUpdate(a);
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
