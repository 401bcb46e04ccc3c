#include "container/container.hpp"

#include <algorithm>
#include <cstring>

#include "common/checksum.hpp"

namespace cobra {
namespace {

// Over the tag, the length as written and the payload.
uint32_t section_checksum(const uint8_t* tag_and_length, size_t tag_and_length_bytes, const uint8_t* payload,
                          size_t size) {
  std::vector<uint8_t> bytes(tag_and_length, tag_and_length + tag_and_length_bytes);
  bytes.insert(bytes.end(), payload, payload + size);
  return checksum32(bytes.data(), bytes.size());
}

}  // namespace

ContainerWriter::ContainerWriter() {
  // Byte by byte: GCC 12's -Wstringop-overflow misreads a range insert into the empty buffer here.
  for (uint8_t b : kMagic) out_.put_u8(b);
  out_.put_u8(uint8_t(kFormatVersion));
}

void ContainerWriter::add(const SectionTag& tag, const std::vector<uint8_t>& payload) {
  if (payload.size() > UINT32_MAX) throw Error(ErrorCode::kLimit, "section " + tag_name(tag) + " exceeds 4 GiB");
  ByteWriter head;
  head.put_bytes(reinterpret_cast<const uint8_t*>(tag.data()), 4);
  head.put_varint(payload.size());
  const uint32_t checksum = section_checksum(head.bytes().data(), head.size(), payload.data(), payload.size());
  out_.put_bytes(head.bytes());
  out_.put_u32(checksum);
  out_.put_bytes(payload);
}

size_t section_header_bytes(size_t size) {
  size_t length_bytes = 1;
  while (size >>= 7) ++length_bytes;
  return 4 + length_bytes + 4;
}

void check_container_prefix(const uint8_t* data, size_t size) {
  if (size < kMagic.size() || std::memcmp(data, kMagic.data(), kMagic.size()) != 0)
    throw Error(ErrorCode::kNotCobra, "not a cobra stream (bad magic)");
  ByteReader in(data + kMagic.size(), size - kMagic.size(), "container");
  const uint32_t version = in.get_u8();
  if (version != kFormatVersion)
    throw Error(ErrorCode::kUnsupportedVersion,
                "stream is format version " + std::to_string(version) + "; this decoder reads version " +
                    std::to_string(kFormatVersion) +
                    (version < kFormatVersion ? " (an older stream: decode it with the cobra that wrote it, or re-encode)"
                                              : " (a newer stream: update cobra)"));
}

SectionHeader parse_section_header(const uint8_t* bytes, size_t available, const std::string& name) {
  ByteReader in(bytes, std::min(available, kMaxSectionHeaderBytes), name + " header");
  SectionHeader h;
  if (in.remaining() < 4 + 1 + 4) in.fail("truncated");
  std::memcpy(h.tag.data(), in.get_bytes(4), 4);
  const uint64_t size = in.get_varint();
  if (size > UINT32_MAX) in.fail("declares " + std::to_string(size) + " bytes, above 4 GiB");
  h.size = uint32_t(size);
  h.checksum = in.get_u32();
  h.header_bytes = in.position();
  return h;
}

void verify_section(const SectionHeader& header, const uint8_t* header_bytes, const uint8_t* payload,
                    const std::string& name) {
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // fuzzers must reach the decoders behind the checksums
  if (section_checksum(header_bytes, header.header_bytes - 4, payload, header.size) != header.checksum)
    throw Error(ErrorCode::kCorrupt, name + ": checksum mismatch");
#else
  (void)header;
  (void)header_bytes;
  (void)payload;
  (void)name;
#endif
}

std::vector<Section> read_sections(const uint8_t* data, size_t size) {
  check_container_prefix(data, size);
  ByteReader in(data + kContainerPrefixBytes, size - kContainerPrefixBytes, "container");
  std::vector<Section> sections;
  while (!in.at_end()) {
    const uint8_t* head = in.cursor();
    const SectionHeader header =
        parse_section_header(head, in.remaining(), "container: section " + std::to_string(sections.size()));
    in.get_bytes(header.header_bytes);
    const std::string name = "section " + std::to_string(sections.size()) + " (" + tag_name(header.tag) + ")";
    if (header.size > in.remaining())
      throw Error(ErrorCode::kCorrupt, name + ": truncated (declares " + std::to_string(header.size) + " bytes, " +
                                           std::to_string(in.remaining()) + " left)");
    Section s{header.tag, in.get_bytes(header.size), header.size};
    verify_section(header, head, s.payload, name);
    sections.push_back(s);
  }
  return sections;
}

}  // namespace cobra
