// How close rate control gets to the best point of a dense offline sweep of the three knobs: for each animation
// (COBRA_BENCH_ONLY, default chickenCrossing,pdance) and KG target, a grid of N_B (0.5x to 1.6x rate control's
// choice) x coefficient step (0.5x to 2x) x basis step (0.25x to 4x), every point a real encode measured on the
// Gram-matrix error, keeping the smallest stream at KG <= target. Prints rate control's bytes over the sweep's best.
//   build/bench/cobra_rate_control_sweep
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "codec/rate_control.hpp"
#include "codec/segment_encoder.hpp"
#include "coders/connectivity/connectivity.hpp"

using namespace cobra;

int main() {
  if (!std::getenv("COBRA_BENCH_ONLY")) setenv("COBRA_BENCH_ONLY", "chickenCrossing,pdance", 1);
  for (const std::string& name : bench::data_set_names()) {
    const std::string base = (bench::data_directory() / name / name).string();
    Animation a = read_animation(base + ".pc2", base + ".obj");
    ByteWriter unused;
    TraversalPlan plan = plan_traversal(encode_connectivity(a.vertices, a.triangles, unused));
    TrajectoryView view(a.positions.data(), a.frames, a.vertices);
    PcaRequest every_vector;
    every_vector.max_bases = std::min<Eigen::Index>(3 * Eigen::Index(a.frames), a.vertices);
    SegmentEncoder segment({a.positions.data(), 0, a.frames, a.vertices, 0}, view, trajectory_gram(view, 2),
                           every_vector, plan, 2);
    const double spread = centroid_spread(a);
    for (double kg : {0.3, 0.1}) {
      RateGoal goal{RateGoal::Kind::kSquaredError, (kg / 100) * (kg / 100) * spread};
      RateControlStats stats;
      SegmentEncoding chosen = rate_control(segment, goal, RateControlFixed{}, &stats);
      size_t best = SIZE_MAX;
      Knobs best_knobs;
      int points = 0;
      for (double nf = 0.5; nf <= 1.61; nf += 0.1) {
        const uint32_t n = std::max(1u, std::min(segment.max_bases(), uint32_t(std::lround(chosen.knobs.bases * nf))));
        for (double cf = 0.5; cf <= 2.01; cf *= std::pow(2.0, 0.25))
          for (double bf = 0.25; bf <= 4.01; bf *= std::sqrt(2.0)) {
            Knobs k = chosen.knobs;
            k.bases = n;
            k.coefficient_step *= cf;
            k.basis_step *= bf;
            SegmentEncoding e = segment.encode(k, SegmentEncoder::Measure::kModelled);
            ++points;
            if (e.squared_error <= goal.value && e.bytes() < best) best = e.bytes(), best_knobs = k;
          }
      }
      std::printf("%-18s KG<=%.2f  rate control %zu B (N_B %u, %d trials)  sweep best %zu B (N_B %u, %d points)  "
                  "ratio %.4f\n",
                  name.c_str(), kg, chosen.bytes(), chosen.knobs.bases, stats.trials, best, best_knobs.bases, points,
                  double(chosen.bytes()) / double(best));
      std::fflush(stdout);
    }
  }
  return 0;
}
