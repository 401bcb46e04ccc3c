#include "common/checksum.hpp"

#include <xxhash.h>

namespace cobra {
uint32_t checksum32(const uint8_t* data, size_t size) { return XXH32(data, size, 0x636f6272u /* "cobr" */); }
}  // namespace cobra
