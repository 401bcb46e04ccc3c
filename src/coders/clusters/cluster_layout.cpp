#include "coders/clusters/cluster_layout.hpp"

#include "common/parallel.hpp"

namespace cobra {

Connectivity cluster_connectivity(const Connectivity& c, const std::vector<uint8_t>& labels,
                                  const std::vector<uint32_t>& cluster_vertices, uint32_t cluster) {
  constexpr uint32_t kOutside = UINT32_MAX;
  std::vector<uint32_t> local(c.vertices, kOutside);
  for (uint32_t i = 0; i < cluster_vertices.size(); ++i) local[cluster_vertices[i]] = i;
  Connectivity sub;
  sub.vertices = uint32_t(cluster_vertices.size());
  std::vector<uint32_t> local_point(c.point_vertex.size(), kOutside);
  for (size_t p = 0; p < c.point_vertex.size(); ++p)
    if (labels[c.point_vertex[p]] == cluster) {
      local_point[p] = uint32_t(sub.point_vertex.size());
      sub.point_vertex.push_back(local[c.point_vertex[p]]);
    }
  auto inside = [&](const std::vector<uint32_t>& map, const Triangle& t, Triangle& out) {
    for (int k = 0; k < 3; ++k)
      if ((out[size_t(k)] = map[t[size_t(k)]]) == kOutside) return false;
    return true;
  };
  Triangle t;
  for (const Triangle& p : c.point_triangles)
    if (inside(local_point, p, t)) sub.point_triangles.push_back(t);
  for (const Triangle& v : c.triangles)
    if (inside(local, v, t)) sub.triangles.push_back(t);
  for (uint32_t v : c.unreferenced)
    if (labels[v] == cluster) sub.unreferenced.push_back(local[v]);
  return sub;
}

ClusterLayout cluster_layout(const Connectivity& c, const HalfEdgeMesh& mesh, std::vector<uint8_t> labels,
                             uint32_t count, int threads) {
  ClusterLayout layout;
  layout.vertices.resize(count);
  for (uint32_t v = 0; v < labels.size(); ++v) layout.vertices[labels[v]].push_back(v);
  std::vector<uint8_t> point_cluster(c.point_vertex.size());
  for (size_t p = 0; p < point_cluster.size(); ++p) point_cluster[p] = labels[c.point_vertex[p]];
  const std::vector<uint8_t> face_cluster = face_parts(mesh, point_cluster);
  layout.plans.resize(count);
  parallel_for(count, threads, [&](int64_t k) {
    layout.plans[size_t(k)] =
        plan_part_traversal(cluster_connectivity(c, labels, layout.vertices[size_t(k)], uint32_t(k)), mesh,
                            point_cluster, face_cluster, uint8_t(k));
  });
  layout.label = std::move(labels);
  return layout;
}

}  // namespace cobra
