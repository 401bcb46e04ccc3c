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

}  // namespace cobra
