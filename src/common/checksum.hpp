// Section checksums: xxHash's XXH32, a well-kept library; any bit flip in a section changes it.
#pragma once
#include <cstddef>
#include <cstdint>

namespace cobra {
uint32_t checksum32(const uint8_t* data, size_t size);
}
