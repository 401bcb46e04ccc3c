// cobra_cat: join cobra streams of one mesh end to end (the frames of the first, then of the second, ...).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cobra/cobra.hpp"
#include "tool_support.hpp"

using namespace cobra;
using namespace cobra::tools;

int main(int argc, char** argv) {
  CLI::App app{
      "cobra_cat: join cobra streams of one mesh into one: their frames one after the other, segments renumbered,\n"
      "clip tables merged. Streams encoded as ranges along the encoder's windows (cobra_enc --frames) join into the\n"
      "stream a single encode of the whole gives, byte for byte.\n"
      "Exit codes: 0 success, 1 a stream is corrupt, of another mesh, or cannot be read or written, 2 bad usage or\n"
      "output exists (use -f)."};
  std::vector<std::string> inputs;
  std::string output;
  bool force = false, quiet = false;
  app.add_option("INPUTS", inputs, "streams to join, in order ('-' for standard input, once)")->required();
  app.add_option("-o,--output", output, "joined stream, '-' for standard output")->required();
  app.add_flag("-f,--force", force, "overwrite an existing output");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return run_tool("cobra_cat", [&] {
    refuse_to_overwrite(output, force);
    std::vector<std::vector<uint8_t>> streams;
    for (const std::string& path : inputs) streams.push_back(read_input_bytes(path));
    std::vector<uint8_t> joined;
    try {
      joined = join_streams(streams);
    } catch (const Error& e) {  // name the file rather than its position
      std::string message = e.what();
      for (size_t i = 0; i < inputs.size(); ++i) {
        const std::string position = "stream " + std::to_string(i);
        if (message.rfind(position + " ", 0) == 0 || message.rfind(position + ":", 0) == 0)
          message = inputs[i] + message.substr(position.size());
      }
      message = std::string(message);
      const size_t zero = message.find("stream 0's");
      if (zero != std::string::npos) message.replace(zero, 10, inputs[0] + "'s");
      throw Error(e.code(), message);
    }
    write_output_bytes(output, joined);
    if (!quiet) {
      const StreamInfo info = inspect_stream(joined.data(), joined.size());
      std::fprintf(stderr, "%zu streams -> %s: %u frames x %u vertices, %u segments, %zu bytes\n", inputs.size(),
                   output.c_str(), info.frames, info.vertices, info.segments, joined.size());
    }
    return kExitOk;
  });
}
