#include "io/gltf/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

#include "cobra/error.hpp"

namespace cobra::gltf {
namespace {

[[noreturn]] void bad(const Document& d, const std::string& what, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, d.path + ": " + what + ": " + problem);
}

// One component at `p` as a double; normalized integers per the specification's conversions.
double component(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const int8_t v = int8_t(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  return 0;
}

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
  }
  return 0;
}

// The bytes of a buffer view, checked to lie inside its buffer.
const uint8_t* view_bytes(const Document& d, int view_index, size_t& length, size_t& stride, const std::string& what) {
  const auto& views = d.model.bufferViews;
  if (view_index < 0 || size_t(view_index) >= views.size()) bad(d, what, "buffer view " + std::to_string(view_index) + " does not exist");
  const tinygltf::BufferView& view = views[size_t(view_index)];
  if (view.buffer < 0 || size_t(view.buffer) >= d.model.buffers.size()) bad(d, what, "its buffer view names no buffer");
  const std::vector<unsigned char>& data = d.model.buffers[size_t(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    bad(d, what, "its buffer view lies beyond its buffer (" + std::to_string(data.size()) + " bytes)");
  length = view.byteLength;
  stride = view.byteStride;
  return data.data() + view.byteOffset;
}

// `count` elements of `components` components from a view, `stride` bytes apart (0: packed), at `offset`.
void read_elements(const Document& d, int view_index, size_t offset, size_t count, int components, int type,
                   bool normalized, bool packed, double* out, const std::string& what) {
  size_t length = 0, view_stride = 0;
  const uint8_t* bytes = view_bytes(d, view_index, length, view_stride, what);
  const size_t size = size_t(component_size(type)), element = size * size_t(components);
  const size_t stride = packed || view_stride == 0 ? element : view_stride;
  if (stride < element) bad(d, what, "its byte stride is smaller than an element");
  if (count && (offset > length || (count - 1) * stride > length - offset || element > length - offset - (count - 1) * stride))
    bad(d, what, std::to_string(count) + " elements do not fit in its buffer view (" + std::to_string(length) + " bytes)");
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c)
      out[i * size_t(components) + size_t(c)] = component(bytes + offset + i * stride + size_t(c) * size, type, normalized);
}

}  // namespace

AccessorValues read_accessor(const Document& d, int index, const std::string& what) {
  if (index < 0 || size_t(index) >= d.model.accessors.size())
    bad(d, what, "accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = d.model.accessors[size_t(index)];
  const std::string name = what + " (accessor " + std::to_string(index) + ")";
  AccessorValues out;
  out.count = a.count;
  out.components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (out.components <= 0 || component_size(a.componentType) == 0) bad(d, name, "unknown element or component type");
  if (a.count > (size_t(1) << 28)) bad(d, name, "declares " + std::to_string(a.count) + " elements");
  out.values.assign(a.count * size_t(out.components), 0.0);  // no buffer view: zeros, as the specification says
  if (a.bufferView >= 0)
    read_elements(d, a.bufferView, a.byteOffset, a.count, out.components, a.componentType, a.normalized, false,
                  out.values.data(), name);
  if (a.sparse.isSparse) {
    const size_t n = size_t(std::max(a.sparse.count, 0));
    if (n > a.count) bad(d, name, "its sparse count exceeds its count");
    const int index_type = a.sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      bad(d, name, "sparse indices are not unsigned integers");
    std::vector<double> indices(n), values(n * size_t(out.components));
    read_elements(d, a.sparse.indices.bufferView, size_t(std::max(a.sparse.indices.byteOffset, 0)), n, 1, index_type,
                  false, true, indices.data(), name + " sparse indices");
    read_elements(d, a.sparse.values.bufferView, size_t(std::max(a.sparse.values.byteOffset, 0)), n, out.components,
                  a.componentType, a.normalized, true, values.data(), name + " sparse values");
    for (size_t i = 0; i < n; ++i) {
      if (indices[i] >= double(a.count)) bad(d, name, "a sparse index is beyond its count");
      std::copy_n(values.begin() + long(i) * out.components, out.components,
                  out.values.begin() + long(indices[i]) * out.components);
    }
  }
  return out;
}

AccessorValues read_accessor(const Document& d, int index, std::initializer_list<int> components,
                             const std::string& what) {
  AccessorValues v = read_accessor(d, index, what);
  if (std::find(components.begin(), components.end(), v.components) == components.end())
    bad(d, what, "accessor " + std::to_string(index) + " has " + std::to_string(v.components) +
                     " components per element, not the " + std::to_string(*components.begin()) + " expected");
  return v;
}

}  // namespace cobra::gltf
