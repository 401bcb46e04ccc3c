// The traversal plan again with every twin group (coefficient_twins.hpp: the copies of a vertex along UV and normal
// seams) welded into one vertex: the same order, but each step predicts from the triangles on both sides of a seam.
// The mesh as Draco gives it is cut along every seam, so a seam vertex sees half its neighbours and each island's
// first vertex (cesiumman has 311 islands) is predicted from the previous island's; welded, it completes the
// parallelograms across the seam whenever the other side is coded. Decoder and encoder build it from the plan and the
// twin map, which the coefficient section sends first.
//
// Per step s (vertex v, group g): a copy keeps its step (it is not predicted, its values are its group's). Else the
// parallelograms a + b - c of every welded triangle (g, a, b) with a and b coded and every other welded triangle
// (a, b, c) with c coded; else the mean of g's coded welded neighbours; else the plan's own prediction. "Coded" means
// the group's first step is before s, and a group stands for its first step's vertex in the references.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

// twin_of: per input vertex its source, or kNoTwin (sources are no twins). Cost O(T) time and memory; at most
// kMaxSeamTriangles triangles around a vertex are looked at, so no mesh makes it slower than that.
TraversalPlan plan_across_seams(const TraversalPlan& plan, const std::vector<uint32_t>& twin_of);

}  // namespace cobra
