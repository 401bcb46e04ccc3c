#include "coders/clusters/cluster_layout.hpp"

#include "common/parallel.hpp"

namespace cobra {

std::vector<Connectivity> cluster_connectivities(const Connectivity& c, const std::vector<uint8_t>& labels,
                                                 const std::vector<std::vector<uint32_t>>& cluster_vertices) {
  std::vector<Connectivity> subs(cluster_vertices.size());
  std::vector<uint32_t> local(c.vertices);  // each vertex's index in its cluster
  for (size_t k = 0; k < cluster_vertices.size(); ++k) {
    subs[k].vertices = uint32_t(cluster_vertices[k].size());
    for (uint32_t i = 0; i < cluster_vertices[k].size(); ++i) local[cluster_vertices[k][i]] = i;
  }
  std::vector<uint32_t> local_point(c.point_vertex.size());
  for (size_t p = 0; p < c.point_vertex.size(); ++p) {
    Connectivity& sub = subs[labels[c.point_vertex[p]]];
    local_point[p] = uint32_t(sub.point_vertex.size());
    sub.point_vertex.push_back(local[c.point_vertex[p]]);
  }
  // A triangle belongs to the cluster of its corners when they share one (label_of: a corner's cluster).
  auto add_inside = [&](const std::vector<Triangle>& triangles, const std::vector<uint32_t>& map, auto label_of,
                        std::vector<Triangle> Connectivity::*list) {
    for (const Triangle& t : triangles) {
      const uint8_t k = label_of(t[0]);
      if (label_of(t[1]) != k || label_of(t[2]) != k) continue;
      (subs[k].*list).push_back({map[t[0]], map[t[1]], map[t[2]]});
    }
  };
  add_inside(c.point_triangles, local_point, [&](uint32_t p) { return labels[c.point_vertex[p]]; },
             &Connectivity::point_triangles);
  add_inside(c.triangles, local, [&](uint32_t v) { return labels[v]; }, &Connectivity::triangles);
  for (uint32_t v : c.unreferenced) subs[labels[v]].unreferenced.push_back(local[v]);
  return subs;
}

ClusterLayout cluster_layout(const Connectivity& c, const HalfEdgeMesh& mesh, std::vector<uint8_t> labels,
                             uint32_t count, int threads) {
  ClusterLayout layout;
  layout.vertices.resize(count);
  for (uint32_t v = 0; v < labels.size(); ++v) layout.vertices[labels[v]].push_back(v);
  std::vector<uint8_t> point_cluster(c.point_vertex.size());
  for (size_t p = 0; p < point_cluster.size(); ++p) point_cluster[p] = labels[c.point_vertex[p]];
  const MeshParts parts = mesh_parts(mesh, point_cluster, count);
  const std::vector<Connectivity> meshes = cluster_connectivities(c, labels, layout.vertices);
  layout.plans.resize(count);
  parallel_for(count, threads, [&](int64_t k) {
    layout.plans[size_t(k)] = plan_part_traversal(meshes[size_t(k)], mesh, parts, uint8_t(k));
  });
  layout.label = std::move(labels);
  return layout;
}

}  // namespace cobra
