// Little-endian byte writer and a bounds-checked reader: every read that would pass the end throws kCorrupt.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "cobra/error.hpp"

namespace cobra {

class ByteWriter {
 public:
  void put_u8(uint8_t v) { bytes_.push_back(v); }
  void put_u32(uint32_t v) { put_le(v, 4); }
  void put_u64(uint64_t v) { put_le(v, 8); }
  void put_f64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put_u64(bits);
  }
  void put_f32(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    put_u32(bits);
  }
  // LEB128: small counts cost one byte.
  void put_varint(uint64_t v) {
    while (v >= 0x80) {
      bytes_.push_back(uint8_t(v | 0x80));
      v >>= 7;
    }
    bytes_.push_back(uint8_t(v));
  }
  void put_bytes(const uint8_t* data, size_t size) { bytes_.insert(bytes_.end(), data, data + size); }
  void put_bytes(const std::vector<uint8_t>& b) { put_bytes(b.data(), b.size()); }
  // A length-prefixed blob.
  void put_blob(const std::vector<uint8_t>& b) {
    put_varint(b.size());
    put_bytes(b);
  }

  size_t size() const { return bytes_.size(); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t> take() { return std::move(bytes_); }

 private:
  void put_le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(uint8_t(v >> (8 * i)));
  }
  std::vector<uint8_t> bytes_;
};

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size, std::string what) : data_(data), size_(size), what_(std::move(what)) {}

  uint8_t get_u8() { return uint8_t(get_le(1)); }
  uint32_t get_u32() { return uint32_t(get_le(4)); }
  uint64_t get_u64() { return get_le(8); }
  double get_f64() {
    uint64_t bits = get_u64();
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  float get_f32() {
    uint32_t bits = get_u32();
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
  }
  uint64_t get_varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      uint8_t b = get_u8();
      v |= uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    fail("varint longer than 10 bytes");
  }
  // A varint that must not exceed max (a count about to size an allocation).
  uint64_t get_count(uint64_t max, const char* name) {
    uint64_t v = get_varint();
    if (v > max) fail(std::string(name) + " " + std::to_string(v) + " exceeds " + std::to_string(max));
    return v;
  }
  const uint8_t* get_bytes(size_t n) {
    need(n);
    const uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  // A length-prefixed blob, returned as a sub-reader.
  ByteReader get_blob(const std::string& what) {
    uint64_t n = get_count(remaining(), "blob length");
    return ByteReader(get_bytes(size_t(n)), size_t(n), what_ + "/" + what);
  }
  // Every byte left: a blob that ends its section needs no length.
  ByteReader get_rest(const std::string& what) {
    const size_t n = remaining();
    return ByteReader(get_bytes(n), n, what_ + "/" + what);
  }

  size_t remaining() const { return size_ - pos_; }
  size_t position() const { return pos_; }
  const uint8_t* cursor() const { return data_ + pos_; }
  bool at_end() const { return pos_ == size_; }
  void expect_end() const {
    if (!at_end()) fail(std::to_string(remaining()) + " unexpected trailing bytes");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(ErrorCode::kCorrupt, what_ + ": " + problem);
  }

 private:
  void need(size_t n) const {
    if (n > remaining()) fail("truncated (needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) + " left)");
  }
  uint64_t get_le(int n) {
    const uint8_t* p = get_bytes(size_t(n));
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(p[i]) << (8 * i);
    return v;
  }
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  std::string what_;
};

}  // namespace cobra
