// A file written under a temporary name beside its target and renamed over it on commit, so readers never see it
// half-written; destroyed uncommitted (an error, an exception), it removes itself.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cobra {

class TemporaryFile {
 public:
  // Throws kIo naming `target` if the temporary cannot be created.
  explicit TemporaryFile(std::string target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  void append(const uint8_t* data, size_t size);
  void append(const std::vector<uint8_t>& bytes) { append(bytes.data(), bytes.size()); }
  // Permissions as a plain create would give, fsync, rename over the target.
  void commit();

 private:
  std::string target_, temp_;
  int fd_ = -1;
};

}  // namespace cobra
