// What a decoded temporal segment holds: t = B^ c + m^ per vertex, and the one reconstruction routine that both the
// encoder (for its own error figures) and the decoder run, so they agree to the bit.
#pragma once
#include <Eigen/Dense>
#include <cstdint>

namespace cobra {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct SegmentModel {
  uint32_t first_frame = 0;
  uint32_t frames = 0;
  Eigen::MatrixXd basis;        // 3 * frames x N_B, decoded
  Eigen::VectorXd means;        // 3 * frames, decoded
  RowMajorMatrix coefficients;  // N_B x V, decoded (step * index)
};

// Frames [first, first + count) of the segment (segment-local numbering) into out, count * V * 3 floats, xyz
// interleaved, using the first `bases` basis vectors (fewer gives a coarser preview). Each value is
// m + sum_{i < bases} b_i c_i summed in that order in double precision, whatever the frame range: a frame decodes to
// the same floats alone or with others. Cost O(count * bases * V); vertex blocks keep the coefficients in cache.
void reconstruct_frames(const SegmentModel& segment, uint32_t first, uint32_t count, Eigen::Index bases, float* out);

}  // namespace cobra
