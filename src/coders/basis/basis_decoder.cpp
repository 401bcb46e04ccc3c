#include <cmath>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/basis_residuals.hpp"
#include "coders/basis/lpc_predictor.hpp"
#include "coders/basis/predictor_orders.hpp"
#include "coders/basis/signal_quantisation.hpp"

namespace cobra {
namespace {

// The raw values (rows x bases, then the means), checked finite.
CodedBasis decode_raw(const BasisBytes& b) {
  ByteReader in = b.payload;
  const size_t rows = size_t(b.frames) * 3;
  CodedBasis coded = b.header;
  auto get = [&] {
    double v = coded.method == BasisMethod::kFloat32 ? double(in.get_f32()) : in.get_f64();
    if (!std::isfinite(v)) in.fail("raw basis value is not finite");
    return v;
  };
  coded.basis.resize(Eigen::Index(rows), b.bases);
  for (uint32_t i = 0; i < b.bases; ++i)
    for (size_t r = 0; r < rows; ++r) coded.basis(Eigen::Index(r), i) = get();
  coded.means.resize(Eigen::Index(rows));
  for (size_t r = 0; r < rows; ++r) coded.means(Eigen::Index(r)) = get();
  return coded;
}

double read_step(ByteReader& in, const char* what) {
  const double step = in.get_f64();
  if (!(step > 0) || !std::isfinite(step)) in.fail(std::string(what) + " is not positive and finite");
  return step;
}

// One signal's predictor as the parametric method sends it: its order and, for LPC, its weights.
int read_signal_coding(ByteReader& in, SignalPredictor kind, std::vector<double>& lpc_weights) {
  const int order = in.get_u8();
  if (kind == SignalPredictor::kNone) {
    if (order != 0) in.fail("a basis without prediction declares predictor order " + std::to_string(order));
    return order;
  }
  if (order < kMinPredictorOrder || order > kMaxPredictorOrder) in.fail("predictor order " + std::to_string(order));
  if (kind == SignalPredictor::kLpc)
    for (int t = 0; t < order; ++t) {
      const double w = in.get_f64();
      if (!std::isfinite(w) || std::fabs(w) > kMaxLpcWeight) in.fail("LPC weight out of range");
      lpc_weights.push_back(w);
    }
  return order;
}

void read_parametric(ByteReader& in, BasisBytes& b) {
  CodedBasis& coded = b.header;
  const uint8_t layout = in.get_u8();
  if (layout > uint8_t(StepLayout::kExplicit)) in.fail("unknown basis step layout " + std::to_string(layout));
  b.steps.layout = StepLayout(layout);
  if (b.steps.layout == StepLayout::kPowerLaw) {
    b.steps.law.k = in.get_f64();
    b.steps.law.q = in.get_f64();
    b.steps.law.a = in.get_f64();
    if (!power_law_is_valid(b.steps.law, b.bases)) in.fail("basis quantisation constants are not positive and finite");
  } else {
    const uint64_t count = b.steps.layout == StepLayout::kUniform ? 1 : b.bases;
    if (count * 8 > in.remaining()) in.fail("basis steps are truncated");
    for (uint64_t i = 0; i < count; ++i) b.steps.steps.push_back(read_step(in, "basis quantisation step"));
  }
  coded.law = b.steps.law;
  coded.means_step = read_step(in, "means quantisation step");
  const uint8_t kind_byte = in.get_u8();
  if (kind_byte > uint8_t(SignalPredictor::kNone)) in.fail("unknown basis predictor " + std::to_string(kind_byte));
  b.predictor = SignalPredictor(kind_byte);
  b.lpc_weights.resize(size_t(b.bases) + 1);
  coded.means_order = read_signal_coding(in, b.predictor, b.lpc_weights[0]);
  for (uint32_t i = 0; i < b.bases; ++i)
    coded.orders.push_back(read_signal_coding(in, b.predictor, b.lpc_weights[i + 1]));
}

void read_cobra(ByteReader& in, BasisBytes& b) {
  CodedBasis& coded = b.header;
  coded.law.k = in.get_f32();
  coded.law.q = in.get_f32();
  coded.law.a = in.get_f32();
  coded.means_step = in.get_f32();
  if (!power_law_is_valid(coded.law, b.bases)) in.fail("basis quantisation constants are not positive and finite");
  if (!(coded.means_step > 0) || !std::isfinite(coded.means_step)) in.fail("means quantisation step is invalid");
  if ((uint64_t(b.bases) + 1 + 3) / 4 > in.remaining()) in.fail("predictor orders are truncated");
  coded.orders = get_predictor_orders(size_t(b.bases) + 1, in);
  coded.means_order = coded.orders.front();
  coded.orders.erase(coded.orders.begin());
  b.steps.law = coded.law;  // (the power law layout)
  b.predictor = SignalPredictor::kPhysical;
}

// Signal `s` (0: the means, i + 1: basis vector i) from its residuals, as its predictor says.
std::vector<int64_t> signal_from_residuals(const BasisBytes& b, size_t s, const int32_t* residuals, ByteReader& in) {
  const size_t rows = size_t(b.frames) * 3;
  const int order = s == 0 ? b.header.means_order : b.header.orders[s - 1];
  switch (b.predictor) {
    case SignalPredictor::kNone: return signal_indices_unpredicted(residuals, rows);
    case SignalPredictor::kLpc: return lpc_indices(b.lpc_weights[s], residuals, rows, b.frames, in);
    default: return signal_indices(order, residuals, rows, b.frames, in);
  }
}

}  // namespace

BasisBytes read_basis(ByteReader& in, uint32_t frames, uint32_t bases) {
  BasisBytes b;
  b.frames = frames;
  b.bases = bases;
  const uint8_t method = in.get_u8();
  if (method > uint8_t(BasisMethod::kParametric)) in.fail("unknown basis coding method " + std::to_string(method));
  b.header.method = BasisMethod(method);
  if (b.header.method == BasisMethod::kFloat32 || b.header.method == BasisMethod::kFloat64) {
    const size_t rows = size_t(frames) * 3, value_bytes = b.header.method == BasisMethod::kFloat32 ? 4 : 8;
    const uint64_t bytes = (uint64_t(rows) * bases + rows) * value_bytes;
    if (bytes > in.remaining()) in.fail("raw basis is truncated");
    b.payload = ByteReader(in.get_bytes(size_t(bytes)), size_t(bytes), "raw basis");
    return b;
  }
  if (b.header.method == BasisMethod::kParametric) {
    read_parametric(in, b);
  } else {
    read_cobra(in, b);
  }
  b.payload = in.get_blob("basis residuals");
  return b;
}

CodedBasis decode_basis(const BasisBytes& b) {
  if (b.header.method == BasisMethod::kFloat32 || b.header.method == BasisMethod::kFloat64) return decode_raw(b);
  const size_t rows = size_t(b.frames) * 3;
  ByteReader in = b.payload;
  std::vector<int32_t> basis_residuals(rows * b.bases, 0), means_residuals(rows, 0);
  decode_basis_residuals(in, b.frames, basis_residuals, means_residuals);
  CodedBasis coded = b.header;
  coded.basis.resize(Eigen::Index(rows), b.bases);
  for (uint32_t i = 0; i < b.bases; ++i) {
    const std::vector<int64_t> idx = signal_from_residuals(b, i + 1, basis_residuals.data() + i * rows, in);
    const double step = b.steps.step(i + 1);
    for (size_t r = 0; r < rows; ++r) coded.basis(Eigen::Index(r), i) = double(idx[r]) * step;
  }
  const std::vector<int64_t> m = signal_from_residuals(b, 0, means_residuals.data(), in);
  coded.means.resize(Eigen::Index(rows));
  for (size_t r = 0; r < rows; ++r) coded.means(Eigen::Index(r)) = double(m[r]) * coded.means_step;
  return coded;
}

CodedBasis decode_basis(ByteReader& in, uint32_t frames, uint32_t bases) {
  return decode_basis(read_basis(in, frames, bases));
}

}  // namespace cobra
