#include "tool_support.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>

#include "cobra/error.hpp"
#include "cobra/io.hpp"

namespace cobra::tools {

void refuse_to_overwrite(const std::string& path, bool force) {
  if (path != "-" && !force && std::filesystem::exists(path))
    throw UsageError{path + ": already exists; use -f to overwrite"};
}

std::vector<uint8_t> read_input_bytes(const std::string& path) {
  if (path != "-") return read_file_bytes(path);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return bytes;
}

void write_output_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  if (path != "-") {
    DeferInterrupts hold;
    write_file_atomically(path, bytes);
    return;
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
    throw Error(ErrorCode::kIo, "standard output: write failed");
}

DeferInterrupts::DeferInterrupts() {
  sigset_t block;
  sigemptyset(&block);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, s);
  sigprocmask(SIG_BLOCK, &block, &previous_);
}

DeferInterrupts::~DeferInterrupts() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }

Progress::Progress(bool quiet) : active_(!quiet && isatty(STDERR_FILENO)) {}
Progress::~Progress() { done(); }

void Progress::stage(const std::string& text) {
  if (!active_) return;
  std::fprintf(stderr, "\r\033[K%s", text.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void Progress::done() {
  if (!shown_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

int run_tool(const char* tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.message.c_str());
    return kExitUsage;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s: %s\n", tool, error_code_name(e.code()), e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return kExitFailure;
  }
}

}  // namespace cobra::tools
