// Where the temporal segments of one window of frames go, and each one's share of the error budget.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/segmentation.hpp"
#include "analysis/trajectory_pca.hpp"
#include "cobra/animation.hpp"

namespace cobra {

constexpr uint32_t kMaxWindowFrames = 1024;            // a window's Gram is (3 * 1024)^2 doubles at most
constexpr uint64_t kMaxWindowBytes = uint64_t(512) << 20;  // and its frames at most this much float32
constexpr uint32_t kMinSegmentFrames = 40;             // shorter runs are not worth their basis

// Frames per window for an animation of this many vertices (every window but the last this long or one shorter).
uint32_t window_frame_limit(uint32_t vertices);

// How clips may share a PCA: each their own, one per window of whole clips, or whichever the rate model prefers.
enum class ClipSharing { kAuto, kShared, kSeparate };

// A window of frames and the clip boundaries inside it (relative to its first frame, ascending, none at 0).
struct Window {
  FrameRun run;
  std::vector<uint32_t> cuts;
};

// Windows tiling [0, frames): whole clips (and the runs between them) packed in order while they fit `limit`
// frames; a run longer than that is cut evenly into windows of its own. No clips: even windows of at most `limit`.
std::vector<Window> plan_windows(uint32_t frames, const std::vector<Clip>& clips, uint32_t limit);

struct PlannedSegment {
  FrameRun run;          // within the window
  TrajectoryGram gram;   // the run's own
  double error_share = 1;  // fraction of the window's squared error budget
};

// Segments never cross a cut unless they share the window's one PCA. fixed_frames > 0: each piece between cuts in
// runs of about that length. 0: the candidate with the lowest modelled rate at the budget, among: each piece in 2^j
// equal runs (each >= kMinSegmentFrames), and (unless kSeparate) one PCA over the whole window; kShared takes that
// one. The runs' Grams are cut from the window's when it is the smaller Gram; `precision` is that Gram's (kSingle
// when only the model reads the Grams: the segments' PCAs then make Grams of their own).
std::vector<PlannedSegment> plan_segments(const float* window, const Window& where, uint32_t vertices,
                                          double squared_error_budget, uint32_t fixed_frames, int threads,
                                          ClipSharing sharing = ClipSharing::kAuto,
                                          GramPrecision precision = GramPrecision::kDouble);

}  // namespace cobra
