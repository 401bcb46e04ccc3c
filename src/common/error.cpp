#include "cobra/error.hpp"
#include "cobra/version.hpp"

namespace cobra {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return "ok";
    case ErrorCode::kInvalidArgument: return "invalid argument";
    case ErrorCode::kIo: return "i/o error";
    case ErrorCode::kBadInput: return "bad input file";
    case ErrorCode::kNotCobra: return "not a cobra stream";
    case ErrorCode::kUnsupportedVersion: return "unsupported format version";
    case ErrorCode::kCorrupt: return "corrupt stream";
    case ErrorCode::kLimit: return "size limit exceeded";
    case ErrorCode::kInternal: return "internal error";
  }
  return "unknown error";
}

const char* version_string() { return "0.1.0"; }

}  // namespace cobra
