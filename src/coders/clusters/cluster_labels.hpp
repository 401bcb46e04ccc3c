// A segment's vertex clusters (cluster_layout.hpp) in its BASE section: the cluster of every input vertex, range
// coded over the mesh's traversal.
// A vertex usually lies in the cluster of the vertex it is predicted from, so each costs a decision "same cluster as
// its first reference" (context: whether it has a reference), and a miss the cluster among the others. Both ways
// in one template, so encoder and decoder cannot drift apart.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

// varint count (2..kMaxClusters), then the range-coded labels as a blob. Every cluster must have a vertex.
// (A segment of one cluster has the count 1 and no labels: written by the caller.)
void encode_cluster_labels(const std::vector<uint8_t>& labels, uint32_t count, const TraversalPlan& mesh_plan,
                           ByteWriter& out);
// Refuses a count out of range, an empty cluster, or labels that need bytes past the blob.
std::vector<uint8_t> decode_cluster_labels(ByteReader& in, const TraversalPlan& mesh_plan, uint32_t vertices,
                                           uint32_t* count);

}  // namespace cobra
