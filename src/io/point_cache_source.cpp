// A PC2 / MDD file as a FrameSource: the header is checked once, then each read is one positioned read (pread), so
// the encoder holds a window of frames, never the file.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "io/point_cache.hpp"

namespace cobra {
namespace {

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, path + ": " + what + ": " + std::strerror(errno));
}

class PointCacheSource final : public FrameSource {
 public:
  explicit PointCacheSource(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) io_error(path, "cannot open");
    struct stat st;
    if (::fstat(fd_, &st) != 0) {
      ::close(fd_);
      io_error(path, "cannot stat");
    }
    uint8_t probe[kPointCacheHeaderProbe];
    const ssize_t got = ::pread(fd_, probe, sizeof probe, 0);
    try {
      if (got < 0) io_error(path, "cannot read");
      const bool mdd = format_from_path(path) == AnimationFormat::kMdd;
      header_ = mdd ? read_mdd_header(probe, size_t(got), uint64_t(st.st_size), path)
                    : read_pc2_header(probe, size_t(got), uint64_t(st.st_size), path);
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
  ~PointCacheSource() override { ::close(fd_); }
  PointCacheSource(const PointCacheSource&) = delete;
  PointCacheSource& operator=(const PointCacheSource&) = delete;

  uint32_t frames() const override { return header_.frames; }
  uint32_t vertices() const override { return header_.vertices; }
  float start_frame() const override { return header_.start_frame; }
  float sample_rate() const override { return header_.sample_rate; }

  void read(uint32_t first, uint32_t count, float* out) override {
    if (uint64_t(first) + count > header_.frames)
      throw Error(ErrorCode::kInvalidArgument, path_ + ": frames " + std::to_string(first) + "+" +
                                                   std::to_string(count) + " beyond " + std::to_string(header_.frames));
    // In chunks through a small buffer: a window of frames is held once (as floats), not twice.
    const size_t values = size_t(count) * header_.vertices * 3;
    const uint64_t offset = header_.positions_offset + uint64_t(first) * header_.vertices * 12;
    for (size_t done = 0; done < values;) {
      const size_t chunk = std::min(kChunkValues, values - done);
      bytes_.resize(chunk * 4);
      read_exactly(bytes_.data(), bytes_.size(), offset + uint64_t(done) * 4);
      decode_positions(header_, bytes_.data(), chunk, out + done);
      done += chunk;
    }
  }

 private:
  static constexpr size_t kChunkValues = size_t(1) << 22;  // 16 MB

  void read_exactly(uint8_t* to, size_t size, uint64_t offset) {
    for (size_t done = 0; done < size;) {
      const ssize_t got = ::pread(fd_, to + done, size - done, off_t(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) io_error(path_, "cannot read");
      if (got == 0) throw Error(ErrorCode::kIo, path_ + ": file shrank while being read");
      done += size_t(got);
    }
  }

  std::string path_;
  int fd_ = -1;
  PointCacheHeader header_;
  std::vector<uint8_t> bytes_;
};

}  // namespace

FrameSource::~FrameSource() = default;

std::unique_ptr<FrameSource> open_point_cache(const std::string& path) {
  const AnimationFormat format = format_from_path(path);
  if (format == AnimationFormat::kObjSequence)
    throw Error(ErrorCode::kInvalidArgument, path + ": not a point cache (.pc2 or .mdd)");
  return std::make_unique<PointCacheSource>(path);
}

}  // namespace cobra
