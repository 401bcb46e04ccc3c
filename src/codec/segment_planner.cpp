#include "codec/segment_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cobra {
namespace {

struct Candidate {
  std::vector<FrameRun> runs;
  std::vector<TrajectoryGram> grams;
  std::vector<RunModel> models;
  std::vector<Eigen::VectorXd> eigenvalues;  // cache, grown on demand
};

// A run covering the whole window takes the window's Gram itself (moved out: make that candidate last).
Candidate make_candidate(std::vector<FrameRun> runs, const float* window, uint32_t frames, uint32_t vertices,
                         std::optional<TrajectoryGram>& window_gram, int threads) {
  Candidate c;
  c.runs = std::move(runs);
  for (const FrameRun& r : c.runs) {
    if (window_gram && r.frames == frames) {
      c.grams.push_back(std::move(*window_gram));
      window_gram.reset();
    } else if (window_gram && window_gram->of_rows) {
      c.grams.push_back({sub_gram(window_gram->lower, frames, r.first_frame, r.frames), true});
    } else {
      TrajectoryView view(window + size_t(r.first_frame) * vertices * 3, r.frames, vertices);
      c.grams.push_back(trajectory_gram(view, threads));
    }
    c.models.push_back({c.grams.back().lower.diagonal().sum(), std::min<Eigen::Index>(3 * Eigen::Index(r.frames), vertices)});
  }
  c.eigenvalues.resize(c.runs.size());
  return c;
}

SegmentationModel model_of(Candidate& c, uint32_t vertices, double budget) {
  RunEigenvalues fetch = [&](size_t run, Eigen::Index count) {
    Eigen::VectorXd& cached = c.eigenvalues[run];
    if (cached.size() == 0 || count > cached.size())
      cached = leading_gram_eigenvalues(c.grams[run].lower, std::max(count, kFirstPartialCount));
    return cached;
  };
  return model_segmentation(c.runs, c.models, fetch, vertices, budget);
}

std::vector<PlannedSegment> planned(Candidate& c, const SegmentationModel* model, double budget) {
  std::vector<PlannedSegment> out;
  for (size_t s = 0; s < c.runs.size(); ++s) {
    double share = double(c.runs[s].frames) / double(c.runs.back().first_frame + c.runs.back().frames);
    if (model && budget > 0) share = model->run_errors[s] / budget;
    out.push_back({c.runs[s], std::move(c.grams[s]), share});
  }
  return out;
}

}  // namespace

uint32_t window_frame_limit(uint32_t vertices) {
  const uint64_t by_memory = kMaxWindowBytes / (12ull * std::max(vertices, 1u));
  return uint32_t(std::clamp<uint64_t>(by_memory, kMinSegmentFrames, kMaxWindowFrames));
}

std::vector<PlannedSegment> plan_segments(const float* window, uint32_t frames, uint32_t vertices,
                                          double budget, uint32_t fixed_frames, int threads) {
  std::optional<TrajectoryGram> window_gram;
  if (3ull * frames <= vertices && (fixed_frames == 0 || fixed_frames < frames))
    window_gram = trajectory_gram(TrajectoryView(window, frames, vertices), threads);

  if (fixed_frames) {
    const uint32_t parts = std::max(1u, uint32_t(std::lround(double(frames) / fixed_frames)));
    Candidate c = make_candidate(split_evenly(frames, parts), window, frames, vertices, window_gram, threads);
    if (parts == 1) return planned(c, nullptr, budget);
    SegmentationModel model = model_of(c, vertices, budget);
    return planned(c, &model, budget);
  }
  std::vector<uint32_t> splits;  // 1, 2, 4, ... while the runs stay long enough
  for (uint32_t parts = 1; parts == 1 || frames / parts >= kMinSegmentFrames; parts *= 2) splits.push_back(parts);
  std::optional<Candidate> best;
  std::optional<SegmentationModel> best_model;
  // Finest split first, one PCA last (it takes the window's Gram); a tie goes to fewer segments.
  for (auto parts = splits.rbegin(); parts != splits.rend(); ++parts) {
    Candidate c = make_candidate(split_evenly(frames, *parts), window, frames, vertices, window_gram, threads);
    SegmentationModel model = model_of(c, vertices, budget);
    if (!best_model || model.bits <= best_model->bits) {
      best = std::move(c);
      best_model = std::move(model);
    }
  }
  return planned(*best, &*best_model, budget);
}

}  // namespace cobra
