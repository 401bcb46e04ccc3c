// cobra_write_bad_streams DIR: writes every hostile stream of bad_streams.cpp to DIR/NAME.cobra and DIR/cases.json,
// which lists per case the category it must be refused with and the one the C library (cobra.h) gives when it opens
// the stream and decodes every frame. The WebAssembly decoder's tests (web/) check their answers against both.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "bad_streams.hpp"
#include "cobra/cobra.h"
#include "cobra/io.hpp"

namespace {

// What the C ABI says of a stream: the status of the first failing call, or of none.
cobra_status c_library_answer(const std::vector<uint8_t>& stream) {
  cobra_decoder* d = nullptr;
  cobra_status s = cobra_decoder_open(stream.data(), stream.size(), &d);
  if (s != COBRA_OK) return s;
  cobra_stream_info info;
  s = cobra_decoder_info(d, &info);
  std::vector<float> frame(size_t(info.vertices) * 3);
  for (uint32_t f = 0; s == COBRA_OK && f < info.frames; ++f)
    s = cobra_decoder_frame(d, f, 0, frame.data(), frame.size());
  cobra_decoder_close(d);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cobra_write_bad_streams DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    nlohmann::json cases = nlohmann::json::array();
    for (const cobra::StreamCase& c : cobra::stream_cases()) {
      const std::vector<uint8_t> stream = c.make();
      const std::string file = std::string(c.name) + ".cobra";
      cobra::write_file_atomically((dir / file).string(), stream);
      cases.push_back({{"name", c.name},
                       {"file", file},
                       {"expected", cobra::error_code_name(c.expected)},
                       {"c_library", cobra_status_name(c_library_answer(stream))}});
    }
    const std::string json = cases.dump(1) + "\n";
    cobra::write_file_atomically((dir / "cases.json").string(), std::vector<uint8_t>(json.begin(), json.end()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cobra_write_bad_streams: %s\n", e.what());
    return 1;
  }
  return 0;
}
