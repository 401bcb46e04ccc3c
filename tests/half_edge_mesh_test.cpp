#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "cobra/io.hpp"
#include "coders/coefficients/half_edge_kernel.hpp"
#include "coders/connectivity/connectivity.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

using Mesh = OpenMeshTriangles;

// What OpenMesh itself builds face by face (add_face refuses what it cannot take): the reference.
Mesh add_faces(const Connectivity& c) {
  Mesh mesh;
  for (size_t p = 0; p < c.point_vertex.size(); ++p) mesh.add_vertex(Mesh::Point(0, 0, 0));
  for (const Triangle& t : c.point_triangles)
    if (!is_degenerate(t))
      mesh.add_face(Mesh::VertexHandle(int(t[0])), Mesh::VertexHandle(int(t[1])), Mesh::VertexHandle(int(t[2])));
  return mesh;
}

Connectivity points_only(uint32_t points, std::vector<Triangle> triangles) {
  Connectivity c;
  c.point_triangles = std::move(triangles);
  for (uint32_t p = 0; p < points; ++p) c.point_vertex.push_back(p);
  c.vertices = points;
  return c;
}

std::vector<uint32_t> face_corners(const Mesh& m, Mesh::FaceHandle f) {
  std::vector<uint32_t> corners;
  for (Mesh::VertexHandle v : m.fv_range(f)) corners.push_back(uint32_t(v.idx()));
  std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
  return corners;
}

// The points a circulation around p reaches, in its order, from its first half-edge.
std::vector<uint32_t> circulation(const Mesh& m, uint32_t p) {
  std::vector<uint32_t> around;
  for (Mesh::HalfedgeHandle h : m.voh_range(Mesh::VertexHandle(int(p)))) {
    around.push_back(uint32_t(m.to_vertex_handle(h).idx()));
    if (around.size() > m.n_halfedges()) break;  // a broken structure would circulate forever
  }
  return around;
}

// Everything the walks rely on: faces are cycles of three, next and previous agree, each point's circulation meets
// every half-edge leaving it exactly once, and a point on a boundary starts at a boundary half-edge.
void expect_consistent(const Mesh& m) {
  std::vector<std::vector<uint32_t>> leaving(m.n_vertices());
  for (Mesh::HalfedgeHandle h : m.halfedges()) {
    ASSERT_TRUE(m.next_halfedge_handle(h).is_valid());
    ASSERT_EQ(m.prev_halfedge_handle(m.next_halfedge_handle(h)), h);
    ASSERT_EQ(m.to_vertex_handle(h), m.from_vertex_handle(m.next_halfedge_handle(h)));
    leaving[size_t(m.from_vertex_handle(h).idx())].push_back(uint32_t(h.idx()));
    if (!m.is_boundary(h)) {
      ASSERT_EQ(m.face_handle(m.next_halfedge_handle(m.next_halfedge_handle(m.next_halfedge_handle(h)))),
                m.face_handle(h));
      ASSERT_EQ(m.next_halfedge_handle(m.next_halfedge_handle(m.next_halfedge_handle(h))), h);
    }
  }
  for (Mesh::VertexHandle v : m.vertices()) {
    std::vector<uint32_t> met;
    for (Mesh::HalfedgeHandle h : m.voh_range(v)) {
      met.push_back(uint32_t(h.idx()));
      ASSERT_LE(met.size(), m.n_halfedges());
    }
    std::vector<uint32_t> expected = leaving[size_t(v.idx())];
    std::sort(met.begin(), met.end());
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(met, expected) << "point " << v.idx();
    const bool on_boundary = std::any_of(expected.begin(), expected.end(),
                                         [&](uint32_t h) { return m.is_boundary(Mesh::HalfedgeHandle(int(h))); });
    if (on_boundary) {
      EXPECT_TRUE(m.is_boundary(m.halfedge_handle(v))) << "point " << v.idx();
    }
  }
}

// The same faces as OpenMesh's own build, and each point circulating the same neighbours in the same order from the
// same first one: so the same walks and the same streams.
void expect_as_openmesh_builds(const Connectivity& c, bool filled_directly) {
  const HalfEdgeMesh built(c);
  EXPECT_EQ(built.filled_directly(), filled_directly);
  const Mesh& m = built.kernel().mesh;
  expect_consistent(m);
  const Mesh reference = add_faces(c);
  ASSERT_EQ(m.n_faces(), reference.n_faces());
  ASSERT_EQ(m.n_edges(), reference.n_edges());
  for (Mesh::FaceHandle f : m.faces()) ASSERT_EQ(face_corners(m, f), face_corners(reference, f));
  for (uint32_t p = 0; p < m.n_vertices(); ++p) {
    ASSERT_EQ(circulation(m, p), circulation(reference, p)) << "point " << p;
  }
}

Connectivity connectivity_of(const Animation& a) {
  ByteWriter out;
  return encode_connectivity(a.vertices, a.triangles, out);
}

TEST(HalfEdgeMesh, BuildsWhatOpenMeshBuildsOnMessyMeshes) {
  std::vector<procedural::SheetOptions> meshes(4);
  meshes[1].components = 4;
  meshes[2].components = 2, meshes[2].bow_tie = true;
  meshes[3].shuffle_vertices = true, meshes[3].degenerate = 3, meshes[3].components = 3, meshes[3].unreferenced = 5;
  for (const procedural::SheetOptions& o : meshes)
    expect_as_openmesh_builds(connectivity_of(procedural::make_sheet_animation(o)), /*filled_directly=*/true);
}

TEST(HalfEdgeMesh, BuildsWhatOpenMeshBuildsOnTheSharedAnimations) {
  namespace fs = std::filesystem;
  int meshes = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(data_directory(), ec)) {
    const fs::path base = entry.path() / entry.path().filename();
    if (!fs::exists(base.string() + ".pc2")) continue;
    SCOPED_TRACE(base.string());
    const Animation a = read_animation(base.string() + ".pc2", base.string() + ".obj");
    expect_as_openmesh_builds(connectivity_of(a), /*filled_directly=*/true);
    ++meshes;
  }
  if (meshes == 0)
    GTEST_SKIP() << "no animations in " << data_directory() << ": set COBRA_DATA to the shared data folder";
}

// Meshes that are not oriented manifolds, given as they are (Draco would have split them): add_face builds them.
TEST(HalfEdgeMesh, AnythingButAnOrientedManifoldIsBuiltByAddFace) {
  const std::vector<Connectivity> meshes = {
      points_only(5, {{0, 1, 2}, {0, 3, 4}}),                                // a bow tie: two fans at point 0
      points_only(5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}),                     // a third face on edge 0-1
      points_only(4, {{0, 1, 2}, {0, 1, 3}, {2, 1, 3}}),                     // faces of opposite orientations
      points_only(7, {{0, 5, 6}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}),  // a closed fan beside another
  };
  for (const Connectivity& c : meshes) expect_as_openmesh_builds(c, /*filled_directly=*/false);
  // A closed fan alone, and two triangles sharing an edge, are filled in.
  expect_as_openmesh_builds(points_only(5, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}), true);
  expect_as_openmesh_builds(points_only(4, {{0, 1, 2}, {2, 1, 3}}), true);
}

}  // namespace
}  // namespace cobra
