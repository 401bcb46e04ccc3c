#include "codec/segment_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/parallel.hpp"

namespace cobra {
namespace {

struct Candidate {
  std::vector<FrameRun> runs;
  std::vector<TrajectoryGram> grams;
  std::vector<RunModel> models;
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
      c.grams.push_back({sub_gram(window_gram->matrix, frames, r.first_frame, r.frames), true, {}, {}});
    } else {
      TrajectoryView view(window + size_t(r.first_frame) * vertices * 3, r.frames, vertices);
      c.grams.push_back(trajectory_gram(view, threads));
    }
    c.models.push_back({c.grams.back().matrix.diagonal().sum(),
                        std::min<Eigen::Index>(3 * Eigen::Index(r.frames), vertices)});
  }
  return c;
}

// first_counts: per run, how many eigenvalues to ask for first (more are fetched as the model needs them).
SegmentationModel model_of(Candidate& c, const std::vector<Eigen::Index>& first_counts, uint32_t vertices,
                           double budget, int threads) {
  RunEigenvalues fetch = [&](size_t run, Eigen::Index count) {
    TrajectoryGram& gram = c.grams[run];  // eigenvalues (and vectors) grown on demand; the PCA reuses them
    if (gram.leading_eigenvalues.size() == 0 || count > gram.leading_eigenvalues.size())
      find_leading_eigenvalues(gram, std::max(count, kFirstPartialCount), threads);
    return gram.leading_eigenvalues;
  };
  // The model first asks every run for its leading eigenvalues: those solves side by side.
  parallel_for(int64_t(c.runs.size()), threads, [&](int64_t run) { fetch(size_t(run), first_counts[size_t(run)]); });
  return model_segmentation(c.runs, c.models, fetch, vertices, budget);
}

// A run keeps more vectors than any shorter run inside it: chickenCrossing's window 60 where its halves keep 25
// and 57, pjump's 126 for 80 and 77, samba's 84 for 65 and 57 (the model's counts at KG 0.3). Asking for 1.75x the
// most its parts kept spares the Lanczos runs that would find too few and be redone from scratch with twice as many,
// at the price of a slightly larger Krylov space when the first ask was enough.
constexpr double kKeptGrowth = 1.75;
std::vector<Eigen::Index> first_counts_from(const std::vector<FrameRun>& runs, const std::vector<FrameRun>& parts,
                                            const std::vector<uint32_t>& parts_kept) {
  std::vector<Eigen::Index> counts(runs.size(), 0);
  for (size_t r = 0; r < runs.size(); ++r)
    for (size_t p = 0; p < parts.size(); ++p)
      if (parts[p].first_frame >= runs[r].first_frame &&
          parts[p].first_frame + parts[p].frames <= runs[r].first_frame + runs[r].frames)
        counts[r] = std::max(counts[r], Eigen::Index(std::ceil(kKeptGrowth * parts_kept[p])));
  return counts;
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

namespace {

// The pieces between a window's cuts, each split into `parts` even runs (a power of two), or into the most of the
// halvings that keep its runs at least kMinSegmentFrames long; the runs are relative to the window.
std::vector<FrameRun> split_pieces(const Window& w, uint32_t parts) {
  std::vector<FrameRun> runs;
  uint32_t begin = 0;
  for (size_t k = 0; k <= w.cuts.size(); ++k) {
    const uint32_t end = k < w.cuts.size() ? w.cuts[k] : w.run.frames;
    uint32_t fit = parts;
    while (fit > 1 && (end - begin) / fit < kMinSegmentFrames) fit /= 2;
    for (FrameRun r : split_evenly(end - begin, fit)) runs.push_back({begin + r.first_frame, r.frames});
    begin = end;
  }
  return runs;
}

}  // namespace

std::vector<Window> plan_windows(uint32_t frames, const std::vector<Clip>& clips, uint32_t limit) {
  // Runs at the clips' boundaries (clips and the gaps between them).
  std::vector<FrameRun> runs;
  uint32_t next = 0;
  for (const Clip& c : clips) {
    if (c.first_frame > next) runs.push_back({next, c.first_frame - next});
    runs.push_back({c.first_frame, c.frames});
    next = c.first_frame + c.frames;
  }
  if (next < frames) runs.push_back({next, frames - next});
  std::vector<Window> windows;
  for (const FrameRun& r : runs) {
    Window* last = windows.empty() ? nullptr : &windows.back();
    if (r.frames > limit) {
      for (FrameRun piece : split_evenly(r.frames, (r.frames + limit - 1) / limit))
        windows.push_back({{r.first_frame + piece.first_frame, piece.frames}, {}});
    } else if (last && last->run.frames + r.frames <= limit) {
      last->cuts.push_back(last->run.frames);
      last->run.frames += r.frames;
    } else {
      windows.push_back({r, {}});
    }
  }
  return windows;
}

std::vector<PlannedSegment> plan_segments(const float* window, const Window& where, uint32_t vertices,
                                          double budget, uint32_t fixed_frames, int threads, ClipSharing sharing,
                                          GramPrecision precision) {
  const uint32_t frames = where.run.frames;
  const bool whole_only = sharing == ClipSharing::kShared || (where.cuts.empty() && fixed_frames >= frames);
  std::optional<TrajectoryGram> window_gram;
  if (3ull * frames <= vertices && !(fixed_frames && whole_only))
    window_gram = trajectory_gram(TrajectoryView(window, frames, vertices), threads, precision);

  if (fixed_frames && sharing != ClipSharing::kShared) {
    std::vector<FrameRun> runs;
    uint32_t begin = 0;
    for (size_t k = 0; k <= where.cuts.size(); ++k) {
      const uint32_t end = k < where.cuts.size() ? where.cuts[k] : frames;
      const uint32_t parts = std::max(1u, uint32_t(std::lround(double(end - begin) / fixed_frames)));
      for (FrameRun r : split_evenly(end - begin, parts)) runs.push_back({begin + r.first_frame, r.frames});
      begin = end;
    }
    Candidate c = make_candidate(std::move(runs), window, frames, vertices, window_gram, threads);
    if (c.runs.size() == 1) return planned(c, nullptr, budget);
    SegmentationModel model = model_of(c, std::vector<Eigen::Index>(c.runs.size(), 0), vertices, budget, threads);
    return planned(c, &model, budget);
  }
  // Candidates from the most segments to one PCA over the window (which takes the window's Gram: last); a tie goes
  // to fewer segments.
  std::vector<std::vector<FrameRun>> candidates;
  if (sharing != ClipSharing::kShared) {
    for (uint32_t parts = 1;; parts *= 2) {
      std::vector<FrameRun> runs = split_pieces(where, parts);
      if (!candidates.empty() && runs.size() == candidates.back().size()) break;  // no piece splits further
      candidates.push_back(std::move(runs));
    }
  }
  if (sharing != ClipSharing::kSeparate && (candidates.empty() || candidates.front().size() > 1))
    candidates.insert(candidates.begin(), {FrameRun{0, frames}});
  std::optional<Candidate> best;
  std::optional<SegmentationModel> best_model;
  std::vector<FrameRun> previous_runs;  // the candidate before (shorter runs) and what its runs kept
  std::vector<uint32_t> previous_kept;
  for (auto runs = candidates.rbegin(); runs != candidates.rend(); ++runs) {
    Candidate c = make_candidate(*runs, window, frames, vertices, window_gram, threads);
    if (sharing == ClipSharing::kShared) return planned(c, nullptr, budget);
    SegmentationModel model =
        model_of(c, first_counts_from(c.runs, previous_runs, previous_kept), vertices, budget, threads);
    previous_runs = c.runs;
    previous_kept = model.run_bases;
    if (!best_model || model.bits <= best_model->bits) {
      best = std::move(c);
      best_model = std::move(model);
    }
  }
  return planned(*best, &*best_model, budget);
}

}  // namespace cobra
