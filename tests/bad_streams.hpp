// Hostile cobra streams, each with the error category a decoder must refuse it with: a valid stream taken apart into
// sections and put back together with fresh checksums, or damaged byte by byte. Used by the decoder tests here and,
// through cobra_write_bad_streams, by the WebAssembly decoder's tests (web/).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "cobra/error.hpp"

namespace cobra {

struct StreamCase {
  const char* name;
  std::function<std::vector<uint8_t>()> make;
  ErrorCode expected;
  // The StreamingDecoder's answer where it differs (it does not cap the whole output, only one segment's model).
  std::optional<ErrorCode> streaming_expected = std::nullopt;
};

const std::vector<StreamCase>& stream_cases();

}  // namespace cobra
