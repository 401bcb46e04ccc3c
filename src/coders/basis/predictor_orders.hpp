// The physical predictor orders of a COBRA basis (the means', then each vector's), as they travel: 2 bits each
// (order - 1), four to a byte from the low bits up (format 8; a byte each before). Shared by encoder and decoder.
#pragma once
#include <vector>

#include "coders/basis/physical_predictor.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

inline void put_predictor_orders(const std::vector<int>& orders, ByteWriter& out) {
  static_assert(kMaxPredictorOrder - kMinPredictorOrder < 4, "an order must fit in 2 bits");
  for (size_t first = 0; first < orders.size(); first += 4) {
    uint8_t packed = 0;
    for (size_t j = first; j < orders.size() && j < first + 4; ++j)
      packed |= uint8_t((orders[j] - kMinPredictorOrder) << (2 * (j - first)));
    out.put_u8(packed);
  }
}

// Bits of the last byte past the last order must be zero, so that a stream has one spelling.
inline std::vector<int> get_predictor_orders(size_t count, ByteReader& in) {
  std::vector<int> orders(count);
  for (size_t first = 0; first < count; first += 4) {
    const uint8_t packed = in.get_u8();
    const size_t here = std::min<size_t>(4, count - first);
    if (here < 4 && (packed >> (2 * here)) != 0) in.fail("predictor orders: unused bits are set");
    for (size_t j = 0; j < here; ++j) orders[first + j] = kMinPredictorOrder + ((packed >> (2 * j)) & 3);
  }
  return orders;
}

}  // namespace cobra
