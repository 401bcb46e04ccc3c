// A glTF 2.0 file (.glb, or .gltf with external or embedded buffers) as tinygltf reads it, with its JSON, from which
// materials are kept verbatim. Images are not decoded (only their names, types and URIs are kept).
#pragma once
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>
#include <string>

namespace cobra::gltf {

struct Document {
  std::string path;
  tinygltf::Model model;
  nlohmann::json json;
};

// Throws kIo if the file cannot be read, kBadInput naming it if it is not glTF.
Document load_document(const std::string& path);
// The same from the file's bytes (external buffers are looked for beside `path`).
Document load_document(const std::vector<uint8_t>& bytes, const std::string& path);

// Whether the file starts like a glTF file (the binary magic, or a JSON object with an "asset").
bool looks_like_gltf(const std::string& path);

}  // namespace cobra::gltf
