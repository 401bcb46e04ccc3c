// What a decoded temporal segment holds: t = B c + m per vertex, and the one reconstruction routine that both the
// encoder (for its own error figures) and the decoder run, so they agree to the bit.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace cobra {

// In float, as a renderer holds it: the decoded basis scaled by the coefficient step, the decoded means; the
// coefficients' integer indices as int16 when every one fits, else as float (exact below 2^24). A lone frame
// streams all N_B x V indices from memory, so 2 bytes each instead of 4 is nearly half its time.
struct SegmentModel {
  uint32_t first_frame = 0;
  uint32_t frames = 0;
  uint32_t vertices = 0;
  Eigen::MatrixXf basis;  // 3 * frames x N_B: float(B^ * coefficient step)
  Eigen::VectorXf means;  // 3 * frames: float(m^)
  // N_B x V, row-major (index i of vertex v at i * V + v): one of the two is filled.
  std::vector<int16_t> narrow_coefficients;
  std::vector<float> wide_coefficients;

  Eigen::Index bases() const { return basis.cols(); }
  size_t bytes() const {
    return sizeof(float) * size_t(basis.size() + means.size()) + sizeof(int16_t) * narrow_coefficients.size() +
           sizeof(float) * wide_coefficients.size();
  }
  // The coefficients as floats, N_B x V row-major: the model's own when wide, else converted into `scratch`.
  const float* float_coefficients(std::vector<float>& scratch) const;
  void release_coefficients() {
    narrow_coefficients = std::vector<int16_t>();
    wide_coefficients = std::vector<float>();
  }
};

// The basis vectors a reconstruction asking for at most `max_bases` uses (in uint32_t: Eigen::Index is 32-bit on
// wasm32, where UINT32_MAX, "all of them", would turn negative).
inline Eigen::Index basis_count_for(const SegmentModel& segment, uint32_t max_bases) {
  return Eigen::Index(std::min<uint64_t>(max_bases, uint64_t(segment.bases())));
}

enum class CoefficientStorage { kNarrowWhenItFits, kWide };

// The model from the decoded basis and means, the coefficient indices (N_B x V, basis-major: indices[i * V + v]) and
// the step.
// kWide is for tests comparing the two storages.
SegmentModel make_segment_model(uint32_t first_frame, uint32_t frames, const Eigen::MatrixXd& basis,
                                const Eigen::VectorXd& means, const int32_t* indices, uint32_t vertices, double step,
                                CoefficientStorage storage = CoefficientStorage::kNarrowWhenItFits);

// Where reconstruct_frames writes a model's vertex v: output vertex vertex[v] (null: v) of frames `vertices` long
// (0: the model's own count). A vertex cluster's model writes its vertices among the whole mesh's.
struct OutputVertices {
  const uint32_t* vertex = nullptr;
  uint32_t vertices = 0;
};

// Frames [first, first + count) of the segment (segment-local numbering) into out, count * V * 3 floats, xyz
// interleaved, using the first `bases` basis vectors (fewer gives a coarser preview). Each value is
// m + sum_{i < bases} b_i c_i summed in that order in float, whatever the frame range, thread count, coefficient
// storage or CPU (no FMA contraction; the AVX2 clone does the same operations four or eight at a time): a frame
// decodes to the same floats alone or with others. Cost O(count * bases * V); vertex blocks keep the coefficients
// in cache and are shared between up to `threads` threads.
void reconstruct_frames(const SegmentModel& segment, uint32_t first, uint32_t count, Eigen::Index bases, float* out,
                        int threads = 1, const OutputVertices& placed = {});

}  // namespace cobra
