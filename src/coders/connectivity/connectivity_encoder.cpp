#include <algorithm>

#include "coders/connectivity/connectivity.hpp"
#include "coders/connectivity/connectivity_common.hpp"
#include "coders/connectivity/draco_mesh.hpp"
#include "coders/connectivity/vertex_map.hpp"

namespace cobra {
namespace {

// Edgebreaker with the point map, or nothing if Draco does not give back exactly these triangles.
bool try_edgebreaker(uint32_t vertices, const std::vector<Triangle>& proper, Connectivity& c,
                     std::vector<uint8_t>& blob) {
  if (proper.empty()) return false;
  std::vector<uint8_t> probe_bytes = draco_encode_triangles(vertices, proper, true);
  blob = draco_encode_triangles(vertices, proper, false);
  if (probe_bytes.empty() || blob.size() < sizeof kDracoMeshPrefix ||
      !std::equal(std::begin(kDracoMeshPrefix), std::end(kDracoMeshPrefix), blob.begin()))
    return false;
  DracoDecoded probe = draco_decode_triangles(probe_bytes.data(), probe_bytes.size());
  DracoDecoded plain = draco_decode_triangles(blob.data(), blob.size());
  // The probe only reveals the renumbering if its traversal is the plain stream's.
  if (!probe.ok || !plain.ok || probe.triangles != plain.triangles || probe.points != plain.points) return false;
  for (uint32_t v : probe.identity)
    if (v >= vertices) return false;
  c.point_triangles = std::move(plain.triangles);
  c.point_vertex = std::move(probe.identity);
  std::vector<Triangle> mapped;
  mapped.reserve(c.point_triangles.size());
  for (const Triangle& t : c.point_triangles)
    mapped.push_back({c.point_vertex[t[0]], c.point_vertex[t[1]], c.point_vertex[t[2]]});
  return canonical_triangles(mapped) == canonical_triangles(proper);
}

}  // namespace

Connectivity encode_connectivity(uint32_t vertices, const std::vector<Triangle>& triangles, ByteWriter& out,
                                 ConnectivityMethod* used) {
  std::vector<Triangle> proper, degenerate;
  for (const Triangle& t : triangles) (is_degenerate(t) ? degenerate : proper).push_back(t);

  Connectivity c;
  c.vertices = vertices;
  std::vector<uint8_t> blob;
  ConnectivityMethod method = ConnectivityMethod::kEdgebreaker;
  if (!try_edgebreaker(vertices, proper, c, blob)) {
    method = ConnectivityMethod::kIndexed;
    c.point_triangles = proper;
    c.point_vertex.resize(vertices);
    for (uint32_t v = 0; v < vertices; ++v) c.point_vertex[v] = v;
  }
  // The point count is the edgebreaker mesh's own, and the vertex map comes last (up to the section's end).
  out.put_u8(uint8_t(method));
  if (method == ConnectivityMethod::kEdgebreaker) {
    out.put_blob(std::vector<uint8_t>(blob.begin() + sizeof kDracoMeshPrefix, blob.end()));
    encode_residuals(triangle_index_deltas(degenerate), out);
    encode_vertex_map(c.point_vertex, c.point_triangles, vertices, out);
  } else {
    encode_residuals(triangle_index_deltas(proper), out);
    encode_residuals(triangle_index_deltas(degenerate), out);
  }
  finish_connectivity(c, degenerate);
  if (used) *used = method;
  return c;
}

}  // namespace cobra
