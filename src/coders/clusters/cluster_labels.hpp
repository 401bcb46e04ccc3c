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

// The labels of `count` clusters (the caller writes the count, BASE's C) as a blob (varint length, range-coded
// bytes). Every cluster must have a vertex.
void encode_cluster_labels(const std::vector<uint8_t>& labels, uint32_t count, const TraversalPlan& mesh_plan,
                           ByteWriter& out);
// From the blob's bytes; refuses fewer than 2 or more than `vertices` clusters, an empty cluster, or labels that need
// bytes past the blob.
std::vector<uint8_t> decode_cluster_labels(const ByteReader& blob, uint32_t count, const TraversalPlan& mesh_plan,
                                           uint32_t vertices);

}  // namespace cobra
