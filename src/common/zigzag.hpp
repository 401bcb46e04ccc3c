// Signed <-> unsigned mapping so that small magnitudes of either sign become small symbols.
#pragma once
#include <cstdint>

namespace cobra {
inline uint32_t zigzag_encode(int32_t v) { return (uint32_t(v) << 1) ^ uint32_t(v >> 31); }
inline int32_t zigzag_decode(uint32_t u) { return int32_t(u >> 1) ^ -int32_t(u & 1); }
}  // namespace cobra
