#include "coders/basis/basis_residuals.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "coders/entropy/adaptive_integer.hpp"

namespace cobra {
namespace {

constexpr uint32_t kClassBounds[] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
constexpr int kClasses = int(sizeof kClassBounds / sizeof kClassBounds[0]) + 2;  // + below the first + block start
constexpr uint32_t kMagnitudeCap = 1u << 24;                                     // keeps the activity sums in range

struct SignalContexts {
  SignalContexts() {
    prime_by_activity(classes, kClassBounds, kResidualPrior);  // (format 8; the block's first sample: fresh)
  }
  std::array<IntegerContexts, kClasses> classes;
  // Signs: after a negative residual; after a zero one or at a block's start; after a positive one.
  std::array<AdaptiveBit, 3> signs;
};

// Activity of sample j: floor((4|r_{j-1}| + 2|r_{j-2}| + 2|r_{j-3}|) / 3) within the block, plus |r| of the same
// sample in the vector before (0 for the first). Of the weightings tried on the twelve shared animations at KG 0.3
// this coded the basis smallest: the two samples before alone (2:1) cost 1.7% more, without the vector before 1.5%.
int activity_class(const uint32_t* block_magnitudes, size_t j, uint32_t vector_before) {
  if (j == 0) return kClasses - 1;
  const uint32_t m1 = block_magnitudes[j - 1], m2 = j > 1 ? block_magnitudes[j - 2] : 0,
                 m3 = j > 2 ? block_magnitudes[j - 3] : 0;
  const uint32_t activity = (4 * m1 + 2 * m2 + 2 * m3) / 3 + vector_before;
  int c = 0;
  for (uint32_t bound : kClassBounds) c += int(activity >= bound);
  return c;
}

// Vectors of `rows` residuals (three blocks each), one after the other; a decoder writes `values`.
template <class Coder>
void code_vectors(Coder& coder, SignalContexts& k, int32_t* values, size_t count, size_t block) {
  const size_t rows = 3 * block;
  std::vector<uint32_t> before(rows, 0), magnitudes(rows, 0);
  for (size_t start = 0; start < count; start += rows) {
    for (size_t r = 0; r < rows; ++r) {
      const size_t block_start = r - r % block;
      const int c = activity_class(magnitudes.data() + block_start, r - block_start, before[r]);
      // The sign in the context of the sign before it in the block (none for the block's first).
      const int32_t previous = r == block_start ? 0 : values[start + r - 1];
      const int sign_class = (previous > 0) - (previous < 0) + 1;
      const int64_t value = code_signed(coder, k.classes[size_t(c)], k.signs[size_t(sign_class)], values[start + r]);
      values[start + r] = int32_t(value > INT32_MAX ? INT32_MAX : value);  // only a decoder's garbage reaches 2^31
      const uint64_t magnitude = uint64_t(value < 0 ? -value : value);
      magnitudes[r] = uint32_t(magnitude < kMagnitudeCap ? magnitude : kMagnitudeCap);
    }
    std::swap(before, magnitudes);
  }
}

}  // namespace

size_t encode_basis_residuals(const std::vector<int32_t>& basis, const std::vector<int32_t>& means, size_t block,
                              ByteWriter& out) {
  RangeEncoder coder;
  SignalContexts basis_contexts, means_contexts;
  std::vector<int32_t> b = basis, m = means;
  code_vectors(coder, basis_contexts, b.data(), b.size(), block);
  const size_t after_basis = coder.size();
  code_vectors(coder, means_contexts, m.data(), m.size(), block);
  const std::vector<uint8_t> bytes = coder.finish();
  out.put_blob(bytes);
  return bytes.size() - std::min(after_basis, bytes.size());
}

void decode_basis_residuals(const ByteReader& blob, size_t block, std::vector<int32_t>& basis,
                            std::vector<int32_t>& means) {
  RangeDecoder coder(blob.cursor(), blob.remaining());
  SignalContexts basis_contexts, means_contexts;
  code_vectors(coder, basis_contexts, basis.data(), basis.size(), block);
  code_vectors(coder, means_contexts, means.data(), means.size(), block);
  if (coder.overran()) blob.fail("cut short");
}

}  // namespace cobra
