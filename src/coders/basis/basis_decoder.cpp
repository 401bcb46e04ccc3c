#include <cmath>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/basis_residuals.hpp"
#include "coders/basis/lpc_predictor.hpp"
#include "coders/basis/signal_quantisation.hpp"

namespace cobra {
namespace {

int read_order(ByteReader& in) {
  int order = in.get_u8();
  if (order < kMinPredictorOrder || order > kMaxPredictorOrder) in.fail("predictor order " + std::to_string(order));
  return order;
}


CodedBasis decode_raw(ByteReader& in, size_t rows, uint32_t bases, BasisMethod precision) {
  CodedBasis coded;
  coded.method = precision;
  const size_t value_bytes = precision == BasisMethod::kFloat32 ? 4 : 8;
  if ((rows * bases + rows) * value_bytes > in.remaining()) in.fail("raw basis is truncated");
  auto get = [&] {
    double v = precision == BasisMethod::kFloat32 ? double(in.get_f32()) : in.get_f64();
    if (!std::isfinite(v)) in.fail("raw basis value is not finite");
    return v;
  };
  coded.basis.resize(Eigen::Index(rows), bases);
  for (uint32_t i = 0; i < bases; ++i)
    for (size_t r = 0; r < rows; ++r) coded.basis(Eigen::Index(r), i) = get();
  coded.means.resize(Eigen::Index(rows));
  for (size_t r = 0; r < rows; ++r) coded.means(Eigen::Index(r)) = get();
  return coded;
}

// The basis vectors' residuals (rows x bases) and the means' (rows).
void read_residuals(ByteReader& in, size_t rows, uint32_t bases, size_t frames, std::vector<int32_t>& basis,
                    std::vector<int32_t>& means) {
  basis.assign(rows * bases, 0);
  means.assign(rows, 0);
  decode_basis_residuals(in, frames, basis, means);
}

double read_step(ByteReader& in, const char* what) {
  const double step = in.get_f64();
  if (!(step > 0) || !std::isfinite(step)) in.fail(std::string(what) + " is not positive and finite");
  return step;
}

// One signal's predictor as the parametric method sends it.
struct SignalCoding {
  int order = 0;
  std::vector<double> lpc_weights;
};

SignalCoding read_signal_coding(ByteReader& in, SignalPredictor kind) {
  SignalCoding c;
  c.order = in.get_u8();
  if (kind == SignalPredictor::kNone) {
    if (c.order != 0) in.fail("a basis without prediction declares predictor order " + std::to_string(c.order));
    return c;
  }
  if (c.order < kMinPredictorOrder || c.order > kMaxPredictorOrder) in.fail("predictor order " + std::to_string(c.order));
  if (kind == SignalPredictor::kLpc)
    for (int t = 0; t < c.order; ++t) {
      const double w = in.get_f64();
      if (!std::isfinite(w) || std::fabs(w) > kMaxLpcWeight) in.fail("LPC weight out of range");
      c.lpc_weights.push_back(w);
    }
  return c;
}

std::vector<int64_t> signal_from_residuals(const SignalCoding& c, SignalPredictor kind, const int32_t* residuals,
                                           size_t rows, size_t frames, ByteReader& in) {
  switch (kind) {
    case SignalPredictor::kNone: return signal_indices_unpredicted(residuals, rows);
    case SignalPredictor::kLpc: return lpc_indices(c.lpc_weights, residuals, rows, frames, in);
    default: return signal_indices(c.order, residuals, rows, frames, in);
  }
}

CodedBasis decode_parametric(ByteReader& in, uint32_t frames, uint32_t bases) {
  const size_t rows = size_t(frames) * 3;
  CodedBasis coded;
  coded.method = BasisMethod::kParametric;
  BasisSteps steps;
  const uint8_t layout = in.get_u8();
  if (layout > uint8_t(StepLayout::kExplicit)) in.fail("unknown basis step layout " + std::to_string(layout));
  steps.layout = StepLayout(layout);
  if (steps.layout == StepLayout::kPowerLaw) {
    steps.law.k = in.get_f64();
    steps.law.q = in.get_f64();
    steps.law.a = in.get_f64();
    if (!power_law_is_valid(steps.law, bases)) in.fail("basis quantisation constants are not positive and finite");
  } else {
    const uint64_t count = steps.layout == StepLayout::kUniform ? 1 : bases;
    if (count * 8 > in.remaining()) in.fail("basis steps are truncated");
    for (uint64_t i = 0; i < count; ++i) steps.steps.push_back(read_step(in, "basis quantisation step"));
  }
  coded.law = steps.law;
  coded.means_step = read_step(in, "means quantisation step");
  const uint8_t kind_byte = in.get_u8();
  if (kind_byte > uint8_t(SignalPredictor::kNone)) in.fail("unknown basis predictor " + std::to_string(kind_byte));
  const SignalPredictor kind = SignalPredictor(kind_byte);
  const SignalCoding means_coding = read_signal_coding(in, kind);
  coded.means_order = means_coding.order;
  std::vector<SignalCoding> codings;
  for (uint32_t i = 0; i < bases; ++i) {
    codings.push_back(read_signal_coding(in, kind));
    coded.orders.push_back(codings.back().order);
  }
  std::vector<int32_t> basis_residuals, means_residuals;
  read_residuals(in, rows, bases, frames, basis_residuals, means_residuals);
  coded.basis.resize(Eigen::Index(rows), bases);
  for (uint32_t i = 0; i < bases; ++i) {
    std::vector<int64_t> idx = signal_from_residuals(codings[i], kind, basis_residuals.data() + i * rows, rows, frames, in);
    const double step = steps.step(i + 1);
    for (size_t r = 0; r < rows; ++r) coded.basis(Eigen::Index(r), i) = double(idx[r]) * step;
  }
  std::vector<int64_t> m = signal_from_residuals(means_coding, kind, means_residuals.data(), rows, frames, in);
  coded.means.resize(Eigen::Index(rows));
  for (size_t r = 0; r < rows; ++r) coded.means(Eigen::Index(r)) = double(m[r]) * coded.means_step;
  return coded;
}

}  // namespace

CodedBasis decode_basis(ByteReader& in, uint32_t frames, uint32_t bases) {
  const size_t rows = size_t(frames) * 3;
  const uint8_t method = in.get_u8();
  if (method == uint8_t(BasisMethod::kFloat32) || method == uint8_t(BasisMethod::kFloat64))
    return decode_raw(in, rows, bases, BasisMethod(method));
  if (method == uint8_t(BasisMethod::kParametric)) return decode_parametric(in, frames, bases);
  if (method != uint8_t(BasisMethod::kCobra)) in.fail("unknown basis coding method " + std::to_string(method));
  CodedBasis coded;
  coded.law.k = in.get_f64();
  coded.law.q = in.get_f64();
  coded.law.a = in.get_f64();
  coded.means_step = in.get_f64();
  if (!power_law_is_valid(coded.law, bases)) in.fail("basis quantisation constants are not positive and finite");
  if (!(coded.means_step > 0) || !std::isfinite(coded.means_step)) in.fail("means quantisation step is invalid");
  coded.means_order = read_order(in);
  for (uint32_t i = 0; i < bases; ++i) coded.orders.push_back(read_order(in));
  std::vector<int32_t> basis_residuals, means_residuals;
  read_residuals(in, rows, bases, frames, basis_residuals, means_residuals);

  coded.basis.resize(Eigen::Index(rows), bases);
  for (uint32_t i = 0; i < bases; ++i) {
    std::vector<int64_t> idx = signal_indices(coded.orders[i], basis_residuals.data() + i * rows, rows, frames, in);
    const double step = coded.law.step(i + 1);
    for (size_t r = 0; r < rows; ++r) coded.basis(Eigen::Index(r), i) = double(idx[r]) * step;
  }
  std::vector<int64_t> m = signal_indices(coded.means_order, means_residuals.data(), rows, frames, in);
  coded.means.resize(Eigen::Index(rows));
  for (size_t r = 0; r < rows; ++r) coded.means(Eigen::Index(r)) = double(m[r]) * coded.means_step;
  return coded;
}

}  // namespace cobra
