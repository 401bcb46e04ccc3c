// Status codes, their names and the per-thread message: the calls of the C ABI that neither encode nor decode.
#include "capi/c_status.hpp"

#include <cstdlib>

#include "cobra/version.hpp"

namespace cobra::capi {
namespace {
thread_local std::string last_error;
}  // namespace

cobra_status status_of(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return COBRA_OK;
    case ErrorCode::kInvalidArgument: return COBRA_ERROR_INVALID_ARGUMENT;
    case ErrorCode::kIo: return COBRA_ERROR_IO;
    case ErrorCode::kBadInput: return COBRA_ERROR_BAD_INPUT;
    case ErrorCode::kNotCobra: return COBRA_ERROR_NOT_COBRA;
    case ErrorCode::kUnsupportedVersion: return COBRA_ERROR_UNSUPPORTED_VERSION;
    case ErrorCode::kCorrupt: return COBRA_ERROR_CORRUPT;
    case ErrorCode::kLimit: return COBRA_ERROR_LIMIT;
    case ErrorCode::kInternal: return COBRA_ERROR_INTERNAL;
  }
  return COBRA_ERROR_INTERNAL;
}

cobra_status fail(cobra_status status, const std::string& message) {
  last_error = message;
  return status;
}

const char* last_error_message() { return last_error.c_str(); }

}  // namespace cobra::capi

extern "C" {

unsigned cobra_version(void) { return COBRA_VERSION_NUMBER; }
const char* cobra_version_string(void) { return cobra::version_string(); }

const char* cobra_status_name(cobra_status status) {
  switch (status) {
    case COBRA_OK: return "ok";
    case COBRA_ERROR_OUT_OF_MEMORY: return "out of memory";
    default:
      if (status > COBRA_OK && status <= COBRA_ERROR_INTERNAL) return cobra::error_code_name(cobra::ErrorCode(status));
      return "unknown status";
  }
}

const char* cobra_last_error(void) { return cobra::capi::last_error_message(); }
void cobra_free(void* pointer) { std::free(pointer); }

}  // extern "C"
