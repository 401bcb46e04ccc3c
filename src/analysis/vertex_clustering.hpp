// Vertices grouped by where they are and how they move, for clustered PCA (coders/clusters/cluster_layout.hpp):
// k-means (Lloyd) over each vertex's positions at a few frames spread over the segment, from a deterministic start
// (farthest-point seeds), so that the clusters depend on nothing but the segment's frames.
#pragma once
#include <cstdint>
#include <vector>

namespace cobra {

// Labels in [0, count') for `frames` frames of V vertices (frame-major xyz); count' <= count (clusters left empty
// are dropped, the rest renumbered in order of their first vertex). Cost O(V count kSampledFrames iterations).
std::vector<uint8_t> cluster_vertices(const float* frames, uint32_t frame_count, uint32_t vertices, uint32_t count,
                                      uint32_t* clusters_made);

}  // namespace cobra
