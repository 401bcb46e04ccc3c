#include "peer_codecs.hpp"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "coders/connectivity/draco_mesh.hpp"

namespace cobra::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

uint16_t grid_index(float v, float origin, float range, int bits) {
  const double max_index = double((1u << bits) - 1);
  return uint16_t(std::clamp(std::lround((double(v) - origin) / range * max_index), 0l, long(max_index)));
}

}  // namespace

QuantisationCube sequence_cube(const Animation& a) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < a.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], a.positions[i + k]), hi[k] = std::max(hi[k], a.positions[i + k]);
  QuantisationCube c;
  c.range = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30f});
  for (int k = 0; k < 3; ++k) c.origin[k] = lo[k];
  return c;
}

// The animation's triangles over V points with a float position attribute (id 0), optionally each point's index as
// a generic attribute (id 1).
std::unique_ptr<draco::Mesh> draco_mesh(const Animation& a, bool with_index) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(a.vertices);
  for (const Triangle& t : a.triangles)
    mesh->AddFace({draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
  mesh->AddAttribute(position, true, a.vertices);
  if (with_index) {
    draco::GeometryAttribute index;
    index.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32, false, 4, 0);
    draco::PointAttribute* attribute = mesh->attribute(mesh->AddAttribute(index, true, a.vertices));
    for (uint32_t v = 0; v < a.vertices; ++v) attribute->SetAttributeValue(draco::AttributeValueIndex(v), &v);
  }
  return mesh;
}

PeerResult draco_per_frame(const Animation& a, int bits, bool connectivity_once) {
  const QuantisationCube cube = sequence_cube(a);
  std::unique_ptr<draco::Mesh> frame_mesh = draco_mesh(a, false);
  draco::Mesh& mesh = *frame_mesh;
  draco::PointAttribute* attribute = mesh.attribute(0);
  draco::Encoder encoder;
  encoder.SetAttributeExplicitQuantization(draco::GeometryAttribute::POSITION, bits, 3, cube.origin, cube.range);
  encoder.SetSpeedOptions(3, 3);
  encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);

  PeerResult r;
  std::vector<std::vector<char>> frames(a.frames);
  auto start = std::chrono::steady_clock::now();
  for (uint32_t f = 0; f < a.frames; ++f) {
    for (uint32_t v = 0; v < a.vertices; ++v) attribute->SetAttributeValue(draco::AttributeValueIndex(v), a.vertex(f, v));
    draco::EncoderBuffer buffer;
    if (!encoder.EncodeMeshToBuffer(mesh, &buffer).ok()) throw std::runtime_error("Draco failed to encode a frame");
    frames[f].assign(buffer.data(), buffer.data() + buffer.size());
  }
  r.encode_seconds = seconds_since(start);
  size_t total = 0;
  for (const auto& b : frames) total += b.size();
  if (connectivity_once) {
    // Every frame after the first saves what the connectivity alone costs.
    const size_t connectivity = draco_encode_triangles(a.vertices, a.triangles, false).size();
    total -= std::min(total, size_t(a.frames - 1) * connectivity);
  }
  r.bytes = total;

  start = std::chrono::steady_clock::now();
  size_t decoded_points = 0;
  for (const auto& b : frames) {
    draco::DecoderBuffer buffer;
    buffer.Init(b.data(), b.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) throw std::runtime_error("Draco failed to decode its own frame");
    decoded_points += decoded.value()->num_points();
  }
  r.decode_seconds = seconds_since(start);
  if (decoded_points == 0) throw std::runtime_error("Draco decoded nothing");

  // Positions come back renumbered. A probe encode per frame with the same quantisation plus each point's input
  // index as a generic attribute (its bytes are not counted) tells which decoded position belongs to which vertex.
  // Vertices Draco drops (none in the shared data) are given their exact position.
  r.decoded = a.positions;
  std::unique_ptr<draco::Mesh> probe_mesh = draco_mesh(a, true);
  draco::Mesh& probe = *probe_mesh;
  draco::PointAttribute* probe_position = probe.attribute(0);
  for (uint32_t f = 0; f < a.frames; ++f) {
    for (uint32_t v = 0; v < a.vertices; ++v)
      probe_position->SetAttributeValue(draco::AttributeValueIndex(v), a.vertex(f, v));
    draco::EncoderBuffer buffer;
    if (!encoder.EncodeMeshToBuffer(probe, &buffer).ok()) throw std::runtime_error("Draco failed to encode a probe");
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    draco::Decoder decoder;
    auto decoded = std::move(decoder.DecodeMeshFromBuffer(&in)).value();
    const draco::PointAttribute* positions = decoded->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    const draco::PointAttribute* indices = decoded->GetNamedAttribute(draco::GeometryAttribute::GENERIC);
    for (uint32_t p = 0; p < decoded->num_points(); ++p) {
      uint32_t v;
      indices->GetMappedValue(draco::PointIndex(p), &v);
      if (v >= a.vertices) throw std::runtime_error("Draco's probe returned a bad vertex index");
      positions->GetMappedValue(draco::PointIndex(p), &r.decoded[(size_t(f) * a.vertices + v) * 3]);
    }
  }
  return r;
}

PeerResult meshopt_frames(const Animation& a, int bits, bool deltas) {
  const QuantisationCube cube = sequence_cube(a);
  const size_t per_frame = size_t(a.vertices) * 4;
  std::vector<uint16_t> quantised(per_frame * a.frames, 0);
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v)
      for (int k = 0; k < 3; ++k) quantised[f * per_frame + v * 4 + k] = grid_index(a.vertex(f, v)[k], cube.origin[k], cube.range, bits);
  PeerResult r;
  std::vector<std::vector<unsigned char>> frames(a.frames);
  std::vector<uint16_t> input(per_frame);
  auto start = std::chrono::steady_clock::now();
  for (uint32_t f = 0; f < a.frames; ++f) {
    for (size_t i = 0; i < per_frame; ++i)
      input[i] = deltas && f > 0 ? uint16_t(quantised[f * per_frame + i] - quantised[(f - 1) * per_frame + i])
                                 : quantised[f * per_frame + i];
    frames[f].resize(meshopt_encodeVertexBufferBound(a.vertices, 8));
    frames[f].resize(meshopt_encodeVertexBuffer(frames[f].data(), frames[f].size(), input.data(), a.vertices, 8));
    r.bytes += frames[f].size();
  }
  r.encode_seconds = seconds_since(start);
  std::vector<uint16_t> decoded(per_frame * a.frames);
  start = std::chrono::steady_clock::now();
  for (uint32_t f = 0; f < a.frames; ++f) {
    uint16_t* out = decoded.data() + f * per_frame;
    if (meshopt_decodeVertexBuffer(out, a.vertices, 8, frames[f].data(), frames[f].size()) != 0)
      throw std::runtime_error("meshoptimizer failed to decode its own frame");
    if (deltas && f > 0)
      for (size_t i = 0; i < per_frame; ++i) out[i] = uint16_t(out[i] + (out - per_frame)[i]);
  }
  r.decode_seconds = seconds_since(start);
  const double delta = cube.range / double((1u << bits) - 1);
  r.decoded.resize(a.positions.size());
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v)
      for (int k = 0; k < 3; ++k)
        r.decoded[(size_t(f) * a.vertices + v) * 3 + k] = float(cube.origin[k] + decoded[f * per_frame + v * 4 + k] * delta);
  return r;
}

}  // namespace cobra::bench
