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

// Frame `local_frame` of the segment into out (V * 3 floats, xyz interleaved). Uses the first `bases` basis vectors
// (fewer gives a coarser preview). Cost O(N_B * V); the summation order is fixed, so results do not depend on which
// frames are decoded or in what order.
void reconstruct_frame(const SegmentModel& segment, uint32_t local_frame, Eigen::Index bases, float* out);

}  // namespace cobra
