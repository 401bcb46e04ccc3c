// Vertex clusters: a partition of the input vertices, each cluster with a PCA of its own (clustered PCA, as Sattler
// et al. 2005). Body parts that move differently need, under one PCA, the union of their motions' subspaces at every
// vertex; apart, each pays only for its own. Shared by encoder and decoder: the cluster of each vertex (coded in BASE,
// cluster_labels.hpp), the vertices of each, and the connectivity each cluster's coefficients are walked over.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"
#include "coders/connectivity/connectivity.hpp"

namespace cobra {

// At most this many clusters in a stream (each costs a basis per segment; the encoder tries far fewer).
constexpr uint32_t kMaxClusters = 64;
static_assert(kMaxClusters <= kNoPart, "a cluster index is a part of the mesh's walk (traversal_plan.hpp)");

struct ClusterLayout {
  std::vector<uint8_t> label;                   // cluster of each input vertex; empty: one cluster of all vertices
  std::vector<std::vector<uint32_t>> vertices;  // per cluster, its input vertices ascending (position = local index)
  std::vector<TraversalPlan> plans;             // per cluster, the traversal over its own local indices

  uint32_t count() const { return vertices.empty() ? 1 : uint32_t(vertices.size()); }
  bool clustered() const { return !label.empty(); }
};

// The layout of `labels` (each < count, every cluster non-empty: the caller has checked) over `connectivity`: each
// cluster's mesh is the triangles whose corners all lie in it, over its vertices renumbered in ascending order, and
// is walked as the whole mesh is, over the whole mesh's half-edges `mesh` with the other faces taken for holes
// (plan_part_traversal, traversal_plan.hpp): no half-edges are built per cluster. Cost O(V + T) for the clusters'
// connectivities together, plus the walks, which run side by side on up to `threads` threads.
ClusterLayout cluster_layout(const Connectivity& connectivity, const HalfEdgeMesh& mesh, std::vector<uint8_t> labels,
                             uint32_t count, int threads = 1);

// Each cluster's connectivity over its local indices (points: those of the cluster's vertices, in point order), all
// in one pass: cluster_vertices[k] is cluster k's vertices ascending (ClusterLayout::vertices). Cost O(V + T).
std::vector<Connectivity> cluster_connectivities(const Connectivity& connectivity, const std::vector<uint8_t>& labels,
                                                 const std::vector<std::vector<uint32_t>>& cluster_vertices);

}  // namespace cobra
