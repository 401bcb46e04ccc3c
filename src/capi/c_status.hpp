// What every C ABI call shares: exceptions turned into a cobra_status and a per-thread message, never across into C.
#pragma once
#include <new>
#include <string>

#include "cobra/cobra.h"
#include "cobra/error.hpp"

namespace cobra::capi {

cobra_status status_of(ErrorCode code);
// Records the message for cobra_last_error() and returns status.
cobra_status fail(cobra_status status, const std::string& message);
const char* last_error_message();
inline cobra_status need(bool ok, const char* what) { return ok ? COBRA_OK : fail(COBRA_ERROR_INVALID_ARGUMENT, what); }

// Runs body, mapping every exception to a status.
template <typename Body>
cobra_status guarded(Body&& body) {
  try {
    return body();
  } catch (const Error& e) {
    return fail(status_of(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return fail(COBRA_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(COBRA_ERROR_INTERNAL, e.what());
  } catch (...) {
    return fail(COBRA_ERROR_INTERNAL, "unknown exception");
  }
}

}  // namespace cobra::capi
