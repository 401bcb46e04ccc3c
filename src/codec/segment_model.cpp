#include "codec/segment_model.hpp"

#include <algorithm>
#include <cstring>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include "common/multiversion.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

constexpr Eigen::Index kVertexBlock = 256;
#if defined(__wasm__)
constexpr int kLanes = 4;           // one SIMD128 register: 12 accumulators then fit the engine's 16 vector registers
#else
constexpr int kLanes = 8;           // one AVX register of floats (two SSE ones)
#endif
constexpr int kRowsPerPass = 12;    // output rows (4 frames x 3 axes) sharing each load of the coefficients

// out[r][v] = means[r] + sum_i b[r][i] c[i][v], for R rows and kLanes vertices at a time: the R accumulators stay in
// registers while i runs, so each coefficient load feeds R multiply-adds. Per output value the operations and
// their order are those of the plain loop (no fused multiply-add: -ffp-contract=off), so any clone, any R, any blocking
// and either coefficient storage (int16 converts to float exactly) give the same floats.
using Lanes = float __attribute__((vector_size(4 * kLanes)));  // GCC vectors: one AVX register, or two SSE ones

#if defined(__wasm_simd128__)
// kLanes coefficients as floats into v (by reference: a vector passed by value changes ABI between the clones).
inline __attribute__((always_inline)) void load_lanes(const float* c, Lanes& v) { std::memcpy(&v, c, sizeof v); }
// Clang 14 scalarises every int16 -> float vector conversion on WebAssembly (lane by lane); a widening load and
// the magic-number conversion stay vectors: the bits of 1.5 * 2^23 + x read as a float are exactly 1.5 * 2^23 + x
// (ulp 1 there), so subtracting 1.5 * 2^23 gives float(x) exactly for |x| < 2^22. (GCC vectorises the plain loop.)
inline __attribute__((always_inline)) void load_lanes(const int16_t* c, Lanes& v) {
  const v128_t magic = wasm_i32x4_add(wasm_i32x4_load16x4(c), wasm_i32x4_splat(0x4B400000));
  v = Lanes(wasm_f32x4_sub(magic, wasm_f32x4_splat(12582912.0f)));
}
#endif

// The output vertex of a block's vertex v: at[v], or v itself (at null: the model's vertices are the output's).
inline __attribute__((always_inline)) size_t output_index(const uint32_t* at, Eigen::Index v) {
  return at ? size_t(at[v]) : size_t(v);
}

// (R is fixed at kRowsPerPass.) b holds the rows' basis values interleaved, b[i * kRowsPerPass + r], so that one
// pointer walks them (WebAssembly has no scaled addressing). The coefficients are floats: int16 ones are converted
// per vertex block first, once for all the rows that share them. Vector is a GCC vector of floats, its width the
// vertices done at a time.
template <typename Vector>
inline __attribute__((always_inline)) void accumulate_rows_body(float* const* out, const float* means, const float* b,
                                                                const float* coefficients, Eigen::Index stride,
                                                                Eigen::Index bases, Eigen::Index width,
                                                                const uint32_t* at) {
  constexpr int lanes = int(sizeof(Vector) / sizeof(float));
  Eigen::Index v0 = 0;
  for (; v0 + lanes <= width; v0 += lanes) {
    Vector acc[kRowsPerPass];
    for (int r = 0; r < kRowsPerPass; ++r) acc[r] = Vector{} + means[r];
    const float* bi = b;
    const float* ci = coefficients + v0;
    for (Eigen::Index i = 0; i < bases; ++i, bi += kRowsPerPass, ci += stride) {
      Vector c;
      std::memcpy(&c, ci, sizeof c);
      for (int r = 0; r < kRowsPerPass; ++r) acc[r] += bi[r] * c;
    }
    for (int r = 0; r < kRowsPerPass; ++r)
      for (int j = 0; j < lanes; ++j) out[r][output_index(at, v0 + j) * 3] = acc[r][j];
  }
  for (; v0 < width; ++v0)
    for (int r = 0; r < kRowsPerPass; ++r) {
      float acc = means[r];
      for (Eigen::Index i = 0; i < bases; ++i) acc += b[i * kRowsPerPass + r] * coefficients[i * stride + v0];
      out[r][output_index(at, v0) * 3] = acc;
    }
}

COBRA_MULTIVERSIONED
void accumulate_rows_in_lanes(float* const* out, const float* means, const float* b, const float* coefficients,
                              Eigen::Index stride, Eigen::Index bases, Eigen::Index width, const uint32_t* at) {
  accumulate_rows_body<Lanes>(out, means, b, coefficients, stride, bases, width, at);
}

#if defined(__x86_64__) && defined(__ELF__)
// With AVX-512, 16 vertices at a time in 12 of its 32 registers: half the instructions of the 8-lane kernel for the
// same sums (each output its own, in the same order: the same floats). A clone cannot change the vector width.
using WideLanes = float __attribute__((vector_size(64)));
__attribute__((target("avx512f"))) void accumulate_rows_wide(float* const* out, const float* means, const float* b,
                                                             const float* coefficients, Eigen::Index stride,
                                                             Eigen::Index bases, Eigen::Index width,
                                                             const uint32_t* at) {
  accumulate_rows_body<WideLanes>(out, means, b, coefficients, stride, bases, width, at);
}
#endif

void accumulate_rows(float* const* out, const float* means, const float* b, const float* coefficients,
                     Eigen::Index stride, Eigen::Index bases, Eigen::Index width, const uint32_t* at) {
#if defined(__x86_64__) && defined(__ELF__)
  if (__builtin_cpu_supports("avx512f"))
    return accumulate_rows_wide(out, means, b, coefficients, stride, bases, width, at);
#endif
  accumulate_rows_in_lanes(out, means, b, coefficients, stride, bases, width, at);
}

// The same sums for one frame (3 rows, b[i * 3 + r]): accumulators for the whole block in L1 and the coefficients
// streamed row by row, which the hardware prefetcher follows (a lone frame reads N_B x V indices once; bandwidth is
// all that counts, so int16 indices are read as they are). One multiversioned function per coefficient type.
template <typename Coefficient>
inline __attribute__((always_inline)) void accumulate_frame_body(float* const* out, const float* means, const float* b,
                                                                 const Coefficient* coefficients, Eigen::Index stride,
                                                                 Eigen::Index bases, Eigen::Index width,
                                                                 const uint32_t* at) {
  float acc[3][kVertexBlock];
  for (int r = 0; r < 3; ++r) std::fill(acc[r], acc[r] + width, means[r]);
  const Coefficient* c = coefficients;
  // Each coefficient converted once for its three rows (a pass per row converted and loaded it three times).
  for (Eigen::Index i = 0; i < bases; ++i, c += stride) {
    const float bx = b[i * 3], by = b[i * 3 + 1], bz = b[i * 3 + 2];
    Eigen::Index v = 0;
#if defined(__wasm_simd128__)
    for (; v + kLanes <= width; v += kLanes) {  // clang does not vectorise int16 -> float there (see load_lanes)
      Lanes cv, ax, ay, az;
      load_lanes(c + v, cv);
      load_lanes(acc[0] + v, ax);
      load_lanes(acc[1] + v, ay);
      load_lanes(acc[2] + v, az);
      ax += bx * cv;
      ay += by * cv;
      az += bz * cv;
      std::memcpy(acc[0] + v, &ax, sizeof ax);
      std::memcpy(acc[1] + v, &ay, sizeof ay);
      std::memcpy(acc[2] + v, &az, sizeof az);
    }
#endif
    for (; v < width; ++v) {
      const float cv = float(c[v]);
      acc[0][v] += bx * cv;
      acc[1][v] += by * cv;
      acc[2][v] += bz * cv;
    }
  }
  for (int r = 0; r < 3; ++r)
    for (Eigen::Index v = 0; v < width; ++v) out[r][output_index(at, v) * 3] = acc[r][v];
}

#define COBRA_FRAME_KERNEL(COEFFICIENT)                                                                      \
  COBRA_MULTIVERSIONED void accumulate_frame(float* const* out, const float* means, const float* b,           \
                                             const COEFFICIENT* coefficients, Eigen::Index stride,           \
                                             Eigen::Index bases, Eigen::Index width, const uint32_t* at) {   \
    accumulate_frame_body(out, means, b, coefficients, stride, bases, width, at);                            \
  }
COBRA_FRAME_KERNEL(float)
COBRA_FRAME_KERNEL(int16_t)
#undef COBRA_FRAME_KERNEL

}  // namespace

const float* SegmentModel::float_coefficients(std::vector<float>& scratch) const {
  if (narrow_coefficients.empty()) return wide_coefficients.data();
  scratch.assign(narrow_coefficients.begin(), narrow_coefficients.end());
  return scratch.data();
}

SegmentModel make_segment_model(uint32_t first_frame, uint32_t frames, const Eigen::MatrixXd& basis,
                                const Eigen::VectorXd& means, const int32_t* indices, uint32_t vertices, double step,
                                CoefficientStorage storage) {
  SegmentModel m;
  m.first_frame = first_frame;
  m.frames = frames;
  m.vertices = vertices;
  m.basis = (basis * step).cast<float>();
  m.means = means.cast<float>();
  const size_t n = size_t(basis.cols()), count = n * vertices;
  const bool narrow = storage == CoefficientStorage::kNarrowWhenItFits &&
                      std::all_of(indices, indices + count, [](int32_t q) { return q >= INT16_MIN && q <= INT16_MAX; });
  if (narrow) {
    m.narrow_coefficients.assign(indices, indices + count);
  } else {
    m.wide_coefficients.assign(indices, indices + count);
  }
  return m;
}

void reconstruct_frames(const SegmentModel& s, uint32_t first, uint32_t count, Eigen::Index bases, float* out,
                        int threads, const OutputVertices& placed) {
  const Eigen::Index vertices = s.vertices, frames = s.frames;
  const size_t frame_vertices = placed.vertices ? placed.vertices : s.vertices;
  const Eigen::Index stride = vertices;
  // Output rows in order (frame, axis), in groups of kRowsPerPass while that many remain, then of 3. A group from
  // row r0 holds its basis values at rows[r0 * bases + i * group + r] (interleaved, as the kernels walk them).
  const Eigen::Index row_count = 3 * Eigen::Index(count);
  const Eigen::Index full_passes_end = row_count / kRowsPerPass * kRowsPerPass;
  std::vector<float> rows(size_t(row_count) * size_t(bases));
  Eigen::VectorXf means(row_count);
  for (Eigen::Index row = 0; row < row_count; ++row) {
    const Eigen::Index source = (row % 3) * frames + first + row / 3;
    const Eigen::Index group = row < full_passes_end ? kRowsPerPass : 3;
    const Eigen::Index r = row < full_passes_end ? row % kRowsPerPass : (row - full_passes_end) % 3, r0 = row - r;
    for (Eigen::Index i = 0; i < bases; ++i) rows[size_t(r0 * bases + i * group + r)] = s.basis(source, i);
    means(row) = s.means(source);
  }
  const Eigen::Index blocks = (vertices + kVertexBlock - 1) / kVertexBlock;
  parallel_for(blocks, threads, [&](int64_t b) {
    const Eigen::Index start = b * kVertexBlock, width = std::min(kVertexBlock, vertices - start);
    // The block's coefficients as floats: the model's own, or int16 ones converted once for every row group (into
    // a contiguous copy, which also keeps them in L2) unless there is only the one group of a lone frame.
    const bool narrow = !s.narrow_coefficients.empty();
    const bool convert = narrow && row_count > 3;
    std::vector<float> converted;
    if (convert) {
      converted.resize(size_t(bases) * size_t(width));
      for (Eigen::Index i = 0; i < bases; ++i) {
        const int16_t* from = s.narrow_coefficients.data() + i * stride + start;
        float* to = converted.data() + i * width;
        Eigen::Index v = 0;
#if defined(__wasm_simd128__)
        for (; v + kLanes <= width; v += kLanes) {
          Lanes c;
          load_lanes(from + v, c);
          std::memcpy(to + v, &c, sizeof c);
        }
#endif
        for (; v < width; ++v) to[v] = float(from[v]);
      }
    }
    const float* block = convert ? converted.data() : narrow ? nullptr : s.wide_coefficients.data() + start;
    const Eigen::Index block_stride = convert ? width : stride;
    float* targets[kRowsPerPass];
    for (Eigen::Index r0 = 0; r0 < row_count;) {
      const int group = row_count - r0 >= kRowsPerPass ? kRowsPerPass : 3;
      // Without a vertex map a block's outputs start at its first vertex; with one, the map places each.
      const uint32_t* at = placed.vertex ? placed.vertex + start : nullptr;
      for (int r = 0; r < group; ++r) {
        const Eigen::Index row = r0 + r, frame = row / 3, axis = row % 3;
        targets[r] = out + (size_t(frame) * frame_vertices + (at ? 0 : size_t(start))) * 3 + axis;
      }
      const float* b_rows = rows.data() + r0 * bases;
      const float* m = means.data() + r0;
      if (group == kRowsPerPass) {
        accumulate_rows(targets, m, b_rows, block, block_stride, bases, width, at);
      } else if (block) {
        accumulate_frame(targets, m, b_rows, block, block_stride, bases, width, at);
      } else {
        accumulate_frame(targets, m, b_rows, s.narrow_coefficients.data() + start, stride, bases, width, at);
      }
      r0 += group;
    }
  });
}

}  // namespace cobra
