#include "coders/connectivity/draco_mesh.hpp"

#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/mesh/mesh.h>

namespace cobra {

std::vector<uint8_t> draco_encode_triangles(uint32_t points, const std::vector<Triangle>& triangles,
                                            bool with_identity_attribute) {
  draco::Mesh mesh;
  mesh.set_num_points(points);
  mesh.SetNumFaces(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    mesh.SetFace(draco::FaceIndex(uint32_t(t)), {draco::PointIndex(triangles[t][0]), draco::PointIndex(triangles[t][1]),
                                                 draco::PointIndex(triangles[t][2])});
  if (with_identity_attribute) {
    draco::GeometryAttribute attribute;
    attribute.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32, false, 4, 0);
    int id = mesh.AddAttribute(attribute, true, points);
    draco::PointAttribute* pa = mesh.attribute(id);
    for (uint32_t p = 0; p < points; ++p) pa->SetAttributeValue(draco::AttributeValueIndex(p), &p);
  }
  draco::ExpertEncoder encoder(mesh);
  encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
  // Without this Draco 1.5.5 refuses or mangles attribute-free meshes; the submethod setter is ignored, so the
  // valence coder is chosen through its option directly (small meshes would otherwise fall back to standard).
  encoder.options().SetGlobalBool("split_mesh_on_seams", true);
  encoder.options().SetGlobalInt("edgebreaker_method", draco::MESH_EDGEBREAKER_VALENCE_ENCODING);
  encoder.SetSpeedOptions(0, 0);
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeToBuffer(&buffer).ok()) return {};
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

DracoDecoded draco_decode_triangles(const uint8_t* data, size_t size) {
  DracoDecoded result;
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size, draco::kDracoMeshBitstreamVersion);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return result;
  std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (!mesh) return result;
  result.points = mesh->num_points();
  result.triangles.resize(mesh->num_faces());
  for (uint32_t f = 0; f < mesh->num_faces(); ++f) {
    const auto& face = mesh->face(draco::FaceIndex(f));
    result.triangles[f] = {face[0].value(), face[1].value(), face[2].value()};
    for (uint32_t p : result.triangles[f])
      if (p >= result.points) return result;
  }
  if (mesh->num_attributes() > 0) {
    const draco::PointAttribute* pa = mesh->attribute(0);
    if (pa->data_type() != draco::DT_UINT32 || pa->num_components() != 1) return result;
    result.identity.resize(result.points);
    for (uint32_t p = 0; p < result.points; ++p) pa->GetMappedValue(draco::PointIndex(p), &result.identity[p]);
  }
  result.ok = true;
  return result;
}

}  // namespace cobra
