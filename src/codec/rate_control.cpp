#include "codec/rate_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "common/parallel.hpp"

namespace cobra {
namespace {

constexpr int kScaleTrialsPerBases = 4;
constexpr double kBasesFactor = 1.25;  // N_B search moves in steps of 25%, then refines between neighbours
constexpr int kRefineRounds = 2;  // one round costs ~2% of rate on pdance at KG 0.1
// A trial within this fraction under the goal is taken as hitting it (closer would cost more trials than bits).
constexpr double kCloseEnough = 0.985;
constexpr double kFarUnder = 0.9;  // a best trial under this share of the goal wastes bits
// The N_B search starts where truncation alone uses this share of the aimed error, and rarely ends beyond twice that.
constexpr double kStartTruncationShare = 0.3;
constexpr double kBasesHeadroom = 2.0;
// Over the twelve shared animations at KG 0.05, 0.1, 0.3 and 1, the N_B chosen was at most 1.18x the start and the
// highest weighed 1.59x (scripts/target_bytes.py --kg K prints both): vectors the planner found serve from 1.4x the
// start on (the search then goes no higher).
constexpr double kBasesLeastHeadroom = 1.4;
// Rounding by rate adds error at a given step and saves the more bits the more of the stream the coefficients are:
// with it, the coefficient step starts at 1 - kRoundedStepCut x (the coefficients' share of the symbols) of the
// equal-error split (the scale search then meets the target). A fixed 0.7 coded the twelve shared animations
// smallest but made the basis-heavy fox_survey 1.7% larger at KG 0.05 (docs/results/rounding_by_rate.md). With
// the basis refits (basis_refit.hpp) 0.45 coded them smallest of 0.15, 0.3, 0.45 and 0.6 at KG 0.3.
constexpr double kRoundedStepCut = 0.45;
// While N_B is searched for a squared-error goal, a trial whose error lands within this factor of the aim stands for
// its N_B on its own: its bytes are carried to the aim along a rate slope of kRateSlope (bytes fall as about
// error^-0.2..-0.4 on the shared animations). Only the lowest estimate is then searched to the aim, and the next
// while one beats the best measured objective (up to kEstimatesSearched). A trial or two less per N_B
// (docs/results/scaling.md, "Rate control: fewer trials").
constexpr double kEstimateWithin = 1.2;
constexpr double kRateSlope = 0.3;  // -d log bytes / d log error; 0.2 and 0.4 took more trials for no fewer bytes
constexpr int kEstimatesSearched = 3;

class Search {
 public:
  Search(const SegmentEncoder& segment, const RateGoal& goal, const RateControlFixed& fixed, RateControlStats& stats,
         const std::function<void(int)>& on_trial)
      : segment_(segment), goal_(goal), fixed_(fixed), stats_(stats), on_trial_(on_trial) {}

  SegmentEncoding run() {
    if (fixed_.bases) {
      best_at(std::min(fixed_.bases, segment_.max_bases()));
    } else {
      search_bases();
    }
    return verified();
  }

 private:
  struct AtBases {
    std::optional<double> objective;  // of the best feasible trial (none: the goal was not met at these bases)
    double scale = 1;
    bool estimated = false;  // objective and scale carried to the aim from one trial (kEstimateWithin)
  };

  // Whether a step is left to the search (a raw basis has no step).
  bool free_steps() const {
    return fixed_.coefficient_step == 0 || (fixed_.basis_step == 0 && fixed_.basis_method == BasisMethod::kCobra);
  }
  bool error_goal() const { return goal_.kind != RateGoal::Kind::kBytes; }
  double measure(const SegmentEncoding& e) const {
    switch (goal_.kind) {
      case RateGoal::Kind::kSquaredError: return e.squared_error;
      case RateGoal::Kind::kMaxError: return e.max_error;
      case RateGoal::Kind::kBytes: return double(e.bytes());
    }
    return 0;
  }
  bool meets(const SegmentEncoding& e) const { return measure(e) <= goal_.value; }
  // What is minimised among trials that meet the goal: the rate, or for a size goal the error.
  double objective(const SegmentEncoding& e) const { return error_goal() ? double(e.bytes()) : e.squared_error; }

  double aimed_squared_error() const {
    return cobra::aimed_squared_error(goal_, segment_.frames(), segment_.vertices(), segment_.energy());
  }

  Knobs knobs_at(uint32_t n, double scale) const {
    const double aimed = aimed_squared_error();
    const double rest = std::max(aimed - segment_.truncation_error(n), 0.05 * aimed);
    const double coefficient_symbols = double(segment_.vertices()) * n;
    const double basis_symbols = 3.0 * segment_.frames() * (n + 1);
    const bool raw_basis = fixed_.basis_method != BasisMethod::kCobra;  // its error is float rounding only
    const double coefficient_share = raw_basis ? 1.0 : coefficient_symbols / (coefficient_symbols + basis_symbols);
    Knobs k;
    k.bases = n;
    k.basis_method = fixed_.basis_method;
    k.scheme = fixed_.scheme;
    k.rounding = fixed_.rounding;
    k.basis_refits = fixed_.basis_refits;
    k.coefficient_step = fixed_.coefficient_step;
    if (k.coefficient_step == 0) {
      double unit = segment_.modelled_coefficient_error(n, 1.0);
      const double share = k.rounding.lambda > 0 ? 1.0 - kRoundedStepCut * coefficient_share : 1.0;
      k.coefficient_step = std::max(share * scale * std::sqrt(coefficient_share * rest / unit),
                                    segment_.finest_coefficient_step(n));
    }
    k.basis_step = fixed_.basis_step;
    if (raw_basis) {
      k.basis_step = 0;
    } else if (k.basis_step == 0) {
      double unit = segment_.modelled_basis_error(n, 1.0, fixed_.scheme);
      k.basis_step = std::max(scale * std::sqrt((1 - coefficient_share) * rest / unit),
                              segment_.finest_basis_step(n, fixed_.scheme));
    }
    return k;
  }

  SegmentEncoder::Measure trial_measure() const {
    return goal_.kind == RateGoal::Kind::kMaxError ? SegmentEncoder::Measure::kExact : SegmentEncoder::Measure::kModelled;
  }

  // The winner measured exactly, as the decoder will reproduce it. Modelled errors skip only the rounding to float32,
  // so a winner that then misses the goal is a hair away: tighten the free steps by 0.5% until it holds. When no
  // trial met an error goal at all, the closest may be further off: the steps are halved instead. (A vertex cluster
  // of one vertex has only its means' rounding for error, which moves in jumps; left a goal just under its closest
  // trial, it missed the goal by 1%.)
  SegmentEncoding verified() {
    SegmentEncoding* winner = best_ ? &*best_ : &*closest_;
    Knobs k = winner->knobs;
    SegmentEncoding e = segment_.encode(k);
    counted();
    const double factor = best_ ? 0.995 : 0.5;
    for (int t = 0; (best_ || error_goal()) && free_steps() && !meets(e) && t < 8; ++t) {
      const Knobs before = k;
      if (fixed_.coefficient_step == 0)
        k.coefficient_step = std::max(k.coefficient_step * factor, segment_.finest_coefficient_step(k.bases));
      if (fixed_.basis_step == 0 && k.basis_method == BasisMethod::kCobra)
        k.basis_step = std::max(k.basis_step * factor, segment_.finest_basis_step(k.bases, k.scheme));
      if (k.coefficient_step == before.coefficient_step && k.basis_step == before.basis_step) break;
      e = segment_.encode(k);
      counted();
    }
    stats_.met = meets(e);
    return e;
  }

  void counted() {
    ++stats_.trials;
    if (on_trial_) on_trial_(stats_.trials);
  }

  void keep(SegmentEncoding&& e) {
    counted();
    if (meets(e)) {
      if (!best_ || objective(e) < objective(*best_)) best_ = std::move(e);
    } else if (!closest_ || measure(e) < measure(*closest_)) {
      closest_ = std::move(e);
    }
  }

  // The best trial at n bases: secant steps on log(scale) against the measure until it sits just under the goal.
  AtBases best_at(uint32_t n) {
    auto cached = tried_.find(n);
    if (cached != tried_.end()) return cached->second;
    if (ruled_out(n)) return tried_[n];
    std::vector<SegmentEncoding> trials;
    const AtBases result = trials_at(n, nearest_scale(n), trials, may_estimate());
    return recorded(n, result, trials);
  }

  // Whether a trial near the aim may stand for its N_B: while N_B is searched for a squared-error goal.
  bool may_estimate() const {
    return goal_.kind == RateGoal::Kind::kSquaredError && !fixed_.bases && free_steps();
  }

  // The trials at n bases from a starting scale. Touches nothing shared, so several N_B can be tried side by side.
  AtBases trials_at(uint32_t n, double scale, std::vector<SegmentEncoding>& trials, bool estimate) const {
    AtBases result;
    // Secant steps in log-log on the last two trials; once trials lie on both sides of the goal, between the
    // closest of each side instead (regula falsi): measures move with the steps only roughly monotonically on
    // small clips, and a search that keeps to one side may never come back under the goal.
    struct Point {
      double log_scale, log_measure;
    };
    std::optional<Point> previous, under, over;
    const double aim = std::log(goal_.value * (1 + kCloseEnough) / 2);
    // Two more trials when the bracket is found but the closest trial under the goal is still far from it.
    auto more = [&](int t) {
      if (!free_steps()) return t < 1;
      if (t < kScaleTrialsPerBases) return true;
      return t < kScaleTrialsPerBases + 2 && under && over && under->log_measure < std::log(kFarUnder * goal_.value);
    };
    for (int t = 0; more(t); ++t) {
      trials.push_back(segment_.encode(knobs_at(n, scale), trial_measure()));
      const SegmentEncoding& e = trials.back();
      const double m = std::max(measure(e), 1e-300);
      const bool ok = m <= goal_.value;
      if (ok && (!result.objective || objective(e) < *result.objective)) {
        result.objective = objective(e);
        result.scale = scale;
      }
      if (ok && m >= kCloseEnough * goal_.value) break;
      if (estimate && t == 0 && std::fabs(std::log(m) - aim) < std::log(kEstimateWithin)) {
        // Errors grow about linearly with the scale (slope 1 in log-log).
        result.objective = double(e.bytes()) * std::exp(kRateSlope * (std::log(m) - aim));
        result.scale = scale * std::exp(aim - std::log(m));
        result.estimated = true;
        break;
      }
      const Point here{std::log(scale), std::log(m)};
      std::optional<Point>& side = ok ? under : over;
      if (!side || std::fabs(here.log_measure - aim) < std::fabs(side->log_measure - aim)) side = here;
      // Errors grow about linearly with the steps (slope 1 in log-log), sizes fall; learn the slope as we go.
      const Point& from = under && over ? *under : here;
      const std::optional<Point>& to = under && over ? over : previous;
      double slope = error_goal() ? 1.0 : -0.4;
      if (to && std::fabs(from.log_scale - to->log_scale) > 1e-9) {
        const double measured = (from.log_measure - to->log_measure) / (from.log_scale - to->log_scale);
        if (error_goal() ? measured > 0.1 : measured < -0.02) slope = measured;
      }
      double step = std::clamp((aim - from.log_measure) / slope, std::log(0.25), std::log(4.0));
      if (under && over) {
        // Strictly inside the bracket; in the extra trials, its middle (the secant has not been enough).
        const double low = std::min(under->log_scale, over->log_scale);
        const double high = std::max(under->log_scale, over->log_scale);
        const double margin = 0.1 * (high - low);
        const double next = t + 1 >= kScaleTrialsPerBases
                                ? (low + high) / 2
                                : std::clamp(from.log_scale + step, low + margin, high - margin);
        step = next - here.log_scale;
      }
      previous = here;
      scale *= std::exp(step);
    }
    return result;
  }

  // Records n as tried without a trial if no knobs at n bases can meet a squared-error goal: whatever the decoder
  // builds is an affine rank-n approximation of the positions, whose error is at least the PCA's truncation error
  // (Eckart-Young). Trials there were a fifth of chickenCrossing's at KG 0.3. The first N_B is always tried, so
  // that a closest trial exists.
  bool ruled_out(uint32_t n) {
    if (goal_.kind != RateGoal::Kind::kSquaredError || !(best_ || closest_) ||
        segment_.truncation_error(n) <= goal_.value)
      return false;
    ++stats_.bases_out_of_reach;
    tried_[n] = AtBases{};
    return true;
  }

  AtBases recorded(uint32_t n, const AtBases& result, std::vector<SegmentEncoding>& trials) {
    ++stats_.bases_tried;
    stats_.bases_estimated += result.estimated;
    for (SegmentEncoding& e : trials) keep(std::move(e));
    return tried_[n] = result;
  }

  double nearest_scale(uint32_t n) const {
    double scale = 1;
    uint32_t distance = UINT32_MAX;
    for (const auto& [m, r] : tried_)
      if (r.objective && uint32_t(std::abs(int64_t(m) - int64_t(n))) < distance) {
        distance = uint32_t(std::abs(int64_t(m) - int64_t(n)));
        scale = r.scale;
      }
    return scale;
  }

  double value_at(uint32_t n) {
    AtBases r = best_at(n);
    return r.objective ? *r.objective : std::numeric_limits<double>::infinity();
  }

  // Bracket the best N_B by steps of kBasesFactor from a model-based start, then refine between neighbours.
  void search_bases() {
    const uint32_t most = segment_.max_bases();
    uint32_t start = 1;
    const double aimed = aimed_squared_error();
    while (start < most && segment_.truncation_error(start) > kStartTruncationShare * aimed) ++start;
    stats_.start_bases = start;
    auto up = [&](uint32_t n) { return std::min(most, std::max(n + 1, uint32_t(std::lround(n * kBasesFactor)))); };
    auto down = [&](uint32_t n) { return std::max(1u, std::min(n - 1, uint32_t(std::lround(n / kBasesFactor)))); };

    uint32_t best = start;
    double best_value = value_at(start);
    // Walk upwards while the value improves (or while nothing met the goal yet), then downwards.
    for (uint32_t n = up(best); n > best && n <= most; n = up(n)) {
      double v = value_at(n);
      if (v < best_value) {
        best = n, best_value = v;
      } else if (std::isfinite(best_value)) {
        break;
      }
      if (n == most) break;
    }
    if (best == start)
      for (uint32_t n = down(best); n < best && n >= 1; n = down(n)) {
        double v = value_at(n);
        if (!(v < best_value)) break;
        best = n, best_value = v;
        if (n == 1) break;
      }
    // Refine between the best and its evaluated neighbours.
    for (int round = 0; round < kRefineRounds; ++round) {
      uint32_t below = 0, above = most + 1;
      for (const auto& [n, r] : tried_) {
        if (n < best) below = std::max(below, n);
        if (n > best) above = std::min(above, n);
      }
      // The two midpoints are independent: each starts from the scale of a neighbour tried before, never from the
      // other (which is farther), so they run side by side with the same results as one after the other.
      std::vector<uint32_t> midpoints;
      for (uint32_t n : {below ? (below + best) / 2 : 0u, above <= most ? (best + above + 1) / 2 : 0u})
        if (n != 0 && n != best && !tried_.count(n) && !ruled_out(n)) midpoints.push_back(n);
      if (midpoints.empty()) break;
      std::vector<double> starts;
      for (uint32_t n : midpoints) starts.push_back(nearest_scale(n));
      std::vector<std::vector<SegmentEncoding>> trials(midpoints.size());
      std::vector<AtBases> results(midpoints.size());
      parallel_for(int64_t(midpoints.size()), segment_.threads(), [&](int64_t k) {
        results[size_t(k)] = trials_at(midpoints[size_t(k)], starts[size_t(k)], trials[size_t(k)], may_estimate());
      });
      for (size_t k = 0; k < midpoints.size(); ++k) {
        const AtBases r = recorded(midpoints[k], results[k], trials[k]);
        const double v = r.objective ? *r.objective : std::numeric_limits<double>::infinity();
        if (v < best_value) best = midpoints[k], best_value = v;
      }
    }
    // The best estimate searched to the aim, while one is below the best measured objective: neighbouring N_B lie
    // within a few tenths of a percent, about as far as an estimate may be off.
    for (int k = 0; k < kEstimatesSearched; ++k) {
      auto lowest = tried_.end();
      for (auto it = tried_.begin(); it != tried_.end(); ++it)
        if (it->second.estimated && (lowest == tried_.end() || *it->second.objective < *lowest->second.objective))
          lowest = it;
      if (lowest == tried_.end() || (best_ && *lowest->second.objective >= objective(*best_))) break;
      std::vector<SegmentEncoding> trials;
      lowest->second = trials_at(lowest->first, lowest->second.scale, trials, false);
      for (SegmentEncoding& e : trials) keep(std::move(e));
    }
    // Those ruled out lie below the start (the truncation error falls with N_B), which is always tried.
    stats_.highest_bases = tried_.rbegin()->first;
  }

  const SegmentEncoder& segment_;
  const RateGoal& goal_;
  const RateControlFixed& fixed_;
  RateControlStats& stats_;
  const std::function<void(int)>& on_trial_;
  std::map<uint32_t, AtBases> tried_;
  std::optional<SegmentEncoding> best_, closest_;
};

}  // namespace

double aimed_squared_error(const RateGoal& goal, uint32_t frames, uint32_t vertices, double energy) {
  const double samples = 3.0 * frames * vertices;
  switch (goal.kind) {
    case RateGoal::Kind::kSquaredError: return goal.value;
    case RateGoal::Kind::kMaxError: return samples * goal.value * goal.value / 27.0;  // RMS ~ max / 3 per vertex
    case RateGoal::Kind::kBytes:
      // Start near KG 0.3 (a 1e-5 share of the energy); the secant steps then find the size.
      return 1e-5 * energy;
  }
  return goal.value;
}

PcaRequest pca_request(const RateGoal& goal, const RateControlFixed& fixed, uint32_t frames, uint32_t vertices,
                       double energy) {
  PcaRequest r;
  r.max_bases = Eigen::Index(std::min<uint64_t>(3ull * frames, vertices));
  if (fixed.bases) {
    r.max_bases = std::min<Eigen::Index>(r.max_bases, fixed.bases);
    return r;
  }
  r.residual_energy = kStartTruncationShare * aimed_squared_error(goal, frames, vertices, energy);
  r.headroom = kBasesHeadroom;
  r.least_headroom = kBasesLeastHeadroom;
  return r;
}

SegmentEncoding rate_control(const SegmentEncoder& segment, const RateGoal& goal, const RateControlFixed& fixed,
                             RateControlStats* stats, const std::function<void(int)>& on_trial) {
  RateControlStats local;
  Search search(segment, goal, fixed, stats ? *stats : local, on_trial);
  return search.run();
}

}  // namespace cobra
