// A PC2 / MDD file as a FrameSource: the header is checked once, then each read is one positioned read (pread), so
// the encoder holds a window of frames, never the file.
#include <algorithm>
#include <vector>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "io/point_cache.hpp"
#include "io/read_only_file.hpp"

namespace cobra {
namespace {

class PointCacheSource final : public FrameSource {
 public:
  explicit PointCacheSource(const std::string& path) : file_(path) {
    uint8_t probe[kPointCacheHeaderProbe];
    const size_t got = file_.read_some(0, sizeof probe, probe);
    header_ = format_from_path(path) == AnimationFormat::kMdd ? read_mdd_header(probe, got, file_.size(), path)
                                                               : read_pc2_header(probe, got, file_.size(), path);
  }

  uint32_t frames() const override { return header_.frames; }
  uint32_t vertices() const override { return header_.vertices; }
  float start_frame() const override { return header_.start_frame; }
  float sample_rate() const override { return header_.sample_rate; }

  void read(uint32_t first, uint32_t count, float* out) override {
    if (uint64_t(first) + count > header_.frames)
      throw Error(ErrorCode::kInvalidArgument, file_.path() + ": frames " + std::to_string(first) + "+" +
                                                   std::to_string(count) + " beyond " + std::to_string(header_.frames));
    // In chunks through a small buffer: a window of frames is held once (as floats), not twice.
    const size_t values = size_t(count) * header_.vertices * 3;
    const uint64_t offset = header_.positions_offset + uint64_t(first) * header_.vertices * 12;
    for (size_t done = 0; done < values;) {
      const size_t chunk = std::min(kChunkValues, values - done);
      bytes_.resize(chunk * 4);
      file_.read_exactly(offset + uint64_t(done) * 4, bytes_.size(), bytes_.data());
      decode_positions(header_, bytes_.data(), chunk, out + done);
      done += chunk;
    }
  }

 private:
  static constexpr size_t kChunkValues = size_t(1) << 22;  // 16 MB

  ReadOnlyFile file_;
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
