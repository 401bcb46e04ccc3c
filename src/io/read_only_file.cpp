#include "io/read_only_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cobra/error.hpp"

namespace cobra {
namespace {

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

ReadOnlyFile::ReadOnlyFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) io_error(path_, "cannot open for reading");
  struct stat st;
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    errno = err;
    io_error(path_, "cannot stat");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw Error(ErrorCode::kIo, path_ + ": not a regular file");
  }
  size_ = uint64_t(st.st_size);
}

ReadOnlyFile::~ReadOnlyFile() { ::close(fd_); }

size_t ReadOnlyFile::read_some(uint64_t offset, size_t size, uint8_t* out) const {
  size_t done = 0;
  while (done < size) {
    const ssize_t got = ::pread(fd_, out + done, size - done, off_t(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) io_error(path_, "cannot read");
    if (got == 0) break;
    done += size_t(got);
  }
  return done;
}

void ReadOnlyFile::read_exactly(uint64_t offset, size_t size, uint8_t* out) const {
  if (read_some(offset, size, out) != size) throw Error(ErrorCode::kIo, path_ + ": file shrank while being read");
}

}  // namespace cobra
