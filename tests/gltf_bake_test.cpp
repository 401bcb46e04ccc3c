// Baking glTF as the specification evaluates it, on small files the tests write, each against positions computed
// here by hand: skins, morph targets, cubic splines, STEP, sparse and quantised accessors, Draco, rigid parts on bones.
#include <gtest/gtest.h>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <cmath>

#include "cobra/cobra.hpp"
#include "gltf_builder.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

using test::GltfBuilder;
using json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

void expect_near(const float* p, double x, double y, double z, const std::string& what, double tolerance = 1e-6) {
  EXPECT_NEAR(p[0], x, tolerance) << what << " x";
  EXPECT_NEAR(p[1], y, tolerance) << what << " y";
  EXPECT_NEAR(p[2], z, tolerance) << what << " z";
}

Animation bake(GltfBuilder& b, const TempDir& dir, double rate, const std::vector<std::string>& animations = {}) {
  b.write(dir / "test.gltf");
  GltfReadOptions o;
  o.frame_rate = rate;
  o.animations = animations;
  return read_gltf(dir / "test.gltf", o);
}

// A quad of four vertices: v0 (0,0,0) on joint 0, v1 (0,2,0) on joint 1, v2 (1,1,0) half on each, v3 (1,0,0) on
// joint 0. Joint 1 sits at (0,1,0) under joint 0 and turns a quarter about z over [0, 1]; joint 0 moves to x = 2.
TEST(GltfBake, TwoJointSkinWithKnownMatrices) {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 0, 2, 0, 1, 1, 0, 1, 0, 0}, "VEC3", true);
  const int joints = b.integers<uint8_t>({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}, 5121, "VEC4");
  const int weights = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int indices = b.integers<uint16_t>({0, 3, 2, 0, 2, 1}, 5123, "SCALAR");
  const int mesh = b.mesh(json::array({{{"attributes", {{"POSITION", positions}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
                                        {"indices", indices}}}));
  const int j0 = b.node({{"name", "hip"}, {"children", {1}}});
  const int j1 = b.node({{"name", "arm"}, {"translation", {0, 1, 0}}}, false);
  ASSERT_EQ(j1, 1);
  // Bind pose: joint 0 at the origin, joint 1 at (0,1,0).
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                           "MAT4");
  b.doc["skins"] = json::array({{{"joints", {j0, j1}}, {"inverseBindMatrices", ibm}}});
  // The skinned mesh node's own transform must be ignored.
  b.node({{"name", "body"}, {"mesh", mesh}, {"skin", 0}, {"translation", {5, 5, 5}}, {"scale", {3, 3, 3}}});
  const double s = std::sin(kPi / 4);
  b.animation("wave", {{j1, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, float(s), float(s)}},
                       {j0, "translation", {0, 1}, {0, 0, 0, 2, 0, 0}}});
  TempDir dir;
  const Animation a = bake(b, dir, 4);
  ASSERT_EQ(a.frames, 5u);
  ASSERT_EQ(a.vertices, 4u);
  ASSERT_EQ(a.clips.size(), 1u);
  EXPECT_EQ(a.clips[0].name, "wave");
  EXPECT_EQ(a.clips[0].frame_rate, 4.0f);
  for (uint32_t f = 0; f < 5; ++f) {
    const double t = f / 4.0, theta = kPi / 2 * t, x = 2 * t;  // slerp about one axis: the angle moves linearly
    const std::string at = "frame " + std::to_string(f);
    expect_near(a.vertex(f, 0), x, 0, 0, at + " v0");
    expect_near(a.vertex(f, 1), x - std::sin(theta), 1 + std::cos(theta), 0, at + " v1");
    expect_near(a.vertex(f, 2), x + 0.5 * (1 + std::cos(theta)), 0.5 * (1 + 1 + std::sin(theta)), 0, at + " v2");
    expect_near(a.vertex(f, 3), x + 1, 0, 0, at + " v3");
  }
}

TEST(GltfBake, MorphTargetWithDefaultAndAnimatedWeights) {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int delta = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 2}, "VEC3", true);
  const int mesh = b.mesh(json::array({{{"attributes", {{"POSITION", positions}}}, {"targets", {{{"POSITION", delta}}}}}}),
                          {{"weights", {0.25}}});
  const int node = b.node({{"mesh", mesh}});
  const int other = b.node({{"name", "elsewhere"}});
  b.animation("open", {{node, "weights", {0, 1}, {0, 1}}});
  b.animation("still", {{other, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}}});
  TempDir dir;
  const Animation a = bake(b, dir, 2);
  ASSERT_EQ(a.clips.size(), 2u);
  ASSERT_EQ(a.frames, 6u);
  for (uint32_t f = 0; f < 3; ++f) expect_near(a.vertex(f, 2), 0, 1, 2 * (f / 2.0), "animated weight, frame " + std::to_string(f));
  for (uint32_t f = 3; f < 6; ++f) expect_near(a.vertex(f, 2), 0, 1, 2 * 0.25, "default weight, frame " + std::to_string(f));
  // Picking one animation by name.
  const Animation still = bake(b, dir, 2, {"still"});
  EXPECT_EQ(still.frames, 3u);
  EXPECT_EQ(still.clips[0].name, "still");
}

TEST(GltfBake, CubicSplineAndStepSamplers) {
  GltfBuilder b;
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int mesh = b.mesh(json::array({{{"attributes", {{"POSITION", positions}}}}}));
  const int node = b.node({{"mesh", mesh}});
  // Two keyframes over [0, 2]: values x = 0 and 4, out-tangent of the first 1, in-tangent of the second 3; y STEPs.
  b.animation("spline", {{node, "translation", {0, 2}, {9, 9, 9, 0, 0, 0, 1, 0, 0, 3, 0, 0, 4, 0, 0, 9, 9, 9}, "CUBICSPLINE"}});
  b.animation("step", {{node, "translation", {0, 1, 2}, {0, 0, 0, 0, 5, 0, 0, 7, 0}, "STEP"}});
  TempDir dir;
  const Animation a = bake(b, dir, 2);
  ASSERT_EQ(a.clips.size(), 2u);
  ASSERT_EQ(a.clips[0].frames, 5u);
  for (uint32_t f = 0; f < 5; ++f) {
    const double u = f / 4.0, dt = 2, u2 = u * u, u3 = u2 * u;
    const double x = (u3 - 2 * u2 + u) * dt * 1 + (-2 * u3 + 3 * u2) * 4 + (u3 - u2) * dt * 3;
    expect_near(a.vertex(f, 0), x, 0, 0, "spline frame " + std::to_string(f));
  }
  const double step_y[] = {0, 0, 5, 5, 7};
  for (uint32_t f = 0; f < 5; ++f) expect_near(a.vertex(a.clips[1].first_frame + f, 0), 0, step_y[f], 0, "step " + std::to_string(f));
}

TEST(GltfBake, SparseAccessors) {
  GltfBuilder b;
  std::vector<float> base = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const int dense = b.floats(base, "VEC3", true);
  // Vertex 2 replaced by (0, 3, 0) through sparse storage.
  const uint16_t index = 2;
  const float value[3] = {0, 3, 0};
  b.doc["accessors"][size_t(dense)]["sparse"] = {{"count", 1},
                                                 {"indices", {{"bufferView", b.view(&index, 2)}, {"componentType", 5123}}},
                                                 {"values", {{"bufferView", b.view(value, 12)}}}};
  // A morph target with no buffer view at all: zeros, with vertex 3 moved by (0, 0, 1).
  const uint8_t target_index = 3;
  const float target_value[3] = {0, 0, 1};
  const int target = b.accessor({{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {0, 0, 1}},
                                 {"sparse", {{"count", 1},
                                             {"indices", {{"bufferView", b.view(&target_index, 1)}, {"componentType", 5121}}},
                                             {"values", {{"bufferView", b.view(target_value, 12)}}}}}});
  const int indices = b.integers<uint32_t>({0, 1, 2, 1, 3, 2}, 5125, "SCALAR");
  const int mesh = b.mesh(json::array({{{"attributes", {{"POSITION", dense}}}, {"indices", indices}, {"targets", {{{"POSITION", target}}}}}}),
                          {{"weights", {0.5}}});
  const int node = b.node({{"mesh", mesh}});
  b.animation("move", {{node, "translation", {0, 1}, {0, 0, 0, 0, 0, 0}}});
  TempDir dir;
  const Animation a = bake(b, dir, 1);
  expect_near(a.vertex(0, 1), 1, 0, 0, "dense vertex");
  expect_near(a.vertex(0, 2), 0, 3, 0, "sparse vertex");
  expect_near(a.vertex(0, 3), 1, 1, 0.5, "sparse morph target");
}

TEST(GltfBake, QuantisedAttributesAndRigidPartsOnBones) {
  GltfBuilder c;
  c.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  c.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  // Positions as normalized shorts, texture coordinates as normalized unsigned shorts, colours as normalized bytes.
  // (A VEC3 of shorts is 6 bytes: rows padded to 8 by a byte stride, as the specification asks.)
  const int p = c.integers<int16_t>({0, 0, 0, 0, 32767, 0, 0, 0, 0, 0, -32767, 0}, 5122, "VEC3", true);
  c.doc["bufferViews"][0]["byteStride"] = 8;
  c.doc["accessors"][size_t(p)]["count"] = 3;
  c.doc["accessors"][size_t(p)]["min"] = {0, 0, -1};
  c.doc["accessors"][size_t(p)]["max"] = {1, 0, 0};
  const int uv = c.integers<uint16_t>({0, 0, 65535, 0, 0, 65535}, 5123, "VEC2", true);
  const int colour = c.integers<uint8_t>({255, 0, 0, 0, 255, 0, 0, 0, 255}, 5121, "VEC3", true);
  const int mesh = c.mesh(json::array({{{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv}, {"COLOR_0", colour}}}}}));
  // The mesh rides on a bone-like node, scaled down (as quantised meshes are): no skin.
  const int bone = c.node({{"name", "bone"}, {"children", {1}}});
  c.node({{"name", "helmet"}, {"mesh", mesh}, {"scale", {0.5, 0.5, 0.5}}, {"translation", {0, 0, 1}}}, false);
  c.animation("nod", {{bone, "translation", {0, 1}, {0, 0, 0, 0, 4, 0}}});
  TempDir dir;
  const Animation a = bake(c, dir, 1);
  ASSERT_EQ(a.vertices, 3u);
  // Vertex 1 = (1, 0, 0) * 0.5 + (0, 0, 1) + the bone's (0, 4t, 0); vertex 2 = (0, 0, -1) * 0.5 + (0, 0, 1).
  expect_near(a.vertex(0, 1), 0.5, 0, 1, "frame 0 v1", 1e-4);
  expect_near(a.vertex(1, 1), 0.5, 4, 1, "frame 1 v1", 1e-4);
  expect_near(a.vertex(1, 2), 0, 4, 0.5, "frame 1 v2", 1e-4);
  ASSERT_EQ(a.attributes.texcoords.size(), 1u);
  EXPECT_FLOAT_EQ(a.attributes.texcoords[0][2], 1.0f);
  EXPECT_FLOAT_EQ(a.attributes.texcoords[0][5], 1.0f);
  ASSERT_EQ(a.attributes.colors.size(), 12u);
  EXPECT_FLOAT_EQ(a.attributes.colors[0], 1.0f);
  EXPECT_FLOAT_EQ(a.attributes.colors[3], 1.0f) << "RGB colours get alpha 1";
  EXPECT_FLOAT_EQ(a.attributes.colors[10], 1.0f);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_EQ(a.parts[0].name, "helmet");
  EXPECT_TRUE(a.parts[0].attributes & MeshPart::kHasColors);
}

TEST(GltfBake, DracoCompressedPrimitivesDecode) {
  // The same two triangles, once as plain accessors and once compressed with Draco (no quantisation: lossless).
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  draco::TriangleSoupMeshBuilder soup;
  soup.Start(2);
  const int position = soup.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int corners[6] = {0, 1, 2, 1, 3, 2};
  for (int f = 0; f < 2; ++f)
    soup.SetAttributeValuesForFace(position, draco::FaceIndex(f), &xyz[3 * size_t(corners[3 * f])],
                                   &xyz[3 * size_t(corners[3 * f + 1])], &xyz[3 * size_t(corners[3 * f + 2])]);
  std::unique_ptr<draco::Mesh> mesh = soup.Finalize();
  ASSERT_TRUE(mesh);
  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  draco::EncoderBuffer buffer;
  ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
  const int id = mesh->attribute(position)->unique_id();

  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  const int view = b.view(buffer.data(), buffer.size());
  const int accessor = b.accessor({{"componentType", 5126}, {"count", mesh->num_points()}, {"type", "VEC3"},
                                   {"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
  const int m = b.mesh(json::array({{{"attributes", {{"POSITION", accessor}}},
                                     {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", view}, {"attributes", {{"POSITION", id}}}}}}}}}));
  const int node = b.node({{"mesh", m}});
  b.animation("lift", {{node, "translation", {0, 1}, {0, 0, 0, 0, 0, 3}}});
  TempDir dir;
  const Animation a = bake(b, dir, 1);
  ASSERT_EQ(a.triangles.size(), 2u);
  // Draco may renumber the points: compare each triangle's corners, in order.
  std::vector<std::array<float, 9>> got, expected;
  for (const Triangle& t : a.triangles) {
    std::array<float, 9> c;
    for (int k = 0; k < 3; ++k) std::copy_n(a.vertex(1, t[size_t(k)]), 3, c.begin() + 3 * k);
    got.push_back(c);
  }
  for (int f = 0; f < 2; ++f) {
    std::array<float, 9> c;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) c[size_t(3 * k + i)] = xyz[3 * size_t(corners[3 * f + k]) + size_t(i)] + (i == 2 ? 3.0f : 0.0f);
    expected.push_back(c);
  }
  auto canonical = [](std::vector<std::array<float, 9>> v) {
    for (auto& c : v) {  // start each triangle at its smallest corner
      int best = 0;
      for (int k = 1; k < 3; ++k)
        if (std::lexicographical_compare(c.begin() + 3 * k, c.begin() + 3 * k + 3, c.begin() + 3 * best, c.begin() + 3 * best + 3)) best = k;
      std::rotate(c.begin(), c.begin() + 3 * best, c.end());
    }
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(canonical(got), canonical(expected));
}

TEST(GltfBake, StripsAndFansAndPartsOfSeveralNodes) {
  GltfBuilder b;
  const int strip = b.floats({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0}, "VEC3", true);
  const int fan = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", true);
  const int uv = b.floats({0, 0, 0, 1, 1, 0, 1, 1}, "VEC2");
  const int m = b.mesh(json::array({{{"attributes", {{"POSITION", strip}, {"TEXCOORD_0", uv}}}, {"mode", 5}, {"material", 0}},
                                    {{"attributes", {{"POSITION", fan}}}, {"mode", 6}}}));
  const int a_node = b.node({{"name", "a"}, {"mesh", m}});
  b.node({{"name", "b"}, {"mesh", m}, {"translation", {5, 0, 0}}});
  b.doc["materials"] = json::array({{{"name", "skin"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0.5, 0.5, 1}}}}}});
  b.animation("spin", {{a_node, "translation", {0, 1}, {0, 0, 0, 0, 1, 0}}});
  TempDir dir;
  const Animation a = bake(b, dir, 1);
  ASSERT_EQ(a.vertices, 16u);
  ASSERT_EQ(a.parts.size(), 4u);
  EXPECT_EQ(a.parts[0].name, "a/0");
  EXPECT_EQ(a.parts[3].name, "b/1");
  EXPECT_EQ(a.parts[2].first_vertex, 8u);
  EXPECT_EQ(a.parts[0].material, 0);
  EXPECT_EQ(a.parts[1].material, -1);
  EXPECT_EQ(a.parts[0].attributes, 1u) << "TEXCOORD_0 only";
  EXPECT_EQ(a.parts[1].attributes, 0u);
  // Strip (0,1,2), (2,1,3) and fan (4,5,6), (4,6,7) per part, as the specification orders them.
  ASSERT_EQ(a.triangles.size(), 8u);
  EXPECT_EQ(a.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(a.triangles[1], (Triangle{1, 3, 2}));
  EXPECT_EQ(a.triangles[2], (Triangle{5, 6, 4}));
  EXPECT_EQ(a.triangles[3], (Triangle{6, 7, 4}));
  expect_near(a.vertex(1, 9), 5, 1, 0, "node b is not animated");
  EXPECT_NE(a.materials.find("\"skin\""), std::string::npos);
  GltfReadOptions only_b;
  only_b.mesh_nodes = {"b"};
  b.write(dir / "test.gltf");
  const Animation just_b = read_gltf(dir / "test.gltf", only_b);
  EXPECT_EQ(just_b.vertices, 8u) << "--mesh-node b";
  EXPECT_EQ(just_b.parts.front().name, "b/0");
  ASSERT_EQ(a.attributes.texcoords.size(), 1u);
  EXPECT_EQ(a.attributes.texcoords[0][2 * 4], 0.0f) << "zeros where a part has no TEXCOORD_0";
}

TEST(GltfBake, WhatCannotBeCodedIsRefusedNamingTheFile) {
  TempDir dir;
  auto refused = [&](GltfBuilder& b, const std::string& expected_words, GltfReadOptions o = GltfReadOptions()) {
    b.write(dir / "bad.gltf");
    try {
      read_gltf(dir / "bad.gltf", o);
      ADD_FAILURE() << "accepted; expected: " << expected_words;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kBadInput) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.gltf"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected_words), std::string::npos) << e.what();
    }
  };
  {
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    b.node({{"mesh", b.mesh(json::array({{{"attributes", {{"POSITION", p}}}}}))}});
    refused(b, "no animation");
  }
  {
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0}, "VEC3", true);
    const int n = b.node({{"mesh", b.mesh(json::array({{{"attributes", {{"POSITION", p}}}, {"mode", 1}}}))}});
    b.animation("a", {{n, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}}});
    refused(b, "points or lines");
    GltfReadOptions o;
    o.mesh_nodes = {"nobody"};
    refused(b, "no mesh node 'nobody'", o);
    o.mesh_nodes.clear();
    o.animations = {"dance"};
    refused(b, "no animation 'dance'", o);
  }
  {
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const int n = b.node({{"mesh", b.mesh(json::array({{{"attributes", {{"POSITION", p}}}, {"indices", 99}}}))}});
    b.animation("a", {{n, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}}});
    refused(b, "indices accessor out of bounds");  // (tinygltf finds this one)
  }
  {
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const int n = b.node({{"mesh", b.mesh(json::array({{{"attributes", {{"POSITION", p}}}}}))}});
    b.animation("a", {{n, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}}});
    b.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    b.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    refused(b, "requires the extension EXT_meshopt_compression");
  }
  std::ofstream(dir / "text.gltf") << "this is not glTF";
  EXPECT_THROW(read_gltf(dir / "text.gltf"), Error);
  EXPECT_FALSE(is_gltf_file(dir / "text.gltf"));
}

}  // namespace
}  // namespace cobra
