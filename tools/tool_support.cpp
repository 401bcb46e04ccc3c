#include "tool_support.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <mutex>
#include <thread>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <iterator>

#include "cobra/error.hpp"
#include "cobra/io.hpp"

namespace cobra::tools {

std::string input_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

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

namespace {

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, s);
  return set;
}

std::mutex& output_write_lock() {
  static std::mutex lock;
  return lock;
}

std::atomic<int>& pending_interrupt() {
  static std::atomic<int> signal_number{0};
  return signal_number;
}

[[noreturn]] void die_of(int number) {
  std::signal(number, SIG_DFL);
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  raise(number);
  std::_Exit(128 + number);  // not reached: the signal's default action ends the process
}

// Before any other thread exists: block the signals (threads made later inherit the mask), and let one thread take
// them. It waits for a write in progress, then dies of the signal as the process would have.
void route_interrupts_to_one_thread() {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int number = 0;
    if (sigwait(&set, &number) != 0) return;
    pending_interrupt() = number;
    std::lock_guard<std::mutex> after_the_write(output_write_lock());
    die_of(number);
  }).detach();
}

}  // namespace

DeferInterrupts::DeferInterrupts() { output_write_lock().lock(); }
DeferInterrupts::~DeferInterrupts() { output_write_lock().unlock(); }

void DeferInterrupts::stop_if_interrupted() const {
  if (pending_interrupt() != 0) throw Interrupted{};
}

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(bool quiet) : active_(!quiet && isatty(STDERR_FILENO)), start_(now_seconds()) {}
Progress::~Progress() { done(); }

void Progress::update(const std::string& stage_name, double share) {
  if (!active_) return;
  const double now = now_seconds(), elapsed = now - start_;
  if (now - last_ < 0.1 && share < 1) return;
  last_ = now;
  char line[160];
  if (share > 0.02 && elapsed > 0.5)
    std::snprintf(line, sizeof line, "%s: %3.0f%% (%.1f s, about %.1f s left)", stage_name.c_str(), 100 * share,
                  elapsed, elapsed * (1 - share) / share);
  else
    std::snprintf(line, sizeof line, "%s: %3.0f%% (%.1f s)", stage_name.c_str(), 100 * share, elapsed);
  stage(line);
}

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
  route_interrupts_to_one_thread();
  try {
    return body();
  } catch (const Interrupted&) {
    die_of(pending_interrupt());  // after the unwinding removed what the work had begun to write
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
