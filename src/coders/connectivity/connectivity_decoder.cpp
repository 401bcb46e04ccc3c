#include "coders/connectivity/connectivity.hpp"
#include "coders/connectivity/connectivity_common.hpp"
#include "coders/connectivity/draco_mesh.hpp"
#include "coders/connectivity/vertex_map.hpp"

namespace cobra {

Connectivity decode_connectivity(ByteReader& in, uint32_t vertices, uint64_t triangles) {
  Connectivity c;
  c.vertices = vertices;
  auto degenerate_triangles = [&](uint64_t proper) {
    std::vector<int32_t> deltas = decode_residuals(in, 3 * (triangles - proper));
    if (deltas.size() % 3) in.fail("degenerate triangle index count is not a multiple of 3");
    return triangles_from_deltas(deltas, vertices, in);
  };
  std::vector<Triangle> degenerate;
  const uint8_t method = in.get_u8();
  if (method == uint8_t(ConnectivityMethod::kEdgebreaker)) {
    ByteReader blob = in.get_blob("edgebreaker");
    std::vector<uint8_t> draco(std::begin(kDracoMeshPrefix), std::end(kDracoMeshPrefix));
    draco.insert(draco.end(), blob.cursor(), blob.cursor() + blob.remaining());
    DracoDecoded mesh = draco_decode_triangles(draco.data(), draco.size());
    if (!mesh.ok || !mesh.identity.empty()) in.fail("Draco could not decode the connectivity");
    if (mesh.triangles.size() > triangles) in.fail("connectivity holds more triangles than the header declares");
    // Draco splits non-manifold vertices: at most three points per triangle.
    if (mesh.points > 3 * uint64_t(mesh.triangles.size()))
      in.fail("edgebreaker mesh has more than three points per triangle");
    c.point_triangles = std::move(mesh.triangles);
    degenerate = degenerate_triangles(c.point_triangles.size());
    c.point_vertex = decode_vertex_map(in, mesh.points, c.point_triangles, vertices);
  } else if (method == uint8_t(ConnectivityMethod::kIndexed)) {
    std::vector<int32_t> deltas = decode_residuals(in, 3 * triangles);
    if (deltas.size() % 3) in.fail("triangle index count is not a multiple of 3");
    c.point_triangles = triangles_from_deltas(deltas, vertices, in);
    for (const Triangle& t : c.point_triangles)
      if (is_degenerate(t)) in.fail("indexed connectivity holds a degenerate triangle");
    c.point_vertex.resize(vertices);
    for (uint32_t v = 0; v < vertices; ++v) c.point_vertex[v] = v;
    degenerate = degenerate_triangles(c.point_triangles.size());
  } else {
    in.fail("unknown connectivity method " + std::to_string(method));
  }
  if (c.point_triangles.size() + degenerate.size() != triangles)
    in.fail("connectivity holds " + std::to_string(c.point_triangles.size() + degenerate.size()) +
            " triangles, the header declares " + std::to_string(triangles));
  finish_connectivity(c, degenerate);
  return c;
}

}  // namespace cobra
