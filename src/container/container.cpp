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

void check_container_prefix(const uint8_t* data, size_t size) {
  if (size < kMagic.size() || std::memcmp(data, kMagic.data(), kMagic.size()) != 0)
    throw Error(ErrorCode::kNotCobra, "not a cobra stream (bad magic)");
  ByteReader in(data + kMagic.size(), size - kMagic.size(), "container");
  uint32_t version = in.get_u32();
  if (version != kFormatVersion)
    throw Error(ErrorCode::kUnsupportedVersion,
                "stream is format version " + std::to_string(version) + "; this decoder reads version " +
                    std::to_string(kFormatVersion) +
                    (version < kFormatVersion ? " (an older stream: decode it with the cobra that wrote it, or re-encode)"
                                              : " (a newer stream: update cobra)"));
}

SectionHeader parse_section_header(const uint8_t* bytes) {
  ByteReader in(bytes, kSectionHeaderBytes, "section header");
  SectionHeader h;
  std::memcpy(h.tag.data(), in.get_bytes(4), 4);
  h.size = in.get_u32();
  h.checksum = in.get_u32();
  return h;
}

void verify_section(const uint8_t* header_bytes, const uint8_t* payload, size_t size, const std::string& name) {
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // fuzzers must reach the decoders behind the checksums
  if (section_checksum(header_bytes, payload, size) != parse_section_header(header_bytes).checksum)
    throw Error(ErrorCode::kCorrupt, name + ": checksum mismatch");
#else
  (void)header_bytes;
  (void)payload;
  (void)size;
  (void)name;
#endif
}

std::vector<Section> read_sections(const uint8_t* data, size_t size) {
  check_container_prefix(data, size);
  ByteReader in(data + kContainerPrefixBytes, size - kContainerPrefixBytes, "container");
  std::vector<Section> sections;
  while (!in.at_end()) {
    if (in.remaining() < kSectionHeaderBytes) in.fail("truncated section header");
    const uint8_t* head = in.get_bytes(kSectionHeaderBytes);
    const SectionHeader header = parse_section_header(head);
    const std::string name = "section " + std::to_string(sections.size()) + " (" + tag_name(header.tag) + ")";
    if (header.size > in.remaining())
      throw Error(ErrorCode::kCorrupt, name + ": truncated (declares " + std::to_string(header.size) + " bytes, " +
                                           std::to_string(in.remaining()) + " left)");
    Section s{header.tag, in.get_bytes(header.size), header.size};
    verify_section(head, s.payload, s.size, name);
    sections.push_back(s);
  }
  return sections;
}

}  // namespace cobra
