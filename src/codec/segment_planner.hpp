// Where the temporal segments of one window of frames go, and each one's share of the error budget.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/segmentation.hpp"
#include "analysis/trajectory_pca.hpp"

namespace cobra {

constexpr uint32_t kMaxWindowFrames = 1024;            // a window's Gram is (3 * 1024)^2 doubles at most
constexpr uint64_t kMaxWindowBytes = uint64_t(512) << 20;  // and its frames at most this much float32
constexpr uint32_t kMinSegmentFrames = 40;             // shorter runs are not worth their basis

// Frames per window for an animation of this many vertices (every window but the last this long or one shorter).
uint32_t window_frame_limit(uint32_t vertices);

struct PlannedSegment {
  FrameRun run;          // within the window
  TrajectoryGram gram;   // the run's own
  double error_share = 1;  // fraction of the window's squared error budget
};

// fixed_frames > 0: runs of about that length. 0: the candidate (2^j equal runs, each >= kMinSegmentFrames) with
// the lowest modelled rate at the budget, the runs' Grams cut from the window's when it is the smaller Gram.
std::vector<PlannedSegment> plan_segments(const float* window, uint32_t frames, uint32_t vertices,
                                          double squared_error_budget, uint32_t fixed_frames, int threads);

}  // namespace cobra
