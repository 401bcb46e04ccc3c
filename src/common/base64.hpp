// Base64 (RFC 4648, with padding) for data: URIs in glTF files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cobra {

inline std::string base64_encode(const uint8_t* data, size_t size) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const uint32_t n = uint32_t(data[i]) << 16 | (i + 1 < size ? uint32_t(data[i + 1]) << 8 : 0) |
                       (i + 2 < size ? uint32_t(data[i + 2]) : 0);
    out += table[n >> 18 & 63];
    out += table[n >> 12 & 63];
    out += i + 1 < size ? table[n >> 6 & 63] : '=';
    out += i + 2 < size ? table[n & 63] : '=';
  }
  return out;
}

inline std::string base64_encode(const std::vector<uint8_t>& bytes) { return base64_encode(bytes.data(), bytes.size()); }

}  // namespace cobra
