// Sections in and out of the container: magic, version, then checksummed, length-prefixed sections.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/byte_stream.hpp"
#include "container/stream_format.hpp"

namespace cobra {

struct Section {
  SectionTag tag;
  const uint8_t* payload;
  size_t size;
};

class ContainerWriter {
 public:
  ContainerWriter();
  void add(const SectionTag& tag, const std::vector<uint8_t>& payload);
  std::vector<uint8_t> finish() { return out_.take(); }

 private:
  ByteWriter out_;
};

// Checks the magic and version in the first `size` bytes of a stream; throws kNotCobra or kUnsupportedVersion.
void check_container_prefix(const uint8_t* data, size_t size);

// A section's 12-byte header, as read before its payload (a streaming reader skips payloads it does not need yet).
struct SectionHeader {
  SectionTag tag;
  uint32_t size = 0;
  uint32_t checksum = 0;
};
SectionHeader parse_section_header(const uint8_t* bytes);
// Throws kCorrupt naming `name` when the payload does not match the checksum its header declares.
void verify_section(const uint8_t* header_bytes, const uint8_t* payload, size_t size, const std::string& name);

// Verifies magic, version and every checksum; throws kNotCobra, kUnsupportedVersion or kCorrupt naming the section.
std::vector<Section> read_sections(const uint8_t* data, size_t size);

}  // namespace cobra
