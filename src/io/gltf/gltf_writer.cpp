// Writing a decoded stream as glTF 2.0: one node holding one mesh, a primitive per part (vertices split where an OBJ
// mesh had several texture coordinates at one vertex), and an animation per clip.
//
// The PCA model as morph targets: a frame is t = m(f) + sum_i B(f, i) c_i, per axis. Each basis vector i of each
// segment gives three targets, one per axis k, displacing every vertex by c_i along k; their weights at frame f are
// B_k(f, i) (zero outside the segment), and the node's translation track is m(f). The base positions are zero, so the
// played-back position is translation + sum of weight x target = the decoded frame, to float32 rounding. The three
// targets of one basis vector share a buffer view laid out [0, 0, c, 0, 0] per vertex: at byte offset 0 it reads
// (0, 0, c), at 4 (0, c, 0), at 8 (c, 0, 0). With frame targets instead, each frame is one target (its positions
// less frame 0's, the base) with a one-hot weight track.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include "cobra/error.hpp"
#include "cobra/gltf.hpp"
#include "cobra/io.hpp"
#include "cobra/streaming_decoder.hpp"
#include "cobra/version.hpp"
#include "common/base64.hpp"
#include "io/gltf/gltf_document.hpp"

namespace cobra {
namespace {

using json = nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr double kDefaultFrameRate = 30;

// The binary buffer and the JSON's bufferViews and accessors, built together.
class Buffers {
 public:
  explicit Buffers(json& doc) : doc_(doc) {
    doc_["bufferViews"] = json::array();
    doc_["accessors"] = json::array();
  }

  int view(const void* data, size_t size, int target = 0, size_t stride = 0) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    const size_t offset = bytes_.size();
    bytes_.resize(offset + size);
    if (size) std::memcpy(bytes_.data() + offset, data, size);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target) v["target"] = target;
    if (stride) v["byteStride"] = stride;
    doc_["bufferViews"].push_back(std::move(v));
    return int(doc_["bufferViews"].size()) - 1;
  }

  // Floats (count x components) as an accessor, with min and max (required for POSITION and animation inputs).
  int floats(const std::vector<float>& values, const char* type, size_t components, int target = 0) {
    return accessor_over(view(values.data(), values.size() * 4, target), 0, values, type, components);
  }

  // An accessor reading `values` (what the view holds at `offset`, count x components) from view `v`.
  int accessor_over(int v, size_t offset, const std::vector<float>& values, const char* type, size_t components) {
    std::vector<float> lo(components, INFINITY), hi(components, -INFINITY);
    for (size_t i = 0; i < values.size(); ++i) {
      lo[i % components] = std::min(lo[i % components], values[i]);
      hi[i % components] = std::max(hi[i % components], values[i]);
    }
    if (values.empty()) lo.assign(components, 0), hi.assign(components, 0);
    doc_["accessors"].push_back({{"bufferView", v}, {"byteOffset", offset}, {"componentType", kFloat},
                                 {"count", values.size() / components}, {"type", type}, {"min", lo}, {"max", hi}});
    return int(doc_["accessors"].size()) - 1;
  }

  int indices(const std::vector<uint32_t>& values, uint32_t vertices) {
    int v;
    int type;
    if (vertices <= 65536) {
      std::vector<uint16_t> narrow(values.begin(), values.end());
      v = view(narrow.data(), narrow.size() * 2, kElementArrayBuffer);
      type = kUnsignedShort;
    } else {
      v = view(values.data(), values.size() * 4, kElementArrayBuffer);
      type = kUnsignedInt;
    }
    doc_["accessors"].push_back({{"bufferView", v}, {"componentType", type}, {"count", values.size()}, {"type", "SCALAR"}});
    return int(doc_["accessors"].size()) - 1;
  }

  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  json& doc_;
  std::vector<uint8_t> bytes_;
};

// One output primitive: its vertices (each a decoded vertex, with its own texture coordinates when the OBJ mesh had
// several at one vertex) and its triangles over them.
struct Primitive {
  std::string name;
  int material = -1;
  uint32_t attribute_bits = ~0u;
  std::vector<uint32_t> source;       // output vertex -> decoded vertex
  std::vector<float> corner_uv;       // 2 per output vertex, when the stream has corner texture coordinates
  std::vector<uint32_t> triangles;    // 3 per triangle, over output vertices
};

// A primitive per part; vertices in no part (or every vertex, without parts) make one more.
std::vector<Primitive> split_into_primitives(const StreamingDecoder& d) {
  const uint32_t V = d.vertices();
  const std::vector<MeshPart>& parts = d.parts();
  std::vector<Primitive> out(parts.size() + 1);
  std::vector<uint32_t> part_of(V, uint32_t(parts.size()));
  for (size_t i = 0; i < parts.size(); ++i) {
    out[i].name = parts[i].name;
    out[i].material = parts[i].material;
    out[i].attribute_bits = parts[i].attributes;
    std::fill_n(part_of.begin() + parts[i].first_vertex, parts[i].vertices, uint32_t(i));
  }
  out.back().name = parts.empty() ? "mesh" : "rest";

  // Every vertex keeps its place, in order, in its primitive; with corner texture coordinates a vertex takes the first
  // it is seen with, and one more copy (after all the others) for each other.
  std::vector<uint32_t> slot(V);
  for (uint32_t v = 0; v < V; ++v) {
    slot[v] = uint32_t(out[part_of[v]].source.size());
    out[part_of[v]].source.push_back(v);
  }
  const VertexAttributes& a = d.attributes();
  const bool corners = !a.corner_texcoord_indices.empty();
  std::vector<uint32_t> first_uv(corners ? V : 0, UINT32_MAX);
  std::vector<std::map<uint64_t, uint32_t>> copies(out.size());  // (vertex, uv) -> its extra output vertex
  if (corners)
    for (Primitive& p : out) p.corner_uv.assign(p.source.size() * 2, 0.0f);
  auto output_vertex = [&](uint32_t v, uint32_t uv) -> uint32_t {
    if (!corners) return slot[v];
    Primitive& p = out[part_of[v]];
    const float* value = &a.corner_texcoords[2 * size_t(uv)];
    if (first_uv[v] == UINT32_MAX || first_uv[v] == uv) {
      first_uv[v] = uv;
      std::copy_n(value, 2, &p.corner_uv[2 * size_t(slot[v])]);
      return slot[v];
    }
    auto [it, added] = copies[part_of[v]].emplace(uint64_t(v) << 32 | uv, uint32_t(p.source.size()));
    if (added) {
      p.source.push_back(v);
      p.corner_uv.insert(p.corner_uv.end(), value, value + 2);
    }
    return it->second;
  };
  const std::vector<Triangle>& triangles = d.triangles();
  for (size_t t = 0; t < triangles.size(); ++t) {
    const uint32_t p = part_of[triangles[t][0]];
    if (part_of[triangles[t][1]] != p || part_of[triangles[t][2]] != p)
      throw Error(ErrorCode::kInvalidArgument, "triangle " + std::to_string(t) + " spans two parts of the mesh");
    for (int k = 0; k < 3; ++k)
      out[p].triangles.push_back(output_vertex(triangles[t][size_t(k)], corners ? a.corner_texcoord_indices[3 * t + size_t(k)] : 0));
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Primitive& p) { return p.source.empty(); }), out.end());
  return out;
}

// The frames the animations cover: each clip, and the runs between clips (or the whole stream without clips).
struct Track {
  std::string name;
  uint32_t first = 0, frames = 0;
  double rate = kDefaultFrameRate;
};

std::vector<Track> animation_tracks(const StreamingDecoder& d) {
  std::vector<Track> out;
  uint32_t next = 0;
  for (const Clip& c : d.clips()) {
    if (c.first_frame > next) out.push_back({"frames " + std::to_string(next) + "-" + std::to_string(c.first_frame - 1), next, c.first_frame - next});
    out.push_back({c.name.empty() ? "clip" : c.name, c.first_frame, c.frames, c.frame_rate > 0 ? c.frame_rate : kDefaultFrameRate});
    next = c.first_frame + c.frames;
  }
  if (next < d.frames()) out.push_back({d.clips().empty() ? "animation" : "frames " + std::to_string(next) + "-" + std::to_string(d.frames() - 1), next, d.frames() - next});
  return out;
}

std::string image_extension(const std::string& mime) {
  return mime == "image/png" ? ".png" : mime == "image/jpeg" ? ".jpg" : mime == "image/webp" ? ".webp" : ".bin";
}

// The image's bytes in a glTF file: from its buffer view, a data URI, or a file beside it.
std::vector<uint8_t> image_bytes(const gltf::Document& source, size_t index) {
  const tinygltf::Image& image = source.model.images.at(index);
  if (image.bufferView >= 0) {
    const tinygltf::BufferView& v = source.model.bufferViews.at(size_t(image.bufferView));
    const std::vector<unsigned char>& data = source.model.buffers.at(size_t(v.buffer)).data;
    if (v.byteOffset + v.byteLength > data.size()) throw Error(ErrorCode::kBadInput, source.path + ": image " + std::to_string(index) + " lies beyond its buffer");
    return std::vector<uint8_t>(data.begin() + long(v.byteOffset), data.begin() + long(v.byteOffset + v.byteLength));
  }
  if (image.uri.rfind("data:", 0) == 0) {
    std::vector<unsigned char> decoded;
    std::string mime;
    if (!tinygltf::DecodeDataURI(&decoded, mime, image.uri, 0, false))
      throw Error(ErrorCode::kBadInput, source.path + ": image " + std::to_string(index) + " has a bad data URI");
    return std::vector<uint8_t>(decoded.begin(), decoded.end());
  }
  const std::filesystem::path beside = std::filesystem::path(source.path).parent_path() / image.uri;
  return read_file_bytes(beside.string());
}

// The materials kept in the stream, their images copied from `images_from` or referred to by URI.
void add_materials(json& doc, Buffers& buffers, const std::string& materials, const std::string& images_from,
                   const std::string& output_path) {
  if (materials.empty()) return;
  json kept;
  try {
    kept = json::parse(materials);
  } catch (const json::exception& e) {
    throw Error(ErrorCode::kCorrupt, std::string("the stream's materials are not JSON: ") + e.what());
  }
  for (const char* key : {"materials", "textures", "samplers"})
    if (kept.contains(key)) doc[key] = kept[key];
  if (!kept.contains("images")) return;
  json images = kept["images"];
  std::optional<gltf::Document> source;
  if (!images_from.empty()) source = gltf::load_document(images_from);
  const bool binary = output_path.size() >= 4 && output_path.compare(output_path.size() - 4, 4, ".glb") == 0;
  for (size_t i = 0; i < images.size(); ++i) {
    json& image = images[i];
    const std::string mime = image.value("mimeType", "image/png");
    if (source) {
      if (i >= source->model.images.size())
        throw Error(ErrorCode::kBadInput, images_from + ": has " + std::to_string(source->model.images.size()) +
                                              " images, the stream's materials refer to " + std::to_string(images.size()));
      const std::vector<uint8_t> bytes = image_bytes(*source, i);
      image.erase("uri");
      image["mimeType"] = mime;
      if (binary) {
        image["bufferView"] = buffers.view(bytes.data(), bytes.size());
      } else {
        image["uri"] = "data:" + mime + ";base64," + base64_encode(bytes);
        image.erase("mimeType");
      }
    } else if (!image.contains("uri")) {  // embedded in the source: referred to by name beside the output
      std::string name = image.value("name", "image_" + std::to_string(i));
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
      image["uri"] = name + image_extension(mime);
      image.erase("mimeType");
    }
  }
  doc["images"] = images;
}

std::vector<uint8_t> glb_bytes(const std::string& json_text, std::vector<uint8_t> bin) {
  std::string text = json_text;
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out;
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
  };
  const uint32_t total = uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size()));
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(total);
  u32(uint32_t(text.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    u32(uint32_t(bin.size()));
    out.insert(out.end(), {'B', 'I', 'N', '\0'});
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

}  // namespace

void write_gltf(const std::string& path, StreamingDecoder& d, const GltfWriteOptions& options) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension != ".glb" && extension != ".gltf")
    throw Error(ErrorCode::kInvalidArgument, path + ": a glTF output ends in .glb or .gltf");
  const uint32_t V = d.vertices(), F = d.frames();
  json doc = {{"asset", {{"version", "2.0"}, {"generator", std::string("cobra ") + version_string()}}},
              {"scene", 0}, {"scenes", json::array({{{"nodes", {0}}}})}};
  Buffers buffers(doc);
  const std::vector<Primitive> primitives = split_into_primitives(d);
  const VertexAttributes& attributes = d.attributes();
  const std::vector<Track> tracks = animation_tracks(d);
  std::vector<float> frame0(size_t(V) * 3);
  d.decode_frame(0, frame0.data());

  // The primitives' own data.
  json mesh = {{"name", std::filesystem::path(path).stem().string()}, {"primitives", json::array()}};
  for (const Primitive& p : primitives) {
    const uint32_t n = uint32_t(p.source.size());
    auto gather = [&](const std::vector<float>& values, size_t components) {
      std::vector<float> out(size_t(n) * components);
      for (uint32_t v = 0; v < n; ++v) std::copy_n(&values[components * p.source[v]], components, &out[components * size_t(v)]);
      return out;
    };
    json prim = {{"attributes", json::object()}, {"mode", 4}, {"targets", json::array()}};
    // Base positions: zero under the PCA targets (the translation track carries the means), frame 0 under frame ones.
    prim["attributes"]["POSITION"] =
        buffers.floats(options.frame_targets ? gather(frame0, 3) : std::vector<float>(size_t(n) * 3, 0.0f), "VEC3", 3, kArrayBuffer);
    if (!p.corner_uv.empty()) {
      prim["attributes"]["TEXCOORD_0"] = buffers.floats(p.corner_uv, "VEC2", 2, kArrayBuffer);
    } else {
      for (size_t s = 0; s < attributes.texcoords.size(); ++s)
        if (p.attribute_bits & (1u << s))
          prim["attributes"]["TEXCOORD_" + std::to_string(s)] = buffers.floats(gather(attributes.texcoords[s], 2), "VEC2", 2, kArrayBuffer);
    }
    if (!attributes.colors.empty() && (p.attribute_bits & MeshPart::kHasColors))
      prim["attributes"]["COLOR_0"] = buffers.floats(gather(attributes.colors, 4), "VEC4", 4, kArrayBuffer);
    if (!attributes.normals.empty() && (p.attribute_bits & MeshPart::kHasNormals)) {
      std::vector<float> normals = gather(attributes.normals, 3);
      for (size_t v = 0; v < n; ++v) {  // unit length again after quantisation (glTF requires it)
        float* x = &normals[3 * v];
        const double length = std::sqrt(double(x[0]) * x[0] + double(x[1]) * x[1] + double(x[2]) * x[2]);
        if (length > 0) {
          for (int k = 0; k < 3; ++k) x[k] = float(x[k] / length);
        } else {
          x[0] = 0, x[1] = 0, x[2] = 1;
        }
      }
      prim["attributes"]["NORMAL"] = buffers.floats(normals, "VEC3", 3, kArrayBuffer);
    }
    if (!p.triangles.empty()) prim["indices"] = buffers.indices(p.triangles, n);
    if (p.material >= 0 && !d.materials().empty()) prim["material"] = p.material;
    mesh["primitives"].push_back(std::move(prim));
  }

  // The targets and their weight tracks (and the means' translation tracks), one segment at a time: a
  // StreamingDecoder holds one.
  std::vector<std::vector<float>> weights(tracks.size()), translations(tracks.size());
  size_t target_count = 0;
  if (options.frame_targets) {
    std::vector<float> frame(size_t(V) * 3);
    for (uint32_t f = 0; f < F; ++f) {
      d.decode_frame(f, frame.data());
      for (size_t q = 0; q < primitives.size(); ++q) {
        const Primitive& p = primitives[q];
        std::vector<float> delta(p.source.size() * 3);
        for (size_t v = 0; v < p.source.size(); ++v)
          for (int k = 0; k < 3; ++k)
            delta[3 * v + size_t(k)] = frame[3 * size_t(p.source[v]) + size_t(k)] - frame0[3 * size_t(p.source[v]) + size_t(k)];
        mesh["primitives"][q]["targets"].push_back({{"POSITION", buffers.floats(delta, "VEC3", 3, kArrayBuffer)}});
      }
    }
    target_count = F;
    for (size_t t = 0; t < tracks.size(); ++t) {
      weights[t].assign(size_t(tracks[t].frames) * F, 0.0f);
      for (uint32_t k = 0; k < tracks[t].frames; ++k) weights[t][size_t(k) * F + tracks[t].first + k] = 1.0f;
    }
  } else {
    size_t total = 0;
    for (uint32_t s = 0; s < d.segment_count(); ++s) total += 3 * size_t(d.segment(s).bases);
    for (size_t t = 0; t < tracks.size(); ++t) {
      weights[t].assign(size_t(tracks[t].frames) * total, 0.0f);
      translations[t].assign(size_t(tracks[t].frames) * 3, 0.0f);
    }
    for (uint32_t s = 0; s < d.segment_count(); ++s) {
      const Decoder::Segment seg = d.segment(s);
      for (size_t q = 0; q < primitives.size(); ++q) {
        const Primitive& p = primitives[q];
        const size_t n = p.source.size();
        std::vector<float> laid(n * 5, 0.0f), column(n * 3, 0.0f);
        for (uint32_t i = 0; i < seg.bases; ++i) {
          for (size_t v = 0; v < n; ++v) laid[5 * v + 2] = seg.coefficients[size_t(i) * V + p.source[v]];
          const int view = buffers.view(laid.data(), laid.size() * 4, kArrayBuffer, 20);
          for (int k = 0; k < 3; ++k) {
            for (size_t v = 0; v < n; ++v)
              for (int j = 0; j < 3; ++j) column[3 * v + size_t(j)] = j == k ? laid[5 * v + 2] : 0.0f;
            mesh["primitives"][q]["targets"].push_back({{"POSITION", buffers.accessor_over(view, size_t(8 - 4 * k), column, "VEC3", 3)}});
          }
        }
      }
      const uint32_t rows = 3 * seg.frames;
      for (size_t t = 0; t < tracks.size(); ++t)
        for (uint32_t k = 0; k < tracks[t].frames; ++k) {
          const uint32_t f = tracks[t].first + k;
          if (f < seg.first_frame || f >= seg.first_frame + seg.frames) continue;
          const uint32_t local = f - seg.first_frame;
          for (int axis = 0; axis < 3; ++axis) {
            translations[t][3 * size_t(k) + size_t(axis)] = seg.means[size_t(axis) * seg.frames + local];
            for (uint32_t i = 0; i < seg.bases; ++i)
              weights[t][size_t(k) * total + target_count + 3 * i + size_t(axis)] = seg.basis[size_t(i) * rows + size_t(axis) * seg.frames + local];
          }
        }
      target_count += 3 * size_t(seg.bases);
    }
  }
  if (target_count) mesh["weights"] = std::vector<float>(target_count, 0.0f);
  doc["meshes"] = json::array({mesh});
  doc["nodes"] = json::array({{{"name", mesh["name"]}, {"mesh", 0}}});

  doc["animations"] = json::array();
  for (size_t t = 0; t < tracks.size(); ++t) {
    std::vector<float> times(tracks[t].frames);
    for (uint32_t k = 0; k < tracks[t].frames; ++k) times[k] = float(k / tracks[t].rate);
    const int input = buffers.floats(times, "SCALAR", 1);
    json animation = {{"name", tracks[t].name}, {"samplers", json::array()}, {"channels", json::array()}};
    if (target_count) {
      animation["samplers"].push_back({{"input", input}, {"output", buffers.floats(weights[t], "SCALAR", 1)}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}});
    }
    if (!translations[t].empty()) {
      animation["samplers"].push_back({{"input", input}, {"output", buffers.floats(translations[t], "VEC3", 3)}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1}, {"target", {{"node", 0}, {"path", "translation"}}}});
    }
    if (!animation["channels"].empty()) doc["animations"].push_back(std::move(animation));
  }
  if (doc["animations"].empty()) doc.erase("animations");
  add_materials(doc, buffers, d.materials(), options.images_from, path);

  std::vector<uint8_t>& bin = buffers.bytes();
  if (extension == ".glb") {
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    write_file_atomically(path, glb_bytes(doc.dump(), bin));
  } else {
    json buffer = {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64_encode(bin)}};
    doc["buffers"] = json::array({buffer});
    const std::string text = doc.dump(1) + "\n";
    write_file_atomically(path, std::vector<uint8_t>(text.begin(), text.end()));
  }
}

}  // namespace cobra
