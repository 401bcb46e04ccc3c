// Adaptive binary range coding, LZMA's coder (32-bit range, carry through a cached byte) with a probability that
// adapts at two rates at once: each decision costs -log2 p of the probability its context has learnt. Written here
// rather than taken from a library: Draco's adaptive bit coder keeps one stream per context and 8-bit probabilities,
// and the LZMA SDK and xz do not export theirs.
//
// A coder codes decisions, each with an AdaptiveBit (the context), and raw bits ("bypass": probability 1/2). Format
// 8 trims LZMA's framing: the first byte, always 0, is not sent, and the final flush sends one byte of a value in the
// last interval whose three lower bytes are zero, instead of four. The decoder reads past the end of its bytes as
// zeros: the encoder's streams need exactly kFlushZeroBytes of them, so callers refuse one that needed more
// (overran()) once they have decoded what they expect. Nothing here can read out of bounds or loop on garbage.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cobra {

// Probability that the next decision is 0, learnt by two estimators (fast: 1/32 of the error per decision, slow:
// 1/512) whose mean is used: quick to follow a change, precise when the statistics hold. A fresh context learns
// faster still: the n-th decision moves each estimator by 2^-floor(log2(n + 1)) of the error until that reaches its
// rate, about a running mean, which is what the contexts of a short clip (a few hundred decisions each) most lack:
// against the fixed rates 1/16 and 1/128 this took 0.6% off the twelve shared animations, up to 1.5% on the short
// ones. The update is monotone, so a run of ones bounds the estimators from below: the 15-bit mean stays within
// [23, 32744] of 2^15, never 0 or 1.
class AdaptiveBit {
 public:
  uint32_t p0() const { return (uint32_t(fast_) + slow_) >> 2; }  // of 2^15
  // Starts as if `seen` decisions (at least kLeastPrimedDecisions) had left it at p0_of_65536 (clamped to keep
  // both estimators at least 15 from 0 and 1, where their updates at shifts of 4 and more leave them: p0() stays
  // within [7, 32760]).
  void prime(uint32_t p0_of_65536, uint16_t seen) {
    const uint32_t p = p0_of_65536 < 64 ? 64 : p0_of_65536 > 65472 ? 65472 : p0_of_65536;
    fast_ = slow_ = uint16_t(p);
    seen_ = seen < kLeastPrimedDecisions ? kLeastPrimedDecisions : seen > kWarmDecisions ? kWarmDecisions : seen;
  }
  static constexpr uint16_t kLeastPrimedDecisions = 14;  // (the 15th decision moves at shifts of 4)
  // Written without branches on the bit (which is hard to predict): both outcomes computed, one kept.
  void update(int bit) {
    if (__builtin_expect(seen_ < kWarmDecisions, 0)) {
      const int warm = 31 - __builtin_clz(uint32_t(seen_) + 2);  // floor(log2(n + 1)) for the n-th decision
      ++seen_;
      move(bit, warm < kFastShift ? warm : kFastShift, warm);
    } else {
      move(bit, kFastShift, kSlowShift);  // constant shifts: what a context spends nearly all its decisions on
    }
  }

 private:
  void move(int bit, int fast_shift, int slow_shift) {
    const uint32_t fast = fast_, slow = slow_;
    fast_ = uint16_t(bit ? fast - (fast >> fast_shift) : fast + ((65535 - fast) >> fast_shift));
    slow_ = uint16_t(bit ? slow - (slow >> slow_shift) : slow + ((65535 - slow) >> slow_shift));
  }

  static constexpr int kFastShift = 5, kSlowShift = 9;
  static constexpr uint16_t kWarmDecisions = (1u << kSlowShift) - 2;  // from then on both rates are at their floor
  uint16_t fast_ = 32768, slow_ = 32768;
  uint16_t seen_ = 0;  // decisions so far, up to kWarmDecisions
};

constexpr int kProbabilityBits = 15;
constexpr uint32_t kRangeTop = 1u << 24;
constexpr size_t kFlushZeroBytes = 3;  // the final value's bytes the encoder leaves for the decoder to read as zeros

class RangeEncoder {
 public:
  // Returns `bit`, so that one template codes both ways (see RangeDecoder::code).
  int code(AdaptiveBit& context, int bit) {
    const uint32_t bound = (range_ >> kProbabilityBits) * context.p0();
    if (bit) {
      low_ += bound;
      range_ -= bound;
    } else {
      range_ = bound;
    }
    context.update(bit);
    while (range_ < kRangeTop) {
      range_ <<= 8;
      shift_low();
    }
    return bit;
  }
  // The low `count` bits of `value`, most significant first, at probability 1/2 each (count <= 32).
  uint32_t bypass(uint32_t value, int count) {
    for (int k = count - 1; k >= 0; --k) {
      range_ >>= 1;
      if ((value >> k) & 1) low_ += range_;
      while (range_ < kRangeTop) {
        range_ <<= 8;
        shift_low();
      }
    }
    return value;
  }
  // Ends the stream with the value of [low, low + range) whose lower 24 bits are zero (range >= 2^24 holds one):
  // only its top byte is sent, after the bytes still held back.
  std::vector<uint8_t> finish() {
    low_ = (low_ + (kRangeTop - 1)) & ~uint64_t(kRangeTop - 1);
    shift_low();
    shift_low();
    bytes_.erase(bytes_.begin());  // LZMA's first byte: the initial cache, always 0 (low + range never carries into it)
    return std::move(bytes_);
  }
  // Bytes so far plus those finish() will add: what the decisions coded so far cost.
  // (the held-back bytes, then the final value's top byte, less the first byte)
  size_t size() const { return bytes_.size() + size_t(pending_); }

 private:
  void shift_low() {
    if (uint32_t(low_) < 0xFF000000u || (low_ >> 32) != 0) {
      const uint8_t carry = uint8_t(low_ >> 32);
      uint8_t byte = cache_;
      do {
        bytes_.push_back(uint8_t(byte + carry));
        byte = 0xFF;
      } while (--pending_ != 0);
      cache_ = uint8_t(low_ >> 24);
    }
    ++pending_;
    low_ = (low_ & 0x00FFFFFFu) << 8;
  }

  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t pending_ = 1;  // bytes held back: the cache and the 0xFF bytes after it, which a carry may still change
  std::vector<uint8_t> bytes_;
};

class RangeDecoder {
 public:
  RangeDecoder(const uint8_t* data, size_t size) : data_(data), end_(data + size) {
    for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next_byte();  // (the encoder's first byte, 0, is not sent)
  }
  // Decodes a decision in `context`; `bit` (what an encoder would code) is ignored.
  int code(AdaptiveBit& context, int /*bit*/ = 0) {
    const uint32_t bound = (range_ >> kProbabilityBits) * context.p0();
    const int bit = code_ >= bound;
    code_ -= bit ? bound : 0;
    range_ = bit ? range_ - bound : bound;
    context.update(bit);
    while (range_ < kRangeTop) {
      range_ <<= 8;
      code_ = (code_ << 8) | next_byte();
    }
    return bit;
  }
  uint32_t bypass(uint32_t /*value*/, int count) {
    uint32_t value = 0;
    for (int k = 0; k < count; ++k) {
      range_ >>= 1;
      const uint32_t bit = code_ >= range_;
      code_ -= range_ & (0u - bit);
      value = (value << 1) | bit;
      while (range_ < kRangeTop) {
        range_ <<= 8;
        code_ = (code_ << 8) | next_byte();
      }
    }
    return value;
  }
  // True if decoding needed more bytes past the end than the encoder's flush leaves out: the stream is not one the
  // encoder made (or was cut short).
  bool overran() const { return zeros_read_ > kFlushZeroBytes; }

 private:
  uint32_t next_byte() {
    if (data_ == end_) {
      zeros_read_ += zeros_read_ <= kFlushZeroBytes;  // (saturates: garbage may ask for any number)
      return 0;
    }
    return *data_++;
  }

  const uint8_t* data_;
  const uint8_t* end_;
  uint32_t range_ = 0xFFFFFFFFu;
  uint32_t code_ = 0;
  size_t zeros_read_ = 0;
};

}  // namespace cobra
