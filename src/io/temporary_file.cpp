#include "io/temporary_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "cobra/error.hpp"

namespace cobra {

TemporaryFile::TemporaryFile(std::string target) : target_(std::move(target)), temp_(target_ + ".tmpXXXXXX") {
  fd_ = mkstemp(temp_.data());
  if (fd_ < 0)
    throw Error(ErrorCode::kIo, target_ + ": cannot create a temporary file beside it: " + std::strerror(errno));
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temp_.c_str());
  }
}

void TemporaryFile::append(const uint8_t* data, size_t size) {
  for (size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(ErrorCode::kIo, target_ + ": write failed: " + std::strerror(errno));
    done += size_t(n);
  }
}

void TemporaryFile::commit() {
  // mkstemp creates 0600; give the file the permissions a plain create would.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd_, 0666 & ~mask);
  const bool synced = ::fsync(fd_) == 0;
  const int sync_error = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) {
    ::unlink(temp_.c_str());
    throw Error(ErrorCode::kIo, target_ + ": write failed: " + std::strerror(synced ? errno : sync_error));
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    throw Error(ErrorCode::kIo, target_ + ": cannot rename the temporary file into place: " + std::strerror(err));
  }
}

}  // namespace cobra
