#include <draco/compression/decode.h>

#include <cmath>

#include "coders/attributes/attribute_coder.hpp"
#include "coders/connectivity/connectivity_common.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {
namespace {

// Draco sizes its attribute buffers from the point count and attribute descriptors before it decodes anything, so a
// hostile blob could make it allocate without bound: its header and descriptors are checked against what the encoder
// writes first. Draco 1.5.5, point-cloud bitstream 2.3: "DRACO", major, minor, encoder type (0: point cloud), method (0:
// sequential), u16 flags (0: no metadata), i32 points; u8 attribute decoders, each: varint attributes, per attribute
// u8 type, u8 data type (9: float32), u8 components, u8 normalized, varint unique id, then a u8 decoder type each.
void check_point_cloud_layout(ByteReader& in, ByteReader blob, uint32_t points, const std::vector<int>& components) {
  static const uint8_t kHeader[] = {'D', 'R', 'A', 'C', 'O', 2, 3, 0, 0, 0, 0};
  for (uint8_t expected : kHeader)
    if (blob.get_u8() != expected) in.fail("the vertex attributes are not a Draco 2.3 sequential point cloud");
  if (blob.get_u32() != points) in.fail("the vertex attributes hold the wrong number of points");
  const uint8_t decoders = blob.get_u8();
  size_t seen = 0;
  for (uint8_t d = 0; d < decoders; ++d) {
    const uint64_t count = blob.get_count(components.size() - seen, "attributes of a Draco decoder");
    if (count == 0) in.fail("a Draco attribute decoder holds no attribute");
    for (uint64_t i = 0; i < count; ++i, ++seen) {
      blob.get_u8();  // attribute type
      const uint8_t data_type = blob.get_u8(), n = blob.get_u8();
      blob.get_u8();  // normalized
      if (data_type != 9 || n != components[seen] || blob.get_varint() != seen)
        in.fail("a vertex attribute is not what it must be (float32, its size, its id)");
    }
    for (uint64_t i = 0; i < count; ++i) blob.get_u8();  // the attributes' decoder types
  }
  if (seen != components.size()) in.fail("the vertex attributes are fewer than declared");
}

// The Draco point cloud in `blob`: `points` points, attribute unique id i of `components[i]` floats each.
std::vector<std::vector<float>> point_cloud(ByteReader& in, ByteReader blob, uint32_t points,
                                            const std::vector<int>& components) {
  check_point_cloud_layout(in, blob, points, components);
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(blob.cursor()), blob.remaining());
  draco::Decoder decoder;
  std::unique_ptr<draco::PointCloud> cloud;
  try {
    auto decoded = decoder.DecodePointCloudFromBuffer(&buffer);
    if (decoded.ok()) cloud = std::move(decoded).value();
  } catch (const std::exception&) {  // Draco sizes vectors from the stream
  }
  if (!cloud) in.fail("Draco cannot decode the vertex attributes");
  if (cloud->num_points() != points) in.fail("the vertex attributes hold " + std::to_string(cloud->num_points()) + " points");
  std::vector<std::vector<float>> out;
  for (size_t id = 0; id < components.size(); ++id) {
    const draco::PointAttribute* a = cloud->GetAttributeByUniqueId(uint32_t(id));
    if (!a || a->num_components() != components[id]) in.fail("a vertex attribute is missing or of the wrong size");
    std::vector<float> values(size_t(points) * size_t(components[id]));
    for (uint32_t p = 0; p < points; ++p)
      if (!a->ConvertValue<float>(a->mapped_index(draco::PointIndex(p)), int8_t(components[id]),
                                  values.data() + size_t(p) * size_t(components[id])))
        in.fail("a vertex attribute cannot be read");
    for (float x : values)
      if (!std::isfinite(x)) in.fail("a vertex attribute is not finite");
    out.push_back(std::move(values));
  }
  return out;
}

}  // namespace

VertexAttributes decode_attributes(ByteReader& in, uint32_t vertices, size_t triangles) {
  VertexAttributes a;
  const size_t sets = size_t(in.get_count(30, "texture coordinate sets"));
  const uint8_t flags = in.get_u8();
  if (flags > 3) in.fail("unknown vertex attribute flags");
  std::vector<int> components(sets, 2);
  if (flags & 1) components.push_back(4);
  if (flags & 2) components.push_back(3);
  ByteReader blob = in.get_blob("vertex attributes");
  if (!components.empty()) {
    std::vector<std::vector<float>> values = point_cloud(in, blob, vertices, components);
    for (size_t s = 0; s < sets; ++s) a.texcoords.push_back(std::move(values[s]));
    if (flags & 1) a.colors = std::move(values[sets]);
    if (flags & 2) a.normals = std::move(values.back());
  } else if (blob.remaining()) {
    in.fail("vertex attribute data without attributes");
  }
  const uint64_t corners = in.get_count(3 * uint64_t(triangles), "corner texture coordinates");
  if (corners) {
    a.corner_texcoords = std::move(point_cloud(in, in.get_blob("corner texture coordinates"), uint32_t(corners), {2})[0]);
    const std::vector<int32_t> deltas = decode_residuals(in, 3 * uint64_t(triangles));
    if (deltas.size() != 3 * triangles) in.fail("corner texture coordinate indices do not cover every corner");
    for (const Triangle& t : triangles_from_deltas(deltas, uint32_t(corners), in))
      a.corner_texcoord_indices.insert(a.corner_texcoord_indices.end(), t.begin(), t.end());
  }
  in.expect_end();
  return a;
}

}  // namespace cobra
