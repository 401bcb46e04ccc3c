#include <draco/compression/expert_encode.h>
#include <draco/point_cloud/point_cloud.h>

#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "coders/attributes/attribute_coder.hpp"
#include "coders/connectivity/connectivity_common.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {
namespace {

struct Channel {
  draco::GeometryAttribute::Type type;
  int components;
  const float* values;
  int bits;
};

// A point cloud of `points` points carrying the channels (unique ids 0, 1, ... in order), Draco-coded in order.
std::vector<uint8_t> point_cloud(uint32_t points, const std::vector<Channel>& channels) {
  draco::PointCloud cloud;
  cloud.set_num_points(points);
  for (const Channel& c : channels) {
    draco::GeometryAttribute g;
    g.Init(c.type, nullptr, int8_t(c.components), draco::DT_FLOAT32, false, int64_t(4 * c.components), 0);
    const int id = cloud.AddAttribute(g, true, points);
    draco::PointAttribute* a = cloud.attribute(id);
    for (uint32_t p = 0; p < points; ++p)
      a->SetAttributeValue(draco::AttributeValueIndex(p), c.values + size_t(p) * size_t(c.components));
  }
  draco::ExpertEncoder encoder(cloud);
  encoder.SetEncodingMethod(draco::POINT_CLOUD_SEQUENTIAL_ENCODING);  // keeps the points in order
  for (size_t i = 0; i < channels.size(); ++i) encoder.SetAttributeQuantization(int32_t(i), channels[i].bits);
  encoder.SetSpeedOptions(0, 0);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok()) throw Error(ErrorCode::kInternal, "Draco could not code the vertex attributes: " + status.error_msg_string());
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

int texcoord_bits_of(const std::vector<float>& uv) {
  double range = 0;
  for (int k = 0; k < 2; ++k) {
    float lo = INFINITY, hi = -INFINITY;
    for (size_t i = size_t(k); i < uv.size(); i += 2) lo = std::min(lo, uv[i]), hi = std::max(hi, uv[i]);
    if (hi > lo) range = std::max(range, double(hi) - lo);
  }
  return texcoord_bits(range);
}

void check_size(size_t have, size_t want, const char* what) {
  if (have != want)
    throw Error(ErrorCode::kInvalidArgument, std::string(what) + " hold " + std::to_string(have) + " values, " +
                                                 std::to_string(want) + " expected");
}

}  // namespace

int texcoord_bits(double range) {
  // Step range / (2^q - 1) at most one texel, so the error is at most half of one.
  const double levels = std::max(1.0, range * kTexelsPerUnit);
  return std::clamp(int(std::ceil(std::log2(levels + 1))), 13, 30);
}

void encode_attributes(const VertexAttributes& a, uint32_t vertices, size_t triangles, ByteWriter& out) {
  std::vector<Channel> channels;
  for (const std::vector<float>& uv : a.texcoords) {
    check_size(uv.size(), size_t(vertices) * 2, "texture coordinates");
    channels.push_back({draco::GeometryAttribute::TEX_COORD, 2, uv.data(), texcoord_bits_of(uv)});
  }
  if (!a.colors.empty()) {
    check_size(a.colors.size(), size_t(vertices) * 4, "colours");
    channels.push_back({draco::GeometryAttribute::COLOR, 4, a.colors.data(), kColourBits});
  }
  if (!a.normals.empty()) {
    check_size(a.normals.size(), size_t(vertices) * 3, "normals");
    channels.push_back({draco::GeometryAttribute::NORMAL, 3, a.normals.data(), kNormalBits});
  }
  out.put_varint(a.texcoords.size());
  out.put_u8(uint8_t((a.colors.empty() ? 0 : 1) | (a.normals.empty() ? 0 : 2)));
  out.put_blob(channels.empty() ? std::vector<uint8_t>() : point_cloud(vertices, channels));

  const size_t corners = a.corner_texcoords.size() / 2;
  out.put_varint(corners);
  if (corners) {
    check_size(a.corner_texcoord_indices.size(), 3 * triangles, "corner texture coordinate indices");
    for (uint32_t i : a.corner_texcoord_indices)
      if (i >= corners) throw Error(ErrorCode::kInvalidArgument, "a corner texture coordinate index is out of range");
    out.put_blob(point_cloud(uint32_t(corners),
                             {{draco::GeometryAttribute::TEX_COORD, 2, a.corner_texcoords.data(),
                               texcoord_bits_of(a.corner_texcoords)}}));
    std::vector<Triangle> index_triangles(triangles);
    for (size_t t = 0; t < triangles; ++t)
      for (int k = 0; k < 3; ++k) index_triangles[t][size_t(k)] = a.corner_texcoord_indices[3 * t + size_t(k)];
    encode_residuals(triangle_index_deltas(index_triangles), out);
  }
}

}  // namespace cobra
