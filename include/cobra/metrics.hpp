// Error measures between an original and a decoded animation of the same shape.
#pragma once
#include "cobra/export.hpp"
#include "cobra/animation.hpp"

namespace cobra {

// KG error (Karni & Gotsman 2004): 100 * ||A - B|| / ||A - E(A)||, E(A) = per-frame centroid. Cost O(F*V).
COBRA_EXPORT double kg_error(const Animation& original, const Animation& decoded);
// ||A - E(A)||^2: squared distances of all positions to their frame's centroid (the KG denominator squared).
COBRA_EXPORT double centroid_spread(const Animation& animation);
// Largest Euclidean distance between a vertex and its decoded position, over all frames.
COBRA_EXPORT double max_vertex_error(const Animation& original, const Animation& decoded);
// Length of the diagonal of the bounding box of all positions in all frames.
COBRA_EXPORT double bounding_box_diagonal(const Animation& animation);

// STED (Vasa & Skala, IEEE TVCG 17(2), 2011), as specified in docs/METRICS.md: positions are divided by the largest
// distance between two vertices of the original's frame 0;
//   spatial:  per frame and vertex, the standard deviation of the relative length changes (|e'| - |e|) / |e| of the
//             edges around the vertex, averaged over vertices and frames;
//   temporal: per vertex and frame step, the temporal edge length l = sqrt(|p(f+1) - p(f)|^2 + dt^2); the change
//             l' - l relative to the mean of l over a window of `window` steps either side; the standard deviation of
//             that over the window, averaged over vertices and steps;
//   combined: sqrt(spatial^2 + c^2 temporal^2).
// Cost O(F * (T + V * window) + V^2) (the V^2 finds the largest distance in frame 0).
struct StedParameters {
  int window = 5;
  double dt = 0.0003;
  double c = 0.3048 * 0.0003;
  double normalisation = 0;  // D if already known (sted_normalisation), else 0 to compute it
};
// D: the largest distance between two vertices of frame 0, O(V^2).
COBRA_EXPORT double sted_normalisation(const Animation& original);
struct Sted {
  double spatial = 0, temporal = 0, combined = 0;
};
COBRA_EXPORT Sted sted(const Animation& original, const Animation& decoded, const StedParameters& parameters = {});
// Root mean square vertex distance over all vertices and frames.
COBRA_EXPORT double rms_vertex_error(const Animation& original, const Animation& decoded);

}  // namespace cobra
