// Small glTF files written by the tests: accessors over one buffer embedded as a data URI, nodes, meshes, skins and
// animations as JSON, so each test states exactly what the file holds.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/base64.hpp"

namespace cobra::test {

class GltfBuilder {
 public:
  using json = nlohmann::json;
  json doc = {{"asset", {{"version", "2.0"}}}, {"scenes", json::array({{{"nodes", json::array()}}})}, {"scene", 0},
              {"nodes", json::array()}, {"meshes", json::array()}, {"accessors", json::array()},
              {"bufferViews", json::array()}};

  // Raw bytes as a buffer view (4-byte aligned); its index.
  int view(const void* data, size_t size) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    const size_t offset = bytes_.size();
    bytes_.resize(offset + size);
    std::memcpy(bytes_.data() + offset, data, size);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    return int(doc["bufferViews"].size()) - 1;
  }
  // Floats as an accessor of `type` ("SCALAR", "VEC3", "MAT4", ...); its index.
  int floats(const std::vector<float>& values, const std::string& type, bool min_max = false) {
    json a = {{"bufferView", view(values.data(), values.size() * 4)}, {"componentType", 5126},
              {"count", values.size() / components(type)}, {"type", type}};
    if (min_max) bounds(a, values, components(type));
    return accessor(a);
  }
  template <typename T>
  int integers(const std::vector<T>& values, int component_type, const std::string& type, bool normalized = false) {
    json a = {{"bufferView", view(values.data(), values.size() * sizeof(T))}, {"componentType", component_type},
              {"count", values.size() / components(type)}, {"type", type}};
    if (normalized) a["normalized"] = true;
    return accessor(a);
  }
  int accessor(const json& a) {
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size()) - 1;
  }
  int node(json n, bool root = true) {
    doc["nodes"].push_back(std::move(n));
    const int index = int(doc["nodes"].size()) - 1;
    if (root) doc["scenes"][0]["nodes"].push_back(index);
    return index;
  }
  int mesh(json primitives, json extra = json::object()) {
    json m = {{"primitives", std::move(primitives)}};
    m.update(extra);
    doc["meshes"].push_back(std::move(m));
    return int(doc["meshes"].size()) - 1;
  }
  // An animation with one channel per {node, path, times, values, interpolation}.
  struct Track {
    int node;
    std::string path;
    std::vector<float> times, values;
    std::string interpolation = "LINEAR";
  };
  void animation(const std::string& name, const std::vector<Track>& tracks) {
    json a = {{"name", name}, {"channels", json::array()}, {"samplers", json::array()}};
    for (const Track& t : tracks) {
      const int in = floats(t.times, "SCALAR", true);
      const std::string type = t.path == "rotation" ? "VEC4" : t.path == "weights" ? "SCALAR" : "VEC3";
      const int out = floats(t.values, type);
      a["samplers"].push_back({{"input", in}, {"output", out}, {"interpolation", t.interpolation}});
      a["channels"].push_back({{"sampler", a["samplers"].size() - 1}, {"target", {{"node", t.node}, {"path", t.path}}}});
    }
    if (!doc.contains("animations")) doc["animations"] = json::array();
    doc["animations"].push_back(a);
  }
  // Writes a .gltf with the buffer as a base64 data URI.
  void write(const std::string& path) {
    json d = doc;
    d["buffers"] = json::array({{{"byteLength", bytes_.size()}, {"uri", "data:application/octet-stream;base64," + base64_encode(bytes_)}}});
    std::ofstream(path) << d.dump(1);
  }

  static size_t components(const std::string& type) {
    return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : type == "MAT4" ? 16 : 0;
  }

 private:
  static void bounds(json& a, const std::vector<float>& v, size_t n) {
    std::vector<float> lo(n, 1e30f), hi(n, -1e30f);
    for (size_t i = 0; i < v.size(); ++i) lo[i % n] = std::min(lo[i % n], v[i]), hi[i % n] = std::max(hi[i % n], v[i]);
    a["min"] = lo;
    a["max"] = hi;
  }
  std::vector<uint8_t> bytes_;
};

}  // namespace cobra::test
