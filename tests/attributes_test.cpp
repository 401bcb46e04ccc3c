// Static attributes, parts and materials travel through the stream: texture coordinates to half a texel of a 4096²
// texture, colours and normals to their stated quantisation, parts and materials exactly; OBJ texture coordinates
// per vertex or per corner come back in the OBJ output.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "cobra/cobra.hpp"
#include "coders/attributes/attribute_coder.hpp"
#include "io/obj_file.hpp"
#include "procedural_animation.hpp"
#include "test_paths.hpp"

namespace cobra {
namespace {

Animation attributed_sheet() {
  Animation a = procedural::make_sheet_animation({12, 9, 20});
  const uint32_t V = a.vertices;
  std::vector<float> uv0(2 * V), uv1(2 * V), colours(4 * V), normals(3 * V);
  for (uint32_t v = 0; v < V; ++v) {
    uv0[2 * v] = float(v % 12) / 11.0f, uv0[2 * v + 1] = float(v / 12) / 8.0f;       // [0, 1]
    uv1[2 * v] = 4.0f * uv0[2 * v] - 1.5f, uv1[2 * v + 1] = 3.0f * uv0[2 * v + 1];  // tiling, outside [0, 1]
    for (int k = 0; k < 4; ++k) colours[4 * v + size_t(k)] = float((v * (k + 3)) % 17) / 16.0f;
    const double t = 0.37 * v, z = std::cos(t);
    normals[3 * v] = float(std::sin(t) * 0.6), normals[3 * v + 1] = float(std::sin(t) * 0.8), normals[3 * v + 2] = float(z);
  }
  a.attributes.texcoords = {uv0, uv1};
  a.attributes.colors = colours;
  a.attributes.normals = normals;
  a.parts = {{"left", 0, 50, 0, 1u | MeshPart::kHasColors}, {"right", 50, V - 50, -1, MeshPart::kHasNormals}};
  a.materials = R"({"materials":[{"name":"cloth"}]})";
  return a;
}

double largest_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::fabs(double(a[i]) - b[i]));
  return worst;
}

TEST(Attributes, TravelThroughTheStreamAtTheirQuantisation) {
  const Animation a = attributed_sheet();
  EncodeReport r;
  const std::vector<uint8_t> stream = encode(a, EncodeOptions(), &r);
  EXPECT_GT(r.section_bytes.at("attributes"), 0u);
  const Decoder d(stream);
  const VertexAttributes& got = d.attributes();
  ASSERT_EQ(got.texcoords.size(), 2u);
  const double texel = 1.0 / kTexelsPerUnit;
  EXPECT_LE(largest_difference(got.texcoords[0], a.attributes.texcoords[0]), 0.5 * texel);
  EXPECT_LE(largest_difference(got.texcoords[1], a.attributes.texcoords[1]), 0.5 * texel) << "a range of 4";
  EXPECT_LE(largest_difference(got.colors, a.attributes.colors), 0.5 / ((1 << kColourBits) - 1) + 1e-7);
  // Octahedral normals at 10 bits: within a degree.
  for (uint32_t v = 0; v < a.vertices; ++v) {
    double dot = 0;
    for (int k = 0; k < 3; ++k) dot += double(got.normals[3 * v + size_t(k)]) * a.attributes.normals[3 * v + size_t(k)];
    EXPECT_GT(dot, std::cos(1.0 * 3.14159265 / 180)) << "vertex " << v;
  }
  ASSERT_EQ(d.parts().size(), 2u);
  EXPECT_EQ(d.parts()[1].name, "right");
  EXPECT_EQ(d.parts()[1].first_vertex, 50u);
  EXPECT_EQ(d.parts()[0].material, 0);
  EXPECT_EQ(d.parts()[1].material, -1);
  EXPECT_EQ(d.parts()[0].attributes, 1u | MeshPart::kHasColors);
  EXPECT_EQ(d.materials(), a.materials);
  const Animation all = d.decode_all();
  EXPECT_EQ(all.attributes.texcoords, got.texcoords);
  EXPECT_EQ(all.parts.size(), 2u);
  StreamingDecoder s(stream_in_memory(stream.data(), stream.size()));
  EXPECT_EQ(s.attributes().normals, got.normals);
  EXPECT_EQ(s.materials(), a.materials);
}

TEST(Attributes, TexcoordBitsKeepHalfATexel) {
  EXPECT_EQ(texcoord_bits(1.0), 13);
  EXPECT_EQ(texcoord_bits(0.0), 13);
  EXPECT_EQ(texcoord_bits(4.0), 15);
  for (double range : {0.5, 1.0, 3.0, 17.0}) {
    const int bits = texcoord_bits(range);
    EXPECT_LE(range / ((1 << bits) - 1), 1.0 / kTexelsPerUnit) << range;  // step at most a texel: error half of one
  }
}

TEST(Attributes, BadOnesAreRefusedByTheEncoder) {
  auto refused = [](Animation a, const char* what) {
    try {
      encode(a, EncodeOptions());
      ADD_FAILURE() << what << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << what << ": " << e.what();
    }
  };
  Animation a = attributed_sheet();
  a.attributes.texcoords[0].pop_back();
  refused(a, "short texture coordinates");
  a = attributed_sheet();
  a.attributes.normals[4] = NAN;
  refused(a, "a NaN normal");
  a = attributed_sheet();
  a.parts[1].first_vertex = 40;
  refused(a, "overlapping parts");
  a = attributed_sheet();
  a.attributes.corner_texcoords = {0, 0};
  a.attributes.corner_texcoord_indices = {0, 0, 0};
  refused(a, "corner indices for one triangle only");
}

// Texture coordinates of each triangle, corner by corner, keyed by the triangle's vertices (rotated to start at the
// smallest): the same for two OBJ files that hold the same textured triangles in any order.
std::map<Triangle, std::vector<float>> textured_triangles(const ObjMesh& m) {
  std::map<Triangle, std::vector<float>> out;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& f = m.triangles[t];
    const int r = int(std::min_element(f.begin(), f.end()) - f.begin());
    Triangle key;
    std::vector<float> uv;
    for (int k = 0; k < 3; ++k) {
      const size_t c = 3 * t + size_t((k + r) % 3);
      key[size_t(k)] = f[size_t((k + r) % 3)];
      uv.push_back(m.texcoords[2 * size_t(m.corner_texcoords[c])]);
      uv.push_back(m.texcoords[2 * size_t(m.corner_texcoords[c]) + 1]);
    }
    out[key] = uv;
  }
  return out;
}

int run(const std::string& command) {
  const int status = std::system((command + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Attributes, ObjTextureCoordinatesComeBackPerVertexAndPerCorner) {
  const Animation sheet = procedural::make_sheet_animation({6, 5, 12});
  for (bool seams : {false, true}) {
    TempDir dir;
    write_animation(dir / "in.pc2", sheet);
    // The mesh with vt: per vertex, or (seams) the left half of each row's triangles with a vt of their own.
    std::string obj;
    for (uint32_t v = 0; v < sheet.vertices; ++v)
      obj += "v " + std::to_string(sheet.vertex(0, v)[0]) + " " + std::to_string(sheet.vertex(0, v)[1]) + " " +
             std::to_string(sheet.vertex(0, v)[2]) + "\n";
    for (uint32_t v = 0; v < sheet.vertices; ++v)
      obj += "vt " + std::to_string(float(v % 6) / 5) + " " + std::to_string(float(v / 6) / 4) + "\n";
    if (seams) obj += "vt 0.5 0.5\n";
    for (size_t t = 0; t < sheet.triangles.size(); ++t) {
      obj += "f";
      for (uint32_t i : sheet.triangles[t])
        obj += " " + std::to_string(i + 1) + "/" + std::to_string(seams && t % 4 == 0 ? sheet.vertices + 1 : i + 1);
      obj += "\n";
    }
    std::ofstream(dir / "in.obj") << obj;
    const std::string enc = std::string(COBRA_ENC_PATH) + " -q ", dec = std::string(COBRA_DEC_PATH) + " -q ";
    ASSERT_EQ(run(enc + dir / "in.pc2 --mesh " + dir / "in.obj -o " + dir / "a.cobra"), 0);
    const Decoder d(read_file_bytes(dir / "a.cobra"));
    EXPECT_EQ(d.attributes().texcoords.size(), seams ? 0u : 1u);
    EXPECT_EQ(d.attributes().corner_texcoord_indices.size(), seams ? 3 * sheet.triangles.size() : 0u);
    ASSERT_EQ(run(dec + dir / "a.cobra -o " + dir / "out.pc2 --mesh " + dir / "out.obj"), 0);
    const ObjMesh in = read_obj(dir / "in.obj"), out = read_obj(dir / "out.obj");
    ASSERT_EQ(out.corner_texcoords.size(), in.corner_texcoords.size()) << (seams ? "seams" : "per vertex");
    const auto expected = textured_triangles(in), got = textured_triangles(out);
    ASSERT_EQ(got.size(), expected.size());
    for (const auto& [triangle, uv] : expected) {
      ASSERT_TRUE(got.count(triangle)) << "a triangle is lost";
      for (size_t k = 0; k < 6; ++k) EXPECT_NEAR(got.at(triangle)[k], uv[k], 0.5 / kTexelsPerUnit + 1e-6);
    }
  }
}

}  // namespace
}  // namespace cobra
