// Errors as codes with a name lookup (zstd style); the C++ API throws cobra::Error carrying one.
#pragma once
#include "cobra/export.hpp"
#include <stdexcept>
#include <string>

namespace cobra {

enum class ErrorCode {
  kOk = 0,
  kInvalidArgument,  // caller passed something unusable (bad option, inconsistent arrays)
  kIo,               // a file could not be opened, read or written
  kBadInput,         // an input animation file is malformed
  kNotCobra,         // the bytes do not start with the cobra magic
  kUnsupportedVersion,
  kCorrupt,          // checksum mismatch, truncation, or values that cannot come from an encoder
  kLimit,            // a declared size exceeds the decoder's limits (see DecodeLimits)
  kInternal,         // a bug: an invariant of the codec failed
};

// Stable, lowercase name of a code, e.g. "corrupt".
COBRA_EXPORT const char* error_code_name(ErrorCode code);

class COBRA_EXPORT Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace cobra
