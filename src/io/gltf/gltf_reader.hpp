// The baking behind read_gltf (cobra/gltf.hpp), from a loaded document: for the fuzzer, which has bytes, not a file.
#pragma once
#include "cobra/animation.hpp"
#include "cobra/gltf.hpp"
#include "io/gltf/gltf_document.hpp"

namespace cobra::gltf {

Animation bake(const Document& document, const GltfReadOptions& options);

}  // namespace cobra::gltf
