// Reading glTF accessors whatever their layout: strides, every component type, normalized integers (mapped as the
// specification says; KHR_mesh_quantization), sparse substitutions. Every offset is checked against its buffer.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/gltf/gltf_document.hpp"

namespace cobra::gltf {

struct AccessorValues {
  size_t count = 0;
  int components = 0;          // per element: 1 (SCALAR) .. 16 (MAT4)
  std::vector<double> values;  // count * components
};

// Accessor `index` as doubles. `what` names it in errors (with the file): kBadInput when out of range or malformed.
AccessorValues read_accessor(const Document& d, int index, const std::string& what);
// The same, requiring one of the given component counts per element.
AccessorValues read_accessor(const Document& d, int index, std::initializer_list<int> components,
                             const std::string& what);

}  // namespace cobra::gltf
