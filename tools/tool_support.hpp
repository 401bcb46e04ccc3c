// What cobra_enc and cobra_dec share: overwrite policy, stdin/stdout, progress on a terminal, exit codes.
#pragma once
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cobra::tools {

// Exit codes (documented in --help and the README).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // bad input, corrupt stream, I/O error
constexpr int kExitUsage = 2;    // bad command line, or output exists without -f

// Throws a usage error if path exists and force is false ("-" never exists).
void refuse_to_overwrite(const std::string& path, bool force);
// "-" reads standard input.
std::vector<uint8_t> read_input_bytes(const std::string& path);
// "-" writes standard output; otherwise atomically (temporary file beside it, then rename).
void write_output_bytes(const std::string& path, const std::vector<uint8_t>& bytes);

// An option taking one of the names of `names` (any case), shown in --help as NAME1|NAME2|... in the given order
// (CLI11 would print the mapping to the enum's numbers).
template <typename Enum>
CLI::Option* add_enum_option(CLI::App& app, const std::string& flag, Enum& value,
                             const std::vector<std::pair<std::string, Enum>>& names, const std::string& help) {
  std::string shown;
  for (const auto& [name, e] : names) shown += (shown.empty() ? "" : "|") + name;
  // The name becomes the enum's number, which CLI11 then stores.
  CLI::Validator by_name(
      [names, shown](std::string& input) -> std::string {
        const std::string given = CLI::detail::to_lower(input);
        for (const auto& [name, e] : names)
          if (CLI::detail::to_lower(name) == given) {
            input = std::to_string(static_cast<int>(e));
            return "";
          }
        return input + " is not one of " + shown;
      },
      "");
  return app.add_option(flag, value, help)->transform(by_name)->type_name(shown);
}

// A file's name without its folder and extension ("dir/walk.pc2" -> "walk"): the default name of a clip.
std::string input_stem(const std::string& path);

// Holds back SIGINT, SIGTERM, SIGHUP and SIGQUIT for its lifetime: wrapped around writing outputs (temporary file,
// then rename), an interrupted run leaves neither a partial output nor a stray temporary. Only SIGKILL can still
// leave the temporary behind, never a partial output. run_tool blocks those signals in every thread (the encoder's
// worker threads too) and one thread waits for them; it ends the process, after any write in progress.
class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
  // For long work held this way (decoding while writing): throws Interrupted once a signal waits, so the unwinding
  // removes the unfinished output; run_tool then ends the process with the signal.
  void stop_if_interrupted() const;
};
struct Interrupted {};

// A status line on stderr, only when stderr is a terminal and not quiet; cleared by done(). With a share done, it
// shows "stage: 42% (3.1 s, about 4.3 s left)", as zstd does, redrawn at most every tenth of a second.
class Progress {
 public:
  explicit Progress(bool quiet);
  ~Progress();
  void stage(const std::string& text);
  void update(const std::string& stage, double done);
  void done();

 private:
  bool active_;
  bool shown_ = false;
  double start_, last_ = -1;
};

struct UsageError {
  std::string message;
};

// Runs a tool's work, turning UsageError, cobra::Error and other exceptions into a message on stderr prefixed with
// the tool's name, and the documented exit code.
int run_tool(const char* tool, const std::function<int()>& body);

}  // namespace cobra::tools
