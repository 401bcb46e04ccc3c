// The traversal plan again over the mesh with every twin group (coefficient_twins.hpp: the copies of a vertex along
// UV and normal seams) welded into one vertex. The mesh as Draco gives it is cut along every seam (cesiumman falls into
// 311 islands), so a seam vertex sees half its neighbours and each island starts from the previous island's seed;
// welded, the walk crosses the seams and a seam vertex completes the parallelograms of both sides. Decoder and
// encoder build it from the plan and the twin map, which the coefficient section sends first.
//
// Order: most constrained group first over the welded triangles, as traversal_plan.cpp walks the points, each group's
// vertices one after another. Per step s (vertex v, group g): a copy (not g's first step) is not predicted. Else the
// parallelograms a + b - c of every welded triangle (g, a, b) with a and b coded and every other welded triangle
// (a, b, c) with c coded; else the mean of g's coded welded neighbours; else (a seed) the previous seed, or (a vertex
// of no triangle, a copy) the vertex before. "Coded" means the group's first step is before s, and a group stands for its
// first step's vertex in the references.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

// twin_of: per input vertex its source, or kNoTwin (sources are no twins). Cost O(T log T) time, O(T) memory: at
// most 32 triangles around a vertex are looked at, so no mesh makes it slower than that.
TraversalPlan plan_across_seams(const TraversalPlan& plan, const std::vector<uint32_t>& twin_of);

}  // namespace cobra
