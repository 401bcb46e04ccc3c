#include <cmath>
#include <limits>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/basis_residuals.hpp"
#include "coders/basis/lpc_predictor.hpp"
#include "coders/basis/predictor_orders.hpp"
#include "coders/basis/signal_quantisation.hpp"
#include "coders/entropy/symbol_coder.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

struct CodedSignal {
  int order = 1;
  std::vector<int64_t> indices;
  std::vector<int32_t> residuals;
  std::vector<double> lpc_weights;
};

std::vector<int64_t> quantise(const double* values, size_t count, double step) {
  std::vector<int64_t> indices(count);
  for (size_t j = 0; j < count; ++j) {
    double x = std::nearbyint(values[j] / step);
    if (!(std::fabs(x) <= double(kMaxSignalIndex)))
      throw Error(ErrorCode::kInvalidArgument, "basis quantisation step too fine for the range of the basis");
    indices[j] = int64_t(x);
  }
  return indices;
}

// The values the indices stand for.
void dequantise(const std::vector<int64_t>& indices, double step, double* values) {
  for (size_t j = 0; j < indices.size(); ++j) values[j] = double(indices[j]) * step;
}

// Quantises to the nearest multiple of step and predicts as asked; the best physical predictor is the one whose
// residuals have the lowest entropy.
CodedSignal code_signal(const double* values, size_t count, size_t block, double step,
                        const PredictorChoice& predictor = PredictorChoice(),
                        const std::vector<double>* given_weights = nullptr) {
  CodedSignal best;
  best.indices = quantise(values, count, step);
  switch (predictor.kind) {
    case SignalPredictor::kNone:
      best.order = 0;
      best.residuals = signal_residuals_unpredicted(best.indices);
      return best;
    case SignalPredictor::kPhysical:
      best.order = predictor.order;
      best.residuals = signal_residuals(predictor.order, best.indices, block);
      return best;
    case SignalPredictor::kLpc:
      best.order = predictor.order;
      best.lpc_weights = given_weights ? *given_weights : fit_lpc_weights(values, count, block, predictor.order);
      best.residuals = lpc_residuals(best.lpc_weights, best.indices, block);
      return best;
    case SignalPredictor::kBestPhysical:
      break;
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

// The residuals (basis, then means) and the entropy/size figures of a coded basis.
void put_residuals(const std::vector<int32_t>& basis_residuals, const std::vector<int32_t>& means_residuals,
                   size_t block, CodedBasis& coded, ByteWriter& out) {
  coded.basis_entropy_bits = zero_order_entropy_bits(basis_residuals);
  coded.means_residual_bytes = encode_basis_residuals(basis_residuals, means_residuals, block, out);
}

}  // namespace

CodedBasis encode_basis(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const PowerLaw& asked_law,
                        double asked_means_step, ByteWriter& out, int threads) {
  const Eigen::Index rows = basis.rows(), n = basis.cols();
  const size_t frames = size_t(rows / 3);
  const PowerLaw law = stored_power_law(asked_law, uint32_t(n));
  const double means_step = stored_step(asked_means_step);
  CodedBasis coded;
  coded.law = law;
  coded.means_step = means_step;
  coded.basis.resize(rows, n);
  coded.means.resize(rows);

  // Each vector's predictor trials on its own; put together in order.
  std::vector<CodedSignal> signals(static_cast<size_t>(n));
  parallel_for(n, threads, [&](int64_t i) {
    signals[size_t(i)] = code_signal(basis.col(i).data(), size_t(rows), frames, law.step(uint32_t(i + 1)));
  });
  std::vector<int32_t> basis_residuals;
  basis_residuals.reserve(size_t(rows * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double step = law.step(uint32_t(i + 1));
    const CodedSignal& s = signals[size_t(i)];
    coded.orders.push_back(s.order);
    basis_residuals.insert(basis_residuals.end(), s.residuals.begin(), s.residuals.end());
    dequantise(s.indices, step, coded.basis.col(i).data());
  }
  CodedSignal m = code_signal(means.data(), size_t(rows), frames, means_step);
  coded.means_order = m.order;
  dequantise(m.indices, means_step, coded.means.data());

  out.put_u8(uint8_t(BasisMethod::kCobra));
  out.put_f32(float(law.k));
  out.put_f32(float(law.q));
  out.put_f32(float(law.a));
  out.put_f32(float(means_step));
  std::vector<int> orders{m.order};
  orders.insert(orders.end(), coded.orders.begin(), coded.orders.end());
  put_predictor_orders(orders, out);
  put_residuals(basis_residuals, m.residuals, frames, coded, out);
  return coded;
}

namespace {

// The values of a basis and means quantised at `steps` (to the nearest multiple of each vector's step), nothing
// coded: what either method's encoder gives the decoder, whatever its predictors.
CodedBasis quantised(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const BasisSteps& steps,
                     BasisMethod method) {
  const Eigen::Index rows = basis.rows(), n = basis.cols();
  CodedBasis coded;
  coded.method = method;
  coded.law = steps.law;
  coded.means_step = steps.means;
  coded.basis.resize(rows, n);
  coded.means.resize(rows);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double step = steps.step(uint32_t(i + 1));
    dequantise(quantise(basis.col(i).data(), size_t(rows), step), step, coded.basis.col(i).data());
  }
  dequantise(quantise(means.data(), size_t(rows), steps.means), steps.means, coded.means.data());
  return coded;
}

}  // namespace

CodedBasis quantise_basis(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const PowerLaw& law,
                          double means_step) {
  BasisSteps stored;  // (the power law layout) as BASE stores it, as encode_basis quantises
  stored.law = stored_power_law(law, uint32_t(basis.cols()));
  stored.means = stored_step(means_step);
  return quantised(basis, means, stored, BasisMethod::kCobra);
}

CodedBasis quantise_basis_parametric(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                                     const BasisSteps& steps) {
  return quantised(basis, means, steps, BasisMethod::kParametric);
}

CodedBasis encode_basis_parametric(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                                   const BasisSteps& steps, const PredictorChoice& predictor, ByteWriter& out) {
  const Eigen::Index rows = basis.rows(), n = basis.cols();
  const size_t frames = size_t(rows / 3);
  CodedBasis coded;
  coded.method = BasisMethod::kParametric;
  coded.law = steps.law;
  coded.means_step = steps.means;
  coded.basis.resize(rows, n);
  coded.means.resize(rows);
  out.put_u8(uint8_t(BasisMethod::kParametric));
  out.put_u8(uint8_t(steps.layout));
  switch (steps.layout) {
    case StepLayout::kPowerLaw:
      out.put_f64(steps.law.k);
      out.put_f64(steps.law.q);
      out.put_f64(steps.law.a);
      break;
    case StepLayout::kUniform: out.put_f64(steps.steps.at(0)); break;
    case StepLayout::kExplicit:
      for (Eigen::Index i = 0; i < n; ++i) out.put_f64(steps.steps.at(size_t(i)));
      break;
  }
  out.put_f64(steps.means);
  out.put_u8(uint8_t(predictor.kind));
  auto put_predictor = [&](const CodedSignal& s) {
    out.put_u8(uint8_t(s.order));
    for (double w : s.lpc_weights) out.put_f64(w);
  };
  CodedSignal m = code_signal(means.data(), size_t(rows), frames, steps.means, predictor);
  coded.means_order = m.order;
  put_predictor(m);
  for (Eigen::Index r = 0; r < rows; ++r) coded.means(r) = double(m.indices[size_t(r)]) * steps.means;
  std::vector<int32_t> basis_residuals;
  basis_residuals.reserve(size_t(rows * n));
  std::vector<double> shared;  // over all vectors: column-major, so blocks of F samples one after another
  const bool share = predictor.kind == SignalPredictor::kLpc && predictor.shared_weights && n > 0;
  if (share) shared = fit_lpc_weights(basis.data(), size_t(rows * n), frames, predictor.order);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double step = steps.step(uint32_t(i + 1));
    CodedSignal s = code_signal(basis.col(i).data(), size_t(rows), frames, step, predictor, share ? &shared : nullptr);
    coded.orders.push_back(s.order);
    put_predictor(s);
    basis_residuals.insert(basis_residuals.end(), s.residuals.begin(), s.residuals.end());
    for (Eigen::Index r = 0; r < rows; ++r) coded.basis(r, i) = double(s.indices[size_t(r)]) * step;
  }
  put_residuals(basis_residuals, m.residuals, frames, coded, out);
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
  coded.means_residual_bytes = size_t(coded.means.size()) * (precision == BasisMethod::kFloat32 ? 4 : 8);
  return coded;
}

}  // namespace cobra
