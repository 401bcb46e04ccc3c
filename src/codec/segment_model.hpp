// What a decoded temporal segment holds: t = B c + m per vertex, and the one reconstruction routine that both the
// encoder (for its own error figures) and the decoder run, so they agree to the bit.
#pragma once
#include <Eigen/Dense>
#include <cstdint>

namespace cobra {

using RowMajorFloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// In float, as a renderer holds it: the decoded basis scaled by the coefficient step, the coefficients' integer
// indices (exact in float below 2^24), the decoded means. 4 bytes per coefficient: a lone frame streams N_B x V
// floats from memory, half what doubles would.
struct SegmentModel {
  uint32_t first_frame = 0;
  uint32_t frames = 0;
  Eigen::MatrixXf basis;            // 3 * frames x N_B: float(B^ * coefficient step)
  Eigen::VectorXf means;            // 3 * frames: float(m^)
  RowMajorFloatMatrix coefficients;  // N_B x V: float(index)
};

// The model from the decoded basis and means, the coefficient indices (vertex-major, indices[v * N_B + i]) and step.
SegmentModel make_segment_model(uint32_t first_frame, uint32_t frames, const Eigen::MatrixXd& basis,
                                const Eigen::VectorXd& means, const int32_t* indices, uint32_t vertices, double step);

// Frames [first, first + count) of the segment (segment-local numbering) into out, count * V * 3 floats, xyz
// interleaved, using the first `bases` basis vectors (fewer gives a coarser preview). Each value is
// m + sum_{i < bases} b_i c_i summed in that order in float, whatever the frame range, thread count or CPU (no FMA
// contraction; the AVX2 clone does the same operations four or eight at a time): a frame decodes to the same floats
// alone or with others. Cost O(count * bases * V); vertex blocks keep the coefficients in cache and are shared
// between up to `threads` threads.
void reconstruct_frames(const SegmentModel& segment, uint32_t first, uint32_t count, Eigen::Index bases, float* out,
                        int threads = 1);

}  // namespace cobra
