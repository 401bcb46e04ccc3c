#include "container/container.hpp"

#include <algorithm>
#include <cstring>

#include "common/checksum.hpp"

namespace cobra {
namespace {

uint32_t section_checksum(const uint8_t* header_tag_and_length, const uint8_t* payload, size_t size) {
  std::vector<uint8_t> bytes(header_tag_and_length, header_tag_and_length + 8);
  bytes.insert(bytes.end(), payload, payload + size);
  return checksum32(bytes.data(), bytes.size());
}

}  // namespace

ContainerWriter::ContainerWriter() {
  out_.put_bytes(kMagic.data(), kMagic.size());
  out_.put_u32(kFormatVersion);
}

void ContainerWriter::add(const SectionTag& tag, const std::vector<uint8_t>& payload) {
  if (payload.size() > UINT32_MAX) throw Error(ErrorCode::kLimit, "section " + tag_name(tag) + " exceeds 4 GiB");
  ByteWriter head;
  head.put_bytes(reinterpret_cast<const uint8_t*>(tag.data()), 4);
  head.put_u32(uint32_t(payload.size()));
  uint32_t checksum = section_checksum(head.bytes().data(), payload.data(), payload.size());
  out_.put_bytes(head.bytes());
  out_.put_u32(checksum);
  out_.put_bytes(payload);
}

std::vector<Section> read_sections(const uint8_t* data, size_t size) {
  if (size < kMagic.size() || std::memcmp(data, kMagic.data(), kMagic.size()) != 0)
    throw Error(ErrorCode::kNotCobra, "not a cobra stream (bad magic)");
  ByteReader in(data + kMagic.size(), size - kMagic.size(), "container");
  uint32_t version = in.get_u32();
  if (version != kFormatVersion)
    throw Error(ErrorCode::kUnsupportedVersion, "format version " + std::to_string(version) +
                                                    " (this decoder reads version " + std::to_string(kFormatVersion) +
                                                    ")");
  std::vector<Section> sections;
  while (!in.at_end()) {
    const uint8_t* head = in.cursor();
    if (in.remaining() < kSectionHeaderBytes) in.fail("truncated section header");
    Section s;
    std::memcpy(s.tag.data(), in.get_bytes(4), 4);
    const std::string name = "section " + std::to_string(sections.size()) + " (" + tag_name(s.tag) + ")";
    s.size = in.get_u32();
    uint32_t checksum = in.get_u32();
    if (s.size > in.remaining())
      throw Error(ErrorCode::kCorrupt, name + ": truncated (declares " + std::to_string(s.size) + " bytes, " +
                                           std::to_string(in.remaining()) + " left)");
    s.payload = in.get_bytes(s.size);
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // fuzzers must reach the decoders behind the checksums
    if (section_checksum(head, s.payload, s.size) != checksum)
      throw Error(ErrorCode::kCorrupt, name + ": checksum mismatch");
#else
    (void)checksum;
    (void)head;
#endif
    sections.push_back(s);
  }
  return sections;
}

}  // namespace cobra
