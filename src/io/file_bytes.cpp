#include "cobra/io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cobra/error.hpp"
#include "io/temporary_file.hpp"

namespace cobra {

std::vector<uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, path + ": cannot open for reading: " + std::strerror(errno));
  // One read of the whole size where the file has one (a pipe or FIFO is read in chunks to its end).
  std::vector<uint8_t> bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size >= 0) {
    in.seekg(0, std::ios::beg);
    bytes.reserve(size_t(size));
  } else {
    in.clear();  // not seekable
  }
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) bytes.insert(bytes.end(), chunk, chunk + in.gcount());
  if (in.bad()) throw Error(ErrorCode::kIo, path + ": read failed");
  return bytes;
}

void write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  TemporaryFile file(path);
  file.append(bytes);
  file.commit();
}

}  // namespace cobra
