// StreamSource over a file (positioned reads, so several sources may share nothing but the path) or over memory.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cobra/error.hpp"
#include "cobra/streaming_decoder.hpp"

namespace cobra {
namespace {

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, path + ": " + what + ": " + std::strerror(errno));
}

void check_range(const StreamSource& source, uint64_t offset, size_t size) {
  if (offset > source.size() || size > source.size() - offset)
    throw Error(ErrorCode::kInvalidArgument, source.name() + ": read of " + std::to_string(size) + " bytes at " +
                                                 std::to_string(offset) + " beyond its " +
                                                 std::to_string(source.size()) + " bytes");
}

class FileStreamSource final : public StreamSource {
 public:
  explicit FileStreamSource(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) io_error(path, "cannot open for reading");
    struct stat st;
    if (::fstat(fd_, &st) != 0) {
      ::close(fd_);
      io_error(path, "cannot stat");
    }
    if (!S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw Error(ErrorCode::kIo, path + ": not a regular file");
    }
    size_ = uint64_t(st.st_size);
  }
  ~FileStreamSource() override { ::close(fd_); }
  FileStreamSource(const FileStreamSource&) = delete;
  FileStreamSource& operator=(const FileStreamSource&) = delete;

  uint64_t size() const override { return size_; }
  std::string name() const override { return path_; }
  void read(uint64_t offset, size_t size, uint8_t* out) override {
    check_range(*this, offset, size);
    for (size_t done = 0; done < size;) {
      const ssize_t got = ::pread(fd_, out + done, size - done, off_t(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) io_error(path_, "cannot read");
      if (got == 0) throw Error(ErrorCode::kIo, path_ + ": file shrank while being read");
      done += size_t(got);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

class MemoryStreamSource final : public StreamSource {
 public:
  MemoryStreamSource(const uint8_t* data, size_t size, std::string name)
      : data_(data), size_(size), name_(std::move(name)) {}
  uint64_t size() const override { return size_; }
  std::string name() const override { return name_; }
  void read(uint64_t offset, size_t size, uint8_t* out) override {
    check_range(*this, offset, size);
    if (size > 0) std::memcpy(out, data_ + offset, size);
  }

 private:
  const uint8_t* data_;
  size_t size_;
  std::string name_;
};

}  // namespace

StreamSource::~StreamSource() = default;

std::unique_ptr<StreamSource> open_stream_file(const std::string& path) {
  return std::make_unique<FileStreamSource>(path);
}

std::unique_ptr<StreamSource> stream_in_memory(const uint8_t* data, size_t size, const std::string& name) {
  return std::make_unique<MemoryStreamSource>(data, size, name);
}

}  // namespace cobra
