// The codec end to end on synthetic animations: container, closed loop, bit-exact decoding, corruption.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "cobra/cobra.hpp"
#include "codec/segment_model.hpp"
#include "procedural_animation.hpp"

namespace cobra {
namespace {

struct Encoded {
  Animation original;
  std::vector<uint8_t> stream;
  EncodeReport report;
};

Encoded encode_sheet(const procedural::SheetOptions& sheet, EncodeOptions options = EncodeOptions()) {
  Encoded e;
  e.original = procedural::make_sheet_animation(sheet);
  e.stream = encode(e.original, options, &e.report);
  return e;
}

TEST(Codec, DecoderReproducesTheEncodersReconstructionExactly) {
  Encoded e = encode_sheet({});
  Animation decoded = decode(e.stream);
  // The encoder measured its own reconstruction; the decoder must produce the very same floats.
  EXPECT_EQ(kg_error(e.original, decoded), e.report.kg_error);
  EXPECT_EQ(max_vertex_error(e.original, decoded), e.report.max_error);
  EXPECT_EQ(decoded.triangles, Decoder(e.stream).triangles());
}

// Indices beyond int16 (a fine coefficient step) are held as floats; the decoder must still reproduce the encoder
// and decode any frame alone to the same floats, and hand out the same coefficients to renderers.
TEST(Codec, CoefficientIndicesBeyondInt16DecodeExactly) {
  EncodeOptions o;
  o.bases = 4;
  o.coefficient_step = 2e-6;
  o.basis_step = 1e-4;
  Encoded e = encode_sheet({12, 10, 30}, o);
  Decoder d(e.stream);
  const Decoder::Segment s = d.segment(0);
  float largest = 0;
  for (size_t k = 0; k < size_t(s.bases) * d.vertices(); ++k) largest = std::max(largest, std::fabs(s.coefficients[k]));
  ASSERT_GT(largest, 32767.0f) << "the test needs indices beyond int16";
  const Animation all = d.decode_all();
  EXPECT_EQ(kg_error(e.original, all), e.report.kg_error);
  std::vector<float> frame(size_t(d.vertices()) * 3);
  for (uint32_t f : {0u, 17u, 29u}) {
    d.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.vertex(f, 0))) << "frame " << f;
  }
}

// Segment() hands out float coefficients equal to the integer indices whichever storage the decoder chose, and a
// renderer evaluating t = B c + m from them gets the decoder's floats.
TEST(Codec, SegmentViewEvaluatesToTheDecodedFrames) {
  Encoded e = encode_sheet({12, 10, 30});
  Decoder d(e.stream);
  const Decoder::Segment s = d.segment(0);
  const Animation all = d.decode_all();
  const uint32_t V = d.vertices();
  for (uint32_t f : {0u, 13u}) {
    for (uint32_t v : {0u, V / 2, V - 1})
      for (uint32_t k = 0; k < 3; ++k) {
        const size_t row = size_t(k) * s.frames + f;
        float value = s.means[row];
        for (uint32_t i = 0; i < s.bases; ++i) value += s.basis[i * 3 * size_t(s.frames) + row] * s.coefficients[i * V + v];
        EXPECT_EQ(value, all.vertex(f, v)[k]) << "frame " << f << " vertex " << v << " axis " << k;
      }
  }
  for (size_t k = 0; k < size_t(s.bases) * V; ++k) ASSERT_EQ(s.coefficients[k], std::nearbyint(s.coefficients[k]));
  EXPECT_EQ(d.segment(0).coefficients, s.coefficients) << "the same view on every call";
}

// The two coefficient storages, every path of the kernel (one frame, a few, 12-row groups plus a remainder, a
// partial vertex block, fewer bases): the same floats.
TEST(SegmentModel, Int16AndFloatStorageReconstructTheSameFloats) {
  const uint32_t frames = 17, vertices = 613, bases = 9;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::MatrixXd basis(3 * frames, bases);
  for (Eigen::Index k = 0; k < basis.size(); ++k) basis.data()[k] = unit(rng);
  Eigen::VectorXd means(3 * frames);
  for (Eigen::Index k = 0; k < means.size(); ++k) means[k] = 10 * unit(rng);
  std::vector<int32_t> indices(size_t(vertices) * bases);
  for (int32_t& q : indices) q = int32_t(std::lround(30000 * unit(rng)));
  const SegmentModel narrow = make_segment_model(0, frames, basis, means, indices.data(), vertices, 1e-3);
  const SegmentModel wide =
      make_segment_model(0, frames, basis, means, indices.data(), vertices, 1e-3, CoefficientStorage::kWide);
  ASSERT_FALSE(narrow.narrow_coefficients.empty());
  ASSERT_FALSE(wide.wide_coefficients.empty());
  for (uint32_t count : {1u, 2u, 5u, frames})
    for (Eigen::Index used : {Eigen::Index(bases), Eigen::Index(4)})
      for (int threads : {1, 2}) {
        std::vector<float> a(size_t(count) * vertices * 3), b(a.size());
        reconstruct_frames(narrow, frames - count, count, used, a.data(), threads);
        reconstruct_frames(wide, frames - count, count, used, b.data(), 1);
        EXPECT_EQ(a, b) << count << " frames, " << used << " bases, " << threads << " threads";
      }
}

TEST(Codec, MeetsTheTargetKg) {
  for (double target : {1.0, 0.3, 0.1}) {
    EncodeOptions o;
    o.target_kg = target;
    Encoded e = encode_sheet({16, 12, 40}, o);
    EXPECT_LE(e.report.kg_error, target);
    EXPECT_GT(e.report.kg_error, target * 0.3) << "far below the target wastes bits";
  }
}

TEST(Codec, FinerSettingsCostMoreAndErrLess) {
  EncodeOptions coarse, fine;
  coarse.target_kg = 1.0;
  fine.target_kg = 0.05;
  Encoded a = encode_sheet({16, 12, 40}, coarse), b = encode_sheet({16, 12, 40}, fine);
  EXPECT_LT(a.stream.size(), b.stream.size());
  EXPECT_GT(a.report.kg_error, b.report.kg_error);
}

TEST(Codec, ExplicitKnobsAreObeyed) {
  EncodeOptions o;
  o.bases = 3;
  o.coefficient_step = 1e-3;
  o.basis_step = 1e-3;
  Encoded e = encode_sheet({}, o);
  EXPECT_EQ(e.report.bases, 3u);
  EXPECT_EQ(e.report.coefficient_step, double(1e-3f));  // as COEF stores it, in float32
  EXPECT_EQ(e.report.basis_step, 1e-3);
  EXPECT_EQ(Decoder(e.stream).bases(), 3u);
}

TEST(Codec, EveryVertexAndTriangleComesBackOnAMessyAsset) {
  procedural::SheetOptions sheet;
  sheet.components = 3, sheet.unreferenced = 5, sheet.degenerate = 2, sheet.bow_tie = true;
  sheet.shuffle_vertices = true;
  Encoded e = encode_sheet(sheet);
  Animation d = decode(e.stream);
  ASSERT_EQ(d.vertices, e.original.vertices);
  ASSERT_EQ(d.frames, e.original.frames);
  EXPECT_EQ(canonical_triangles(d.triangles), canonical_triangles(e.original.triangles));
  // Input order: each decoded vertex is near its own original position (the unreferenced ones too).
  EXPECT_LT(max_vertex_error(e.original, d), 0.05 * bounding_box_diagonal(e.original));
  EXPECT_LE(kg_error(e.original, d), EncodeOptions().target_kg);
}

TEST(Codec, RawFloatBasisRoundTripsAndCostsMore) {
  EncodeOptions raw;
  raw.basis_coding = BasisCoding::kFloat32;
  Encoded cobra_basis = encode_sheet({16, 12, 40}), float_basis = encode_sheet({16, 12, 40}, raw);
  EXPECT_LE(float_basis.report.kg_error, raw.target_kg);
  EXPECT_EQ(kg_error(float_basis.original, decode(float_basis.stream)), float_basis.report.kg_error);
  EXPECT_GT(float_basis.report.section_bytes["basis"], 2 * cobra_basis.report.section_bytes["basis"]);
  raw.basis_coding = BasisCoding::kFloat64;
  Encoded double_basis = encode_sheet({16, 12, 40}, raw);
  EXPECT_EQ(kg_error(double_basis.original, decode(double_basis.stream)), double_basis.report.kg_error);
}

// The paper's comparison basis coders go through rate control and the decoder like COBRA itself.
// The refits by size: 16 on the smallest segments, 2 from 2^19 samples up, in between in inverse proportion; the
// count used is reported per segment, and an explicit count is obeyed.
TEST(Codec, BasisRefitsFollowTheSegmentsSize) {
  EXPECT_EQ(basis_refits_for_size(22, 290), kMaxBasisRefits);  // fox_walk: 19,140 samples
  EXPECT_EQ(basis_refits_for_size(103, 290), 11u);              // fox_survey: 89,610
  EXPECT_EQ(basis_refits_for_size(35, 1003), 9u);               // g3d_thor_attacking: 105,315
  EXPECT_EQ(basis_refits_for_size(59, 3273), 2u);               // cesiumman: 579,321
  EXPECT_EQ(basis_refits_for_size(1u << 20, 1u << 20), 2u);
  EXPECT_EQ(basis_refits_for_size(0, 0), kMaxBasisRefits);
  Encoded by_size = encode_sheet({6, 5, 8});
  ASSERT_EQ(by_size.report.segments.size(), 1u);
  EXPECT_EQ(by_size.report.segments[0].basis_refits, kMaxBasisRefits);
  EncodeOptions three;
  three.basis_refits = 3;
  EXPECT_EQ(encode_sheet({6, 5, 8}, three).report.segments[0].basis_refits, 3u);
}

TEST(Codec, EveryBasisQuantisationAndPredictionRoundTrips) {
  for (BasisQuantisation q : {BasisQuantisation::kCobra, BasisQuantisation::kCobraExact, BasisQuantisation::kUniform,
                              BasisQuantisation::kInverseEigenvalue})
    for (BasisPrediction p : {BasisPrediction::kCobra, BasisPrediction::kPhysical2, BasisPrediction::kLpc3,
                              BasisPrediction::kNone}) {
      EncodeOptions o;
      o.basis_quantisation = q;
      o.basis_prediction = p;
      Encoded e = encode_sheet({14, 10, 30}, o);
      EXPECT_LE(e.report.kg_error, o.target_kg);
      EXPECT_EQ(kg_error(e.original, decode(e.stream)), e.report.kg_error) << int(q) << " " << int(p);
    }
}

TEST(Codec, SingleFrameDecodeEqualsTheFullDecode) {
  Encoded e = encode_sheet({});
  Decoder decoder(e.stream);
  Animation all = decoder.decode_all();
  std::vector<float> frame(size_t(decoder.vertices()) * 3);
  for (uint32_t f : {0u, 7u, decoder.frames() - 1}) {
    decoder.decode_frame(f, frame.data());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), all.positions.begin() + size_t(f) * frame.size())) << f;
  }
  EXPECT_THROW(decoder.decode_frame(decoder.frames(), frame.data()), Error);
}

TEST(Codec, OneFrameAndOneVertexAnimations) {
  Encoded one_frame = encode_sheet({5, 5, 1});
  EXPECT_EQ(decode(one_frame.stream).frames, 1u);
  EXPECT_LE(one_frame.report.kg_error, EncodeOptions().target_kg);
  Animation dot;
  dot.frames = 4;
  dot.vertices = 1;
  dot.positions = {0, 0, 0, 1, 0, 0, 2, 1, 0, 3, 1, 1};
  Animation back = decode(encode(dot, EncodeOptions()));
  EXPECT_EQ(back.vertices, 1u);
  EXPECT_LT(max_vertex_error(dot, back), 0.1);
}

TEST(Codec, SingleVertexWithLargeMotionEncodes) {
  // Found by the round-trip fuzzer: no spread means an absolute error budget, and the steps it implied were finer
  // than the coders' integer range. Chosen steps are now floored at 2^-26 of the values' magnitude.
  Animation dot;
  dot.frames = 9;
  dot.vertices = 1;
  for (uint32_t f = 0; f < dot.frames; ++f)
    for (float v : {6.5f - f, -0.06f * f * f, 8.0f * (f % 2)}) dot.positions.push_back(v);
  EncodeReport r;
  Animation back = decode(encode(dot, EncodeOptions(), &r));
  EXPECT_LT(max_vertex_error(dot, back), 1e-4);
}

TEST(Codec, SingleVertexOfSixteenthsEncodes) {
  // The fuzzer's regression input "large-symbols-slow-rans": one vertex (so every coefficient is zero and the closed
  // loop fits only the means' quantisation error), positions in sixteenths. The coefficient step was floored at
  // 2^-26 of the (zero) coefficients only, and the means' error overflowed the index range.
  const int8_t bytes[] = {1, 0, 0x30, 0x60, 0, 0, 0, 0, 0, 0x10, 0, -2, 0, 0x10, 0, 0x10, 0x10, 0};
  Animation dot;
  dot.frames = 10;
  dot.vertices = 1;
  for (size_t i = 0; i < size_t(dot.frames) * 3; ++i) dot.positions.push_back(float(bytes[i % sizeof bytes]) / 16.0f);
  EncodeOptions o;
  o.target_kg = 0.5;
  EncodeReport r;
  Animation back = decode(encode(dot, o, &r));
  EXPECT_LT(max_vertex_error(dot, back), 1e-4);
}

TEST(Codec, StaticAnimationEncodes) {
  Animation a = procedural::make_sheet_animation({6, 6, 10});
  for (uint32_t f = 1; f < a.frames; ++f)
    std::copy_n(a.positions.begin(), size_t(a.vertices) * 3, a.positions.begin() + size_t(f) * a.vertices * 3);
  EncodeReport r;
  Animation back = decode(encode(a, EncodeOptions(), &r));
  EXPECT_LE(r.kg_error, EncodeOptions().target_kg);
  EXPECT_EQ(kg_error(a, back), r.kg_error);
}

TEST(Codec, InvalidInputIsRefused) {
  Animation a = procedural::make_sheet_animation({4, 4, 3});
  a.positions[5] = INFINITY;
  EXPECT_THROW(encode(a, EncodeOptions()), Error);
  EncodeOptions bad;
  bad.target_kg = -1;
  EXPECT_THROW(encode(procedural::make_sheet_animation({4, 4, 3}), bad), Error);
}

TEST(Container, EverySingleBitFlipIsDetected) {
  Encoded e = encode_sheet({6, 5, 8});
  size_t undetected = 0;
  for (size_t bit = 0; bit < e.stream.size() * 8; ++bit) {
    std::vector<uint8_t> damaged = e.stream;
    damaged[bit / 8] ^= uint8_t(1u << (bit % 8));
    try {
      Decoder d(damaged);
      ++undetected;
    } catch (const Error& err) {
      EXPECT_NE(err.code(), ErrorCode::kInternal) << err.what();
    }
  }
  EXPECT_EQ(undetected, 0u);
  std::printf("single-bit flips: %zu of %zu detected over a %zu-byte stream\n", e.stream.size() * 8 - undetected,
              e.stream.size() * 8, e.stream.size());
}

TEST(Container, EveryTruncationIsDetected) {
  Encoded e = encode_sheet({6, 5, 8});
  for (size_t size = 0; size < e.stream.size(); ++size) {
    std::vector<uint8_t> cut(e.stream.begin(), e.stream.begin() + long(size));
    EXPECT_THROW(Decoder{cut}, Error) << size;
  }
}

TEST(Container, WrongMagicAndVersionHaveTheirOwnCodes) {
  Encoded e = encode_sheet({4, 4, 3});
  std::vector<uint8_t> s = e.stream;
  s[1] = 'X';
  try {
    Decoder{s};
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kNotCobra);
  }
  s = e.stream;
  s[8] = 99;
  try {
    Decoder{s};
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kUnsupportedVersion);
  }
}

TEST(Container, AbsurdDeclaredSizesHitTheLimitsFirst) {
  Encoded e = encode_sheet({4, 4, 3});
  DecodeLimits tight;
  tight.max_vertices = 10;
  try {
    Decoder(e.stream, tight);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kLimit);
  }
}

TEST(Errors, EveryCodeHasAName) {
  for (ErrorCode c : {ErrorCode::kOk, ErrorCode::kInvalidArgument, ErrorCode::kIo, ErrorCode::kBadInput,
                      ErrorCode::kNotCobra, ErrorCode::kUnsupportedVersion, ErrorCode::kCorrupt, ErrorCode::kLimit,
                      ErrorCode::kInternal})
    EXPECT_STRNE(error_code_name(c), "unknown error");
}

// Seam copies (exporters split vertices along UV seams: the same trajectory twice): a sheet and an exact copy of it
// laid on top, as another component of twice the vertices, costs little more than the sheet alone, and every copy
// decodes to exactly its original's positions.
TEST(Codec, SeamCopiesOfVerticesCostLittle) {
  const Animation sheet = procedural::make_sheet_animation({16, 12, 30});
  Animation doubled = sheet;
  const uint32_t v_count = sheet.vertices;
  doubled.vertices = 2 * v_count;
  doubled.positions.clear();
  for (uint32_t f = 0; f < sheet.frames; ++f)
    for (int copy = 0; copy < 2; ++copy)
      doubled.positions.insert(doubled.positions.end(), sheet.vertex(f, 0), sheet.vertex(f, 0) + 3 * v_count);
  for (const Triangle& t : sheet.triangles) doubled.triangles.push_back({t[0] + v_count, t[1] + v_count, t[2] + v_count});
  EncodeOptions o;
  o.bases = 8;
  o.coefficient_step = 1e-3;
  o.basis_step = 1e-3;
  const std::vector<uint8_t> single = encode(sheet, o), twice = encode(doubled, o);
  EXPECT_LT(double(twice.size()), 1.25 * double(single.size())) << single.size();
  const Animation back = decode(twice);
  for (uint32_t f = 0; f < back.frames; ++f)
    ASSERT_TRUE(std::equal(back.vertex(f, 0), back.vertex(f, 0) + 3 * v_count, back.vertex(f, v_count))) << f;
}

}  // namespace
}  // namespace cobra
