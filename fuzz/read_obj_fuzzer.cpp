#include "cobra/error.hpp"
#include "io/obj_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    cobra::ObjMesh mesh = cobra::parse_obj(data, size, "fuzz.obj");
    for (const cobra::Triangle& t : mesh.triangles)
      for (uint32_t i : t)
        if (i >= mesh.vertex_count()) __builtin_trap();
  } catch (const cobra::Error&) {
  }
  return 0;
}
