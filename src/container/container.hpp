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

// Verifies magic, version and every checksum; throws kNotCobra, kUnsupportedVersion or kCorrupt naming the section.
std::vector<Section> read_sections(const uint8_t* data, size_t size);

}  // namespace cobra
