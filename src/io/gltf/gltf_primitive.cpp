#include "io/gltf/gltf_primitive.hpp"

#include <draco/compression/decode.h>

#include <cmath>
#include <map>

#include "cobra/error.hpp"
#include "io/gltf/gltf_accessor.hpp"

namespace cobra::gltf {
namespace {

[[noreturn]] void bad(const Document& d, const std::string& what, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, d.path + ": " + what + ": " + problem);
}

// The attribute data of a primitive, whatever holds it: accessors, or a Draco-decoded mesh.
class AttributeSource {
 public:
  virtual ~AttributeSource() = default;
  virtual bool has(const std::string& name) const = 0;
  // Values of attribute `name`, `components` per vertex (COLOR_0 may have 3 or 4: see components_of).
  virtual std::vector<double> values(const std::string& name, int components) const = 0;
  virtual int components_of(const std::string& name) const = 0;
  virtual uint32_t vertices() const = 0;
};

class AccessorSource final : public AttributeSource {
 public:
  AccessorSource(const Document& d, const tinygltf::Primitive& p, const std::string& what) : d_(d), p_(p), what_(what) {
    auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) bad(d, what, "has no POSITION");
    vertices_ = uint32_t(read(position->second, "POSITION", {3}).count);
  }
  bool has(const std::string& name) const override { return p_.attributes.count(name) != 0; }
  int components_of(const std::string& name) const override {
    return tinygltf::GetNumComponentsInType(uint32_t(d_.model.accessors.at(size_t(p_.attributes.at(name))).type));
  }
  std::vector<double> values(const std::string& name, int components) const override {
    AccessorValues v = read(p_.attributes.at(name), name, {components});
    if (v.count != vertices_) bad(d_, what_, name + " has " + std::to_string(v.count) + " elements, POSITION " +
                                                 std::to_string(vertices_));
    return std::move(v.values);
  }
  uint32_t vertices() const override { return vertices_; }

 private:
  AccessorValues read(int index, const std::string& name, std::initializer_list<int> components) const {
    if (index < 0 || size_t(index) >= d_.model.accessors.size()) bad(d_, what_, name + " names no accessor");
    return read_accessor(d_, index, components, what_ + " " + name);
  }
  const Document& d_;
  const tinygltf::Primitive& p_;
  std::string what_;
  uint32_t vertices_ = 0;
};

// KHR_draco_mesh_compression: the primitive's attributes are Draco attributes (by unique id) of one compressed mesh.
class DracoSource final : public AttributeSource {
 public:
  DracoSource(const Document& d, const tinygltf::Value& extension, const std::string& what) : d_(d), what_(what) {
    const tinygltf::Value& view = extension.Get("bufferView");
    const tinygltf::Value& ids = extension.Get("attributes");
    if (!view.IsInt() || !ids.IsObject()) bad(d, what, "KHR_draco_mesh_compression lacks its bufferView or attributes");
    const int index = view.GetNumberAsInt();
    if (index < 0 || size_t(index) >= d.model.bufferViews.size()) bad(d, what, "its Draco buffer view does not exist");
    const tinygltf::BufferView& bv = d.model.bufferViews[size_t(index)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= d.model.buffers.size()) bad(d, what, "its Draco buffer view names no buffer");
    const std::vector<unsigned char>& data = d.model.buffers[size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      bad(d, what, "its Draco buffer view lies beyond its buffer");
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data.data() + bv.byteOffset), bv.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok() || !decoded.value()) bad(d, what, "Draco cannot decode it: " + decoded.status().error_msg_string());
    mesh_ = std::move(decoded).value();
    for (const std::string& name : ids.Keys()) {
      const tinygltf::Value& id = ids.Get(name);
      if (!id.IsInt()) bad(d, what, "Draco attribute id of " + name + " is not an integer");
      const draco::PointAttribute* a = mesh_->GetAttributeByUniqueId(uint32_t(id.GetNumberAsInt()));
      if (!a) bad(d, what, "Draco mesh has no attribute " + std::to_string(id.GetNumberAsInt()) + " (" + name + ")");
      attributes_[name] = a;
    }
    if (!attributes_.count("POSITION")) bad(d, what, "has no POSITION");
  }
  bool has(const std::string& name) const override { return attributes_.count(name) != 0; }
  int components_of(const std::string& name) const override { return attributes_.at(name)->num_components(); }
  uint32_t vertices() const override { return mesh_->num_points(); }
  std::vector<double> values(const std::string& name, int components) const override {
    const draco::PointAttribute* a = attributes_.at(name);
    if (a->num_components() != components) bad(d_, what_, name + " has " + std::to_string(a->num_components()) + " components");
    std::vector<double> out(size_t(vertices()) * size_t(components));
    std::vector<float> value(static_cast<size_t>(components));
    for (uint32_t p = 0; p < vertices(); ++p) {
      if (!a->ConvertValue<float>(a->mapped_index(draco::PointIndex(p)), int8_t(components), value.data()))
        bad(d_, what_, "Draco attribute " + name + " cannot be read");
      for (int c = 0; c < components; ++c) out[size_t(p) * size_t(components) + size_t(c)] = value[size_t(c)];
    }
    return out;
  }
  std::vector<Triangle> triangles() const {
    std::vector<Triangle> t(mesh_->num_faces());
    for (uint32_t f = 0; f < mesh_->num_faces(); ++f) {
      const auto& face = mesh_->face(draco::FaceIndex(f));
      t[f] = {face[0].value(), face[1].value(), face[2].value()};
    }
    return t;
  }

 private:
  const Document& d_;
  std::string what_;
  std::unique_ptr<draco::Mesh> mesh_;
  std::map<std::string, const draco::PointAttribute*> attributes_;
};

// Index list -> triangles for TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN, as the specification orders them.
std::vector<Triangle> triangles_of(const std::vector<uint32_t>& index, int mode) {
  std::vector<Triangle> t;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < index.size(); i += 3) t.push_back({index[i], index[i + 1], index[i + 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < index.size(); ++i)
      t.push_back({index[i], index[i + 1 + i % 2], index[i + 2 - i % 2]});
  } else {  // fan
    for (size_t i = 1; i + 1 < index.size(); ++i) t.push_back({index[i], index[i + 1], index[0]});
  }
  return t;
}

// Accessor values that must be indices (vertex indices, joints): whole numbers from 0 below 2^31.
std::vector<uint32_t> as_indices(const Document& d, const std::vector<double>& values, const std::string& what) {
  std::vector<uint32_t> out;
  out.reserve(values.size());
  for (double v : values) {
    if (!(v >= 0 && v < 2147483648.0) || v != std::floor(v)) bad(d, what, "holds a value that is not an index");
    out.push_back(uint32_t(v));
  }
  return out;
}

}  // namespace

PrimitiveData read_primitive(const Document& d, const tinygltf::Primitive& p, const std::string& what) {
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
      mode == TINYGLTF_MODE_LINE_STRIP)
    bad(d, what, "holds points or lines (mode " + std::to_string(mode) + "): cobra codes triangles only");
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
    bad(d, what, "has an unknown mode " + std::to_string(mode));

  const auto draco_extension = p.extensions.find("KHR_draco_mesh_compression");
  std::unique_ptr<AttributeSource> source;
  PrimitiveData out;
  if (draco_extension != p.extensions.end()) {
    if (!p.targets.empty()) bad(d, what, "has morph targets on a KHR_draco_mesh_compression primitive (not supported)");
    auto draco = std::make_unique<DracoSource>(d, draco_extension->second, what);
    out.triangles = draco->triangles();
    source = std::move(draco);
  } else {
    source = std::make_unique<AccessorSource>(d, p, what);
  }
  out.vertices = source->vertices();
  out.positions = source->values("POSITION", 3);
  if (draco_extension == p.extensions.end()) {
    std::vector<uint32_t> index;
    if (p.indices >= 0) {
      index = as_indices(d, read_accessor(d, p.indices, {1}, what + " indices").values, what + " indices");
    } else {
      for (uint32_t i = 0; i < out.vertices; ++i) index.push_back(i);
    }
    out.triangles = triangles_of(index, mode);
  }
  for (const Triangle& t : out.triangles)
    for (uint32_t i : t)
      if (i >= out.vertices) bad(d, what, "a triangle uses vertex " + std::to_string(i) + " of " + std::to_string(out.vertices));

  for (int set = 0; source->has("JOINTS_" + std::to_string(set)); ++set) {
    const std::string n = std::to_string(set);
    if (!source->has("WEIGHTS_" + n)) bad(d, what, "has JOINTS_" + n + " without WEIGHTS_" + n);
    out.joints.push_back(as_indices(d, source->values("JOINTS_" + n, 4), what + " JOINTS_" + n));
    out.weights.push_back(source->values("WEIGHTS_" + n, 4));
  }
  for (int set = 0; source->has("TEXCOORD_" + std::to_string(set)); ++set)
    out.texcoords.push_back(source->values("TEXCOORD_" + std::to_string(set), 2));
  if (source->has("COLOR_0")) {
    const int components = source->components_of("COLOR_0");
    if (components != 3 && components != 4) bad(d, what, "COLOR_0 is neither RGB nor RGBA");
    const std::vector<double> c = source->values("COLOR_0", components);
    out.colors.resize(size_t(out.vertices) * 4, 1.0);
    for (uint32_t v = 0; v < out.vertices; ++v)
      for (int k = 0; k < components; ++k) out.colors[size_t(v) * 4 + size_t(k)] = c[size_t(v) * size_t(components) + size_t(k)];
  }
  if (source->has("NORMAL")) out.normals = source->values("NORMAL", 3);
  for (size_t t = 0; t < p.targets.size(); ++t) {
    auto position = p.targets[t].find("POSITION");
    if (position == p.targets[t].end()) {
      out.targets.emplace_back(size_t(out.vertices) * 3, 0.0);  // a target moving only normals: no displacement
      continue;
    }
    const AccessorValues v = read_accessor(d, position->second, {3}, what + " morph target " + std::to_string(t));
    if (v.count != out.vertices) bad(d, what, "morph target " + std::to_string(t) + " has " + std::to_string(v.count) +
                                                  " elements, POSITION " + std::to_string(out.vertices));
    out.targets.push_back(v.values);
  }
  return out;
}

}  // namespace cobra::gltf
