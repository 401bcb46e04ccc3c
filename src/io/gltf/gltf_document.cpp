// tinygltf's implementation lives here, without image decoding (stb): cobra keeps images by reference.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "io/gltf/gltf_document.hpp"

#include <cstring>
#include <fstream>

#include "cobra/error.hpp"
#include "cobra/io.hpp"

namespace cobra::gltf {
namespace {

// Images are referenced, never decoded: accept every one as it is.
bool keep_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

constexpr char kBinaryMagic[4] = {'g', 'l', 'T', 'F'};

// The JSON chunk of a .glb, or the whole .gltf.
nlohmann::json document_json(const std::vector<uint8_t>& bytes, const std::string& path) {
  size_t offset = 0, size = bytes.size();
  if (bytes.size() >= 20 && std::memcmp(bytes.data(), kBinaryMagic, 4) == 0) {
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (length > bytes.size() - 20) throw Error(ErrorCode::kBadInput, path + ": the GLB's JSON chunk is truncated");
    offset = 20;
    size = length;
  }
  try {
    return nlohmann::json::parse(bytes.begin() + long(offset), bytes.begin() + long(offset + size));
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::kBadInput, path + ": not a glTF file (" + e.what() + ")");
  }
}

}  // namespace

bool looks_like_gltf(const std::string& path) {
  // Only the head: the question is asked of every input, point caches of gigabytes included.
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string text(4096, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(in.gcount()));
  if (text.size() >= 4 && std::memcmp(text.data(), kBinaryMagic, 4) == 0) return true;
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{' && text.find("\"asset\"") != std::string::npos;
}

Document load_document(const std::string& path) { return load_document(read_file_bytes(path), path); }

Document load_document(const std::vector<uint8_t>& bytes, const std::string& path) {
  Document d;
  d.path = path;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), kBinaryMagic, 4) == 0;
  d.json = document_json(bytes, path);
  if (!d.json.is_object() || !d.json.contains("asset"))
    throw Error(ErrorCode::kBadInput, path + ": not a glTF file (no \"asset\")");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_image, nullptr);
  std::string error, warning;
  const std::string base = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
  const bool ok = binary ? loader.LoadBinaryFromMemory(&d.model, &error, &warning, bytes.data(),
                                                       unsigned(bytes.size()), base)
                         : loader.LoadASCIIFromString(&d.model, &error, &warning,
                                                      reinterpret_cast<const char*>(bytes.data()),
                                                      unsigned(bytes.size()), base);
  if (!ok) {
    while (!error.empty() && error.back() == '\n') error.pop_back();
    throw Error(ErrorCode::kBadInput, path + ": cannot read the glTF: " + error);
  }
  return d;
}

}  // namespace cobra::gltf
