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

// The bytes of the header ContainerWriter writes before a payload of `size` bytes.
size_t section_header_bytes(size_t size);

// Checks the magic and version in the first `size` bytes of a stream; throws kNotCobra or kUnsupportedVersion.
void check_container_prefix(const uint8_t* data, size_t size);

// A section's header (9 to 13 bytes), as read before its payload (a streaming reader skips payloads it does not
// need yet).
struct SectionHeader {
  SectionTag tag;
  uint32_t size = 0;
  uint32_t checksum = 0;
  size_t header_bytes = 0;  // tag, length and checksum: where the payload starts
};
// From the `available` bytes at `bytes`; throws kCorrupt naming `name` if they end first.
SectionHeader parse_section_header(const uint8_t* bytes, size_t available, const std::string& name);
// Throws kCorrupt naming `name` when the payload does not match the checksum its header declares.
void verify_section(const SectionHeader& header, const uint8_t* header_bytes, const uint8_t* payload,
                    const std::string& name);

// Verifies magic, version and every checksum; throws kNotCobra, kUnsupportedVersion or kCorrupt naming the section.
std::vector<Section> read_sections(const uint8_t* data, size_t size);

}  // namespace cobra
