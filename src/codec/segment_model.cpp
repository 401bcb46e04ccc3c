#include "codec/segment_model.hpp"

#include <vector>

namespace cobra {

void reconstruct_frame(const SegmentModel& s, uint32_t local_frame, Eigen::Index bases, float* out) {
  const Eigen::Index v_count = s.coefficients.cols(), f_count = s.frames;
  thread_local std::vector<double> axis;
  axis.assign(size_t(v_count), 0.0);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Index row = k * f_count + local_frame;
    double* acc = axis.data();
    std::fill(axis.begin(), axis.end(), s.means(row));
    for (Eigen::Index i = 0; i < bases; ++i) {
      const double b = s.basis(row, i);
      const double* c = s.coefficients.row(i).data();
      for (Eigen::Index v = 0; v < v_count; ++v) acc[v] += b * c[v];
    }
    for (Eigen::Index v = 0; v < v_count; ++v) out[v * 3 + k] = float(acc[v]);
  }
}

}  // namespace cobra
