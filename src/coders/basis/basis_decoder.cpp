#include <cmath>

#include "coders/basis/basis_coder.hpp"
#include "coders/basis/signal_quantisation.hpp"
#include "coders/entropy/symbol_coder.hpp"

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

}  // namespace

CodedBasis decode_basis(ByteReader& in, uint32_t frames, uint32_t bases) {
  const size_t rows = size_t(frames) * 3;
  const uint8_t method = in.get_u8();
  if (method == uint8_t(BasisMethod::kFloat32) || method == uint8_t(BasisMethod::kFloat64))
    return decode_raw(in, rows, bases, BasisMethod(method));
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
  std::vector<int32_t> basis_residuals = decode_residuals(in, uint64_t(rows) * bases);
  std::vector<int32_t> means_residuals = decode_residuals(in, rows);
  if (basis_residuals.size() != rows * bases || means_residuals.size() != rows)
    in.fail("basis residual counts do not match the header");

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
