// StreamSource over a file (positioned reads) or over memory.
#include <cstring>

#include "cobra/error.hpp"
#include "cobra/streaming_decoder.hpp"
#include "io/read_only_file.hpp"

namespace cobra {
namespace {

void check_range(const StreamSource& source, uint64_t offset, size_t size) {
  if (offset > source.size() || size > source.size() - offset)
    throw Error(ErrorCode::kInvalidArgument, source.name() + ": read of " + std::to_string(size) + " bytes at " +
                                                 std::to_string(offset) + " beyond its " +
                                                 std::to_string(source.size()) + " bytes");
}

class FileStreamSource final : public StreamSource {
 public:
  explicit FileStreamSource(const std::string& path) : file_(path) {}
  uint64_t size() const override { return file_.size(); }
  std::string name() const override { return file_.path(); }
  void read(uint64_t offset, size_t size, uint8_t* out) override {
    check_range(*this, offset, size);
    file_.read_exactly(offset, size, out);
  }

 private:
  ReadOnlyFile file_;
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
