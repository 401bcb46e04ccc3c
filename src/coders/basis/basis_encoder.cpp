#include <cmath>
#include <limits>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/signal_quantisation.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {
namespace {

struct CodedSignal {
  int order = 1;
  std::vector<int64_t> indices;
  std::vector<int32_t> residuals;
};

// Quantises to the nearest multiple of step and keeps the predictor whose residuals have the lowest entropy.
CodedSignal code_signal(const double* values, size_t count, size_t block, double step) {
  CodedSignal best;
  best.indices.resize(count);
  for (size_t j = 0; j < count; ++j) {
    double x = std::nearbyint(values[j] / step);
    if (!(std::fabs(x) <= double(kMaxSignalIndex)))
      throw Error(ErrorCode::kInvalidArgument, "basis quantisation step too fine for the range of the basis");
    best.indices[j] = int64_t(x);
  }
  double best_bits = std::numeric_limits<double>::infinity();
  for (int order = kMinPredictorOrder; order <= kMaxPredictorOrder; ++order) {
    std::vector<int32_t> residuals = signal_residuals(order, best.indices, block);
    double bits = zero_order_entropy_bits(residuals);
    if (bits < best_bits) {
      best_bits = bits;
      best.order = order;
      best.residuals = std::move(residuals);
    }
  }
  return best;
}

}  // namespace

CodedBasis encode_basis(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const PowerLaw& law,
                        double means_step, ByteWriter& out) {
  const Eigen::Index rows = basis.rows(), n = basis.cols();
  const size_t frames = size_t(rows / 3);
  CodedBasis coded;
  coded.law = law;
  coded.means_step = means_step;
  coded.basis.resize(rows, n);
  coded.means.resize(rows);

  std::vector<int32_t> basis_residuals;
  basis_residuals.reserve(size_t(rows * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double step = law.step(uint32_t(i + 1));
    CodedSignal s = code_signal(basis.col(i).data(), size_t(rows), frames, step);
    coded.orders.push_back(s.order);
    basis_residuals.insert(basis_residuals.end(), s.residuals.begin(), s.residuals.end());
    for (Eigen::Index r = 0; r < rows; ++r) coded.basis(r, i) = double(s.indices[size_t(r)]) * step;
  }
  CodedSignal m = code_signal(means.data(), size_t(rows), frames, means_step);
  coded.means_order = m.order;
  for (Eigen::Index r = 0; r < rows; ++r) coded.means(r) = double(m.indices[size_t(r)]) * means_step;

  out.put_u8(uint8_t(BasisMethod::kCobra));
  out.put_f64(law.k);
  out.put_f64(law.q);
  out.put_f64(law.a);
  out.put_f64(means_step);
  out.put_u8(uint8_t(m.order));
  for (int order : coded.orders) out.put_u8(uint8_t(order));
  encode_residuals(basis_residuals, out);
  encode_residuals(m.residuals, out);
  return coded;
}

CodedBasis encode_basis_raw(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, BasisMethod precision,
                            ByteWriter& out) {
  CodedBasis coded;
  coded.method = precision;
  coded.basis = basis;
  coded.means = means;
  out.put_u8(uint8_t(precision));
  auto put = [&](double& v) {
    if (precision == BasisMethod::kFloat32) {
      out.put_f32(float(v));
      v = double(float(v));  // what the decoder will read
    } else {
      out.put_f64(v);
    }
  };
  for (Eigen::Index i = 0; i < coded.basis.cols(); ++i)
    for (Eigen::Index r = 0; r < coded.basis.rows(); ++r) put(coded.basis(r, i));
  for (Eigen::Index r = 0; r < coded.means.size(); ++r) put(coded.means(r));
  return coded;
}

}  // namespace cobra
