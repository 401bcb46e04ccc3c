// Rate control: the lowest-rate knobs (N_B, coefficient step, basis step) that meet a KG or maximum-error target, or
// the best KG that fits a size. PCA runs once; every trial is a real encode of the segment measured on its own
// reconstruction, so the result always meets the target.
//
// For a given N_B the two steps keep the ratio that equalises the rate-distortion slopes of coefficients and basis
// (at high rate each stream's bits fall by 1/2 log2 per halving of its squared error, so the optimal errors are in
// proportion to the symbol counts, V*N_B : 3F*(N_B+1)); one scale then moves both. The scale is found by secant
// steps on the measured error (or size), N_B by a bracketing search on the rate (or KG). For a KG target, N_B the
// truncation error rules out get no trial, and one trial near the target stands for each other; only the best is
// searched to the target. Typical cost: 8-16 trial encodes, each a fraction of the PCA's cost.
#pragma once
#include <cstdint>
#include <functional>

#include "codec/segment_encoder.hpp"

namespace cobra {

struct RateGoal {
  enum class Kind {
    kSquaredError,  // ||A - A^||^2 at most value (a KG target, squared and scaled by the caller)
    kMaxError,      // no vertex further than value from its input position
    kBytes,         // basis + coefficient payloads within value bytes, with the least squared error
  };
  Kind kind = Kind::kSquaredError;
  double value = 0;
};

struct RateControlFixed {  // knobs the caller fixed (0 = free)
  uint32_t bases = 0;
  double coefficient_step = 0;
  double basis_step = 0;
  BasisMethod basis_method = BasisMethod::kCobra;
  BasisScheme scheme;  // how a quantised basis is coded (not searched)
  RoundingModel rounding;  // how coefficients are rounded (not searched)
  uint32_t basis_refits = 0;  // Knobs::basis_refits (not searched)
};

struct RateControlStats {
  int trials = 0;
  int bases_tried = 0;
  int bases_out_of_reach = 0;  // N_B ruled out without a trial: their truncation error alone misses the goal
  int bases_estimated = 0;     // N_B weighed on one trial near the aim, the best then searched to it (kEstimateWithin)
  // Where the N_B search started (from the truncation error) and the highest N_B it weighed: how far above its start
  // it reaches, which sets how many PCA vectors it needs (kBasesLeastHeadroom). 0 when N_B was not searched.
  uint32_t start_bases = 0, highest_bases = 0;
  bool met = false;
};

// The squared error the search aims its first trials at, for a segment of that size and centred energy.
double aimed_squared_error(const RateGoal& goal, uint32_t frames, uint32_t vertices, double energy);

// How many basis vectors the search may need: the PCA of a segment computes no more (partial solves are cheaper).
PcaRequest pca_request(const RateGoal& goal, const RateControlFixed& fixed, uint32_t frames, uint32_t vertices,
                       double energy);

// on_trial (if set) is told the number of trials so far after each one.
SegmentEncoding rate_control(const SegmentEncoder& segment, const RateGoal& goal, const RateControlFixed& fixed,
                             RateControlStats* stats, const std::function<void(int trials)>& on_trial = {});

}  // namespace cobra
