// The C ABI: status codes and messages instead of exceptions, buffer capacities checked, concurrent frame decoding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <thread>

#include "cobra/cobra.h"
#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

struct CStream {
  Animation animation = procedural::make_sheet_animation({9, 7, 20});
  uint8_t* data = nullptr;
  size_t size = 0;
  cobra_encode_report report{};
  explicit CStream(uint32_t clusters = 0) {
    cobra_encode_options options;
    cobra_encode_options_init(&options);
    options.target_kg = 0.2;
    options.clusters = clusters;
    EXPECT_EQ(cobra_encode(animation.positions.data(), animation.frames, animation.vertices,
                           animation.triangles.front().data(), uint32_t(animation.triangles.size()), &options, &data,
                           &size, &report),
              COBRA_OK)
        << cobra_last_error();
  }
  ~CStream() { cobra_free(data); }
};

TEST(CApi, VersionMatchesTheHeader) {
  EXPECT_EQ(cobra_version(), unsigned(COBRA_VERSION_NUMBER));
  EXPECT_STREQ(cobra_version_string(), version_string());
}

TEST(CApi, EncodeDecodeMatchesTheCppApi) {
  CStream s;
  EXPECT_EQ(s.report.bytes, s.size);
  EXPECT_LE(s.report.kg_error, 0.2);
  cobra_decoder* d = nullptr;
  ASSERT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_OK);
  cobra_stream_info info;
  ASSERT_EQ(cobra_decoder_info(d, &info), COBRA_OK);
  EXPECT_EQ(info.frames, s.animation.frames);
  EXPECT_EQ(info.vertices, s.animation.vertices);
  EXPECT_EQ(info.triangles, s.animation.triangles.size());
  std::vector<float> all(size_t(info.frames) * info.vertices * 3);
  ASSERT_EQ(cobra_decoder_frames(d, 0, info.frames, 0, all.data(), all.size()), COBRA_OK);
  Animation cpp = decode(std::vector<uint8_t>(s.data, s.data + s.size));
  EXPECT_EQ(all, cpp.positions);
  std::vector<uint32_t> triangles(size_t(info.triangles) * 3);
  ASSERT_EQ(cobra_decoder_triangles(d, triangles.data(), triangles.size()), COBRA_OK);
  EXPECT_EQ(0, std::memcmp(triangles.data(), cpp.triangles.data(), triangles.size() * 4));
  cobra_segment seg;
  ASSERT_EQ(cobra_decoder_segment(d, 0, &seg), COBRA_OK);
  EXPECT_EQ(seg.frames, info.frames);
  EXPECT_EQ(seg.bases, info.bases);
  cobra_frame_range range{9, 9};
  ASSERT_EQ(cobra_decoder_segment_range(d, 0, &range), COBRA_OK);
  EXPECT_EQ(range.first_frame, seg.first_frame);
  EXPECT_EQ(range.frames, seg.frames);
  EXPECT_EQ(cobra_decoder_segment_range(d, 1, &range), COBRA_ERROR_INVALID_ARGUMENT);
  uint32_t columns = 0;
  ASSERT_EQ(cobra_decoder_preview_columns(d, 0, 2, &columns), COBRA_OK);
  EXPECT_EQ(columns, std::min(2u, seg.bases)) << "a preview's leading columns";
  EXPECT_EQ(cobra_decoder_preview_columns(d, 9, 2, &columns), COBRA_ERROR_INVALID_ARGUMENT);
  // t = B c + m by hand for vertex 3, frame 5, x: the same model the decoder evaluates.
  float x = seg.means[5];
  for (uint32_t i = 0; i < seg.bases; ++i) x += seg.basis[i * 3 * seg.frames + 5] * seg.coefficients[i * info.vertices + 3];
  EXPECT_EQ(x, all[(size_t(5) * info.vertices + 3) * 3]) << "the same floats as the decoder";
  ASSERT_EQ(cobra_decoder_set_threads(d, 2), COBRA_OK);
  std::vector<float> threaded(all.size());
  ASSERT_EQ(cobra_decoder_frames(d, 0, info.frames, 0, threaded.data(), threaded.size()), COBRA_OK);
  EXPECT_EQ(threaded, all);
  cobra_decoder_close(d);
  cobra_decoder* opened_on_two = nullptr;
  ASSERT_EQ(cobra_decoder_open_threads(s.data, s.size, 2, &opened_on_two), COBRA_OK);
  std::fill(threaded.begin(), threaded.end(), 0.0f);
  ASSERT_EQ(cobra_decoder_frames(opened_on_two, 0, info.frames, 0, threaded.data(), threaded.size()), COBRA_OK);
  EXPECT_EQ(threaded, all) << "opened on two threads";
  cobra_decoder_close(opened_on_two);
}

// Each cluster is a model of its own vertices: t = B c + m by hand for each cluster's last vertex gives the decoded
// floats there; a segment without clusters is one cluster of every vertex.
TEST(CApi, ClustersAreEachTheirOwnModel) {
  for (uint32_t asked : {3u, 1u}) {
    CStream s(asked);
    cobra_decoder* d = nullptr;
    ASSERT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_OK);
    const uint32_t V = s.animation.vertices, F = s.animation.frames;
    std::vector<float> all(size_t(F) * V * 3);
    ASSERT_EQ(cobra_decoder_frames(d, 0, F, 0, all.data(), all.size()), COBRA_OK);
    uint32_t count = 0;
    ASSERT_EQ(cobra_decoder_cluster_count(d, 0, &count), COBRA_OK);
    EXPECT_EQ(count, asked);
    uint32_t vertices = 0, bases = 0;
    for (uint32_t k = 0; k < count; ++k) {
      cobra_cluster c;
      ASSERT_EQ(cobra_decoder_cluster(d, 0, k, &c), COBRA_OK);
      vertices += c.vertices;
      bases += c.bases;
      EXPECT_EQ(c.vertex == nullptr, count == 1);
      const uint32_t j = c.vertices - 1, v = c.vertex ? c.vertex[j] : j;
      float x = c.means[5];
      for (uint32_t i = 0; i < c.bases; ++i) x += c.basis[i * 3 * F + 5] * c.coefficients[i * c.vertices + j];
      EXPECT_EQ(x, all[(size_t(5) * V + v) * 3]) << "cluster " << k;
    }
    EXPECT_EQ(vertices, V);
    EXPECT_EQ(bases, s.report.bases) << "the segment's N_B is its clusters'";
    cobra_cluster c;
    EXPECT_EQ(cobra_decoder_cluster(d, 0, count, &c), COBRA_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(cobra_decoder_cluster_count(d, 1, &count), COBRA_ERROR_INVALID_ARGUMENT);
    cobra_decoder_close(d);
  }
}

// Options from a caller built against an older cobra.h (no threads or clusters field) still work; the thread count
// never changes the stream, the cluster count does; a struct that was never initialised is refused.
TEST(CApi, OptionsKeepOlderCallersAndThreadsDoNotChangeTheStream) {
  CStream reference;
  auto encode_with = [&](const cobra_encode_options& options, std::vector<uint8_t>* bytes) {
    uint8_t* data = nullptr;
    size_t size = 0;
    const Animation& a = reference.animation;
    cobra_status status = cobra_encode(a.positions.data(), a.frames, a.vertices, a.triangles.front().data(),
                                       uint32_t(a.triangles.size()), &options, &data, &size, nullptr);
    if (data) bytes->assign(data, data + size);
    cobra_free(data);
    return status;
  };
  cobra_encode_options options;
  cobra_encode_options_init(&options);
  options.target_kg = 0.2;
  std::vector<uint8_t> bytes;
  for (uint32_t threads : {1u, 2u, 3u}) {
    options.threads = threads;
    ASSERT_EQ(encode_with(options, &bytes), COBRA_OK) << cobra_last_error();
    EXPECT_EQ(bytes, std::vector<uint8_t>(reference.data, reference.data + reference.size)) << threads << " threads";
  }
  options.struct_size = offsetof(cobra_encode_options, threads);
  options.threads = options.clusters = 0xdeadbeef;  // beyond an older caller's struct: must not be read
  ASSERT_EQ(encode_with(options, &bytes), COBRA_OK) << cobra_last_error();
  EXPECT_EQ(bytes, std::vector<uint8_t>(reference.data, reference.data + reference.size));
  options.struct_size = 8;
  EXPECT_EQ(encode_with(options, &bytes), COBRA_ERROR_INVALID_ARGUMENT);
  // The clusters field, read when the struct has it.
  cobra_encode_options_init(&options);
  options.target_kg = 0.2;
  options.clusters = 2;
  ASSERT_EQ(encode_with(options, &bytes), COBRA_OK) << cobra_last_error();
  EXPECT_NE(bytes, std::vector<uint8_t>(reference.data, reference.data + reference.size)) << "two clusters";
  options.clusters = 65;
  EXPECT_EQ(encode_with(options, &bytes), COBRA_ERROR_INVALID_ARGUMENT);
}

TEST(CApi, MaxErrorAndSizeTargets) {
  Animation a = procedural::make_sheet_animation({9, 7, 20});
  cobra_encode_options options;
  cobra_encode_options_init(&options);
  options.target_max_error = 1e-3;
  uint8_t* data = nullptr;
  size_t size = 0;
  cobra_encode_report report{};
  ASSERT_EQ(cobra_encode(a.positions.data(), a.frames, a.vertices, a.triangles.front().data(),
                         uint32_t(a.triangles.size()), &options, &data, &size, &report),
            COBRA_OK);
  EXPECT_LE(report.max_error, 1e-3);
  EXPECT_EQ(max_vertex_error(a, decode(std::vector<uint8_t>(data, data + size))), report.max_error);
  cobra_free(data);
  cobra_encode_options_init(&options);
  options.target_bytes = 1200;
  ASSERT_EQ(cobra_encode(a.positions.data(), a.frames, a.vertices, a.triangles.front().data(),
                         uint32_t(a.triangles.size()), &options, &data, &size, nullptr),
            COBRA_OK);
  EXPECT_LE(size, 1200u);
  cobra_free(data);
}

TEST(CApi, PreviewWithFewerBasesIsCoarserButClose) {
  CStream s;
  cobra_decoder* d = nullptr;
  ASSERT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_OK);
  cobra_stream_info info;
  cobra_decoder_info(d, &info);
  ASSERT_GE(info.bases, 2u);
  Animation full = s.animation, preview = s.animation;
  ASSERT_EQ(cobra_decoder_frames(d, 0, info.frames, 0, full.positions.data(), full.positions.size()), COBRA_OK);
  ASSERT_EQ(cobra_decoder_frames(d, 0, info.frames, 1, preview.positions.data(), preview.positions.size()), COBRA_OK);
  EXPECT_GT(kg_error(s.animation, preview), kg_error(s.animation, full));
  cobra_decoder_close(d);
}

TEST(CApi, ErrorsAreStatusesWithMessages) {
  cobra_decoder* d = reinterpret_cast<cobra_decoder*>(1);
  const uint8_t junk[] = {1, 2, 3, 4};
  EXPECT_EQ(cobra_decoder_open(junk, sizeof junk, &d), COBRA_ERROR_NOT_COBRA);
  EXPECT_EQ(d, nullptr);
  EXPECT_NE(std::string(cobra_last_error()).find("magic"), std::string::npos) << cobra_last_error();
  EXPECT_STREQ(cobra_status_name(COBRA_ERROR_CORRUPT), "corrupt stream");
  EXPECT_EQ(cobra_decoder_open_file("/nonexistent/x.cobra", &d), COBRA_ERROR_IO);
  EXPECT_NE(std::string(cobra_last_error()).find("/nonexistent/x.cobra"), std::string::npos);
  EXPECT_EQ(cobra_decoder_open(nullptr, 10, &d), COBRA_ERROR_INVALID_ARGUMENT);

  CStream s;
  s.data[s.size / 2] ^= 4;
  EXPECT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_ERROR_CORRUPT);
  s.data[s.size / 2] ^= 4;
  ASSERT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_OK);
  std::vector<float> small(10);
  EXPECT_EQ(cobra_decoder_frame(d, 0, 0, small.data(), small.size()), COBRA_ERROR_INVALID_ARGUMENT);
  std::vector<float> frame(size_t(s.animation.vertices) * 3);
  EXPECT_EQ(cobra_decoder_frame(d, s.animation.frames, 0, frame.data(), frame.size()), COBRA_ERROR_INVALID_ARGUMENT);
  uint32_t one[3];
  EXPECT_EQ(cobra_decoder_triangles(d, one, 3), COBRA_ERROR_INVALID_ARGUMENT);
  cobra_segment seg;
  EXPECT_EQ(cobra_decoder_segment(d, 1, &seg), COBRA_ERROR_INVALID_ARGUMENT);
  cobra_decoder_close(d);

  float nan_positions[9] = {0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  uint32_t tri[3] = {0, 1, 2};
  uint8_t* out = nullptr;
  size_t size = 0;
  EXPECT_EQ(cobra_encode(nan_positions, 1, 3, tri, 1, nullptr, &out, &size, nullptr), COBRA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(out, nullptr);
  cobra_encode_options raw{};
  EXPECT_EQ(cobra_encode(nan_positions, 1, 3, tri, 1, &raw, &out, &size, nullptr), COBRA_ERROR_INVALID_ARGUMENT)
      << "options not initialised";
}

TEST(CApi, FramesDecodeConcurrentlyFromOneDecoder) {
  CStream s;
  cobra_decoder* d = nullptr;
  ASSERT_EQ(cobra_decoder_open(s.data, s.size, &d), COBRA_OK);
  const size_t per_frame = size_t(s.animation.vertices) * 3;
  std::vector<float> serial(per_frame * s.animation.frames), parallel(serial.size());
  ASSERT_EQ(cobra_decoder_frames(d, 0, s.animation.frames, 0, serial.data(), serial.size()), COBRA_OK);
  std::vector<std::thread> threads;
  for (uint32_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (uint32_t f = t; f < s.animation.frames; f += 4)
        cobra_decoder_frame(d, f, 0, parallel.data() + f * per_frame, per_frame);
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(parallel, serial);
  cobra_decoder_close(d);
}

}  // namespace
}  // namespace cobra
