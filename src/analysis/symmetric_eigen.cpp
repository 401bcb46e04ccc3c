#include "analysis/symmetric_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "analysis/dense_product.hpp"

#ifdef COBRA_HAVE_OPENBLAS
// LAPACK as OpenBLAS ships it (Fortran calling convention; the trailing arguments are the lengths of the strings).
extern "C" void dsyevr_(const char* jobz, const char* range, const char* uplo, const int* n, double* a, const int* lda,
                        const double* vl, const double* vu, const int* il, const int* iu, const double* abstol, int* m,
                        double* w, double* z, const int* ldz, int* isuppz, double* work, const int* lwork, int* iwork,
                        const int* liwork, int* info, size_t jobz_length, size_t range_length, size_t uplo_length);
#endif

namespace cobra {
namespace {

#ifdef COBRA_HAVE_OPENBLAS
// The `count` largest pairs (vectors only if asked), increasing as LAPACK gives them.
bool lapack_solve(const Eigen::MatrixXd& m, Eigen::Index count, bool vectors, Eigen::VectorXd& values,
                  Eigen::MatrixXd& z) {
  const int n = int(m.rows()), il = n - int(count) + 1, iu = n;
  Eigen::MatrixXd a = m;  // dsyevr overwrites it
  const char* jobz = vectors ? "V" : "N";
  const char* range = count == m.rows() ? "A" : "I";
  const double vl = 0, vu = 0, abstol = 0;
  int found = 0, info = 0, lwork = -1, liwork = -1, iwork_size = 0;
  double work_size = 0;
  std::vector<double> w(static_cast<size_t>(n));
  z.resize(vectors ? n : 1, vectors ? count : 1);
  const int ldz = vectors ? n : 1;
  std::vector<int> isuppz(2 * size_t(std::max<Eigen::Index>(count, 1)));
  on_one_blas_thread([&] {
    dsyevr_(jobz, range, "L", &n, a.data(), &n, &vl, &vu, &il, &iu, &abstol, &found, w.data(), z.data(), &ldz,
            isuppz.data(), &work_size, &lwork, &iwork_size, &liwork, &info, 1, 1, 1);
    if (info != 0) return;
    lwork = int(work_size);
    liwork = iwork_size;
    std::vector<double> work(static_cast<size_t>(lwork));
    std::vector<int> iwork(static_cast<size_t>(liwork));
    dsyevr_(jobz, range, "L", &n, a.data(), &n, &vl, &vu, &il, &iu, &abstol, &found, w.data(), z.data(), &ldz,
            isuppz.data(), work.data(), &lwork, iwork.data(), &liwork, &info, 1, 1, 1);
  });
  if (info != 0 || found != int(count)) return false;
  values = Eigen::Map<Eigen::VectorXd>(w.data(), count);
  return true;
}
#endif

}  // namespace

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("symmetric_eigenvalues: not square");
  if (m.rows() == 0) return {};
#ifdef COBRA_HAVE_OPENBLAS
  Eigen::VectorXd values;
  Eigen::MatrixXd unused;
  if (using_openblas() && lapack_solve(m, m.rows(), false, values, unused)) return values.reverse();
#endif
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().reverse();
}

SymmetricEigenpairs leading_symmetric_eigenpairs(const Eigen::MatrixXd& m, Eigen::Index count) {
  if (m.rows() != m.cols() || count < 0 || count > m.rows())
    throw std::invalid_argument("leading_symmetric_eigenpairs: bad shape or count");
  if (count == 0) return {Eigen::VectorXd(), Eigen::MatrixXd(m.rows(), 0)};
#ifdef COBRA_HAVE_OPENBLAS
  SymmetricEigenpairs pairs;
  if (using_openblas() && lapack_solve(m, count, true, pairs.values, pairs.vectors)) {
    pairs.values.reverseInPlace();
    pairs.vectors.rowwise().reverseInPlace();
    return pairs;
  }
#endif
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m);
  return {solver.eigenvalues().tail(count).reverse(), solver.eigenvectors().rightCols(count).rowwise().reverse()};
}

SymmetricEigenpairs symmetric_eigenpairs(const Eigen::MatrixXd& m,
                                         const std::function<Eigen::Index(const Eigen::VectorXd&)>& count,
                                         const Eigen::VectorXd& known_values) {
  if (using_openblas()) {
    Eigen::VectorXd values = known_values.size() == m.rows() ? known_values : symmetric_eigenvalues(m);
    const Eigen::Index wanted = std::clamp<Eigen::Index>(count(values), 0, m.rows());
    return {std::move(values), leading_symmetric_eigenpairs(m, wanted).vectors};
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m);
  Eigen::VectorXd values = solver.eigenvalues().reverse();
  const Eigen::Index wanted = std::clamp<Eigen::Index>(count(values), 0, m.rows());
  return {std::move(values), solver.eigenvectors().rightCols(wanted).rowwise().reverse()};
}

}  // namespace cobra
