// An open file read with positioned reads (pread): no shared file position, so readers need no locking; errors name
// the path.
#pragma once
#include <cstdint>
#include <string>

namespace cobra {

class ReadOnlyFile {
 public:
  // Throws kIo naming the path if it cannot be opened or is not a regular file.
  explicit ReadOnlyFile(std::string path);
  ~ReadOnlyFile();
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

  const std::string& path() const { return path_; }
  uint64_t size() const { return size_; }
  // Up to `size` bytes at `offset` (fewer at the end of the file); returns how many.
  size_t read_some(uint64_t offset, size_t size, uint8_t* out) const;
  // Exactly `size` bytes at `offset`; throws kIo if the file is shorter now than that (it shrank) or unreadable.
  void read_exactly(uint64_t offset, size_t size, uint8_t* out) const;

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

}  // namespace cobra
