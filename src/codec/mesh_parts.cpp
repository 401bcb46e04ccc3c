#include "codec/mesh_parts.hpp"

namespace cobra {

std::string mesh_parts_problem(const std::vector<MeshPart>& parts, uint32_t vertices) {
  uint64_t next = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const MeshPart& p = parts[i];
    const std::string which = "part " + std::to_string(i) + " ('" + p.name + "')";
    if (p.vertices == 0) return which + " has no vertices";
    if (p.first_vertex < next) return which + " overlaps the part before it (parts are in vertex order)";
    next = uint64_t(p.first_vertex) + p.vertices;
    if (next > vertices) return which + " ends beyond the " + std::to_string(vertices) + " vertices";
    if (p.material < -1) return which + " has a material index below -1";
  }
  return "";
}

std::vector<uint8_t> write_mesh_parts(const std::vector<MeshPart>& parts) {
  ByteWriter out;
  out.put_varint(parts.size());
  for (const MeshPart& p : parts) {
    out.put_blob(std::vector<uint8_t>(p.name.begin(), p.name.end()));
    out.put_varint(p.first_vertex);
    out.put_varint(p.vertices);
    out.put_varint(uint64_t(int64_t(p.material) + 1));
    out.put_varint(p.attributes);
  }
  return out.take();
}

std::vector<MeshPart> read_mesh_parts(ByteReader in, uint32_t vertices) {
  std::vector<MeshPart> parts(size_t(in.get_count(vertices, "part count")));
  for (MeshPart& p : parts) {
    ByteReader name = in.get_blob("part name");
    p.name.assign(reinterpret_cast<const char*>(name.cursor()), name.remaining());
    p.first_vertex = uint32_t(in.get_count(vertices, "part start"));
    p.vertices = uint32_t(in.get_count(vertices, "part length"));
    p.material = int32_t(in.get_count(INT32_MAX, "part material")) - 1;
    p.attributes = uint32_t(in.get_count(UINT32_MAX, "part attributes"));
  }
  in.expect_end();
  if (const std::string problem = mesh_parts_problem(parts, vertices); !problem.empty()) in.fail(problem);
  return parts;
}

}  // namespace cobra
