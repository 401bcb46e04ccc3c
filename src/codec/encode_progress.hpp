// The encoder's progress, for EncodeOptions::progress: the statistics pass (5%), then every segment weighted by its
// frames, its PCA a third of it and its rate-control trials the rest (about 20 is typical). Segments report from
// the threads that encode them; the callback is called under a lock, with a share that never decreases.
#pragma once
#include <algorithm>
#include <functional>
#include <map>
#include <mutex>

namespace cobra {

class EncodeProgress {
 public:
  using Callback = std::function<void(double done, const char* stage)>;
  EncodeProgress(const Callback& callback, uint32_t frames) : callback_(callback), frames_(std::max(frames, 1u)) {}

  void scanned(uint32_t frames_done) { report(0.05 * frames_done / frames_, "scanning"); }
  void analysed(uint32_t first_frame, uint32_t frames) { segment(first_frame, frames, kAnalysis, "analysing"); }
  void trial(uint32_t first_frame, uint32_t frames, int trials) {
    segment(first_frame, frames, kAnalysis + (1 - kAnalysis) * std::min(trials / kTypicalTrials, 0.97), "encoding");
  }
  void finished(uint32_t first_frame, uint32_t frames) { segment(first_frame, frames, 1.0, "encoding"); }

 private:
  static constexpr double kAnalysis = 1.0 / 3, kTypicalTrials = 22;

  void segment(uint32_t first_frame, uint32_t frames, double fraction, const char* stage) {
    if (!callback_) return;
    std::lock_guard<std::mutex> hold(lock_);
    double& mine = segments_[first_frame];
    mine = std::max(mine, fraction * frames);
    double done = 0;
    for (const auto& [first, frames_done] : segments_) done += frames_done;
    report_locked(0.05 + 0.95 * done / frames_, stage);
  }
  void report(double done, const char* stage) {
    if (!callback_) return;
    std::lock_guard<std::mutex> hold(lock_);
    report_locked(done, stage);
  }
  void report_locked(double done, const char* stage) {
    reported_ = std::max(reported_, std::min(done, 1.0));
    callback_(reported_, stage);
  }

  const Callback& callback_;
  const double frames_;
  std::mutex lock_;
  std::map<uint32_t, double> segments_;  // first frame -> frames done
  double reported_ = 0;
};

}  // namespace cobra
