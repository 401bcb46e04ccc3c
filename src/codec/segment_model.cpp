#include "codec/segment_model.hpp"

#include <algorithm>

namespace cobra {
namespace {

constexpr Eigen::Index kVertexBlock = 256;

// Clones for AVX2 and the baseline: wider registers, same IEEE operations in the same order (no FMA contraction
// under ISO C++), so every build and every machine produces the same floats.
__attribute__((target_clones("avx2", "default")))
void accumulate_block(double* acc, const double* coefficients, Eigen::Index stride, const double* b, Eigen::Index bases,
                      Eigen::Index width) {
  for (Eigen::Index i = 0; i < bases; ++i) {
    const double bi = b[i];
    const double* c = coefficients + i * stride;
    for (Eigen::Index v = 0; v < width; ++v) acc[v] += bi * c[v];
  }
}

}  // namespace

void reconstruct_frames(const SegmentModel& s, uint32_t first, uint32_t count, Eigen::Index bases, float* out) {
  const Eigen::Index vertices = s.coefficients.cols(), frames = s.frames;
  const Eigen::Index stride = s.coefficients.cols();
  // Row f of the basis, split by axis, contiguous per frame: b[k][i].
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows(3, bases);
  double acc[kVertexBlock];
  for (Eigen::Index start = 0; start < vertices; start += kVertexBlock) {
    const Eigen::Index width = std::min(kVertexBlock, vertices - start);
    const double* block = s.coefficients.data() + start;
    for (uint32_t f = first; f < first + count; ++f) {
      float* frame_out = out + (size_t(f - first) * size_t(vertices) + size_t(start)) * 3;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index row = k * frames + f;
        for (Eigen::Index i = 0; i < bases; ++i) rows(k, i) = s.basis(row, i);
        std::fill(acc, acc + width, s.means(row));
        accumulate_block(acc, block, stride, rows.row(k).data(), bases, width);
        for (Eigen::Index v = 0; v < width; ++v) frame_out[v * 3 + k] = float(acc[v]);
      }
    }
  }
}

}  // namespace cobra
