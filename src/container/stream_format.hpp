// The container's constants, shared by writer and reader. See docs/FORMAT.md.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace cobra {

// PNG-style magic: the high byte and CR LF / LF catch 7-bit and text-mode transfers.
constexpr std::array<uint8_t, 8> kMagic = {0x89, 'C', 'B', 'R', '\r', '\n', 0x1a, '\n'};
// 2: coefficients range coded with adaptive contexts, fitted-weight predictors, lanes.
// 3: the vertex map coded by candidates and ranks, and the basis residuals in classes, with adaptive contexts; twin
//    vertices in COEF.
// 4: the fitted weights solved on a schedule (every index below 16, then ever more sparsely), a coefficient lane per
//    2^17 coefficients.
// 5: the twin map's sources found over the mesh (candidates across seams, else a rank among the sources so far);
//    with twins, predictions across the seams they weld; the traversal most constrained first (older streams are
//    refused).
// 6: vertex clusters per segment (labels in BASE), each with its own basis and coefficients in BASE and COEF.
// 7: a cluster's traversal walks the whole mesh's half-edges, the faces outside it taken for holes, instead of a
//    half-edge mesh built of its own triangles (the decoder builds one half-edge mesh, not one per cluster).
// 8: framing trimmed for short clips: the version in one byte, section lengths as varints, HEAD's defaults and
//    the last segment's length implied, BASE's constants in float32 and its predictor orders in 2 bits, COEF's step
//    in float32 and its basis and lane counts implied, Draco's constant header prefix left out, range coders
//    without LZMA's zero first byte and with a one-byte flush; the residual contexts of COEF and BASE primed by a
//    geometric model of their class.
constexpr uint32_t kFormatVersion = 8;
// Bytes before the first section: the magic, then the version as u8 (versions up to 7 had a u32, whose low byte
// is at the same place, so that their streams are still recognised and refused by name).
constexpr size_t kContainerPrefixBytes = kMagic.size() + 1;

using SectionTag = std::array<char, 4>;
constexpr SectionTag kHeaderTag = {'H', 'E', 'A', 'D'};
constexpr SectionTag kConnectivityTag = {'C', 'O', 'N', 'N'};
constexpr SectionTag kBasisTag = {'B', 'A', 'S', 'E'};         // one per temporal segment
constexpr SectionTag kCoefficientsTag = {'C', 'O', 'E', 'F'};  // one per temporal segment
constexpr SectionTag kClipsTag = {'c', 'l', 'i', 'p'};         // optional: the clip table
constexpr SectionTag kAttributesTag = {'a', 't', 't', 'r'};    // optional: static vertex attributes
constexpr SectionTag kPartsTag = {'p', 'a', 'r', 't'};         // optional: the parts table
constexpr SectionTag kMaterialsTag = {'m', 'a', 't', 'l'};     // optional: materials as glTF JSON

// Every section: tag[4], varint payload length (below 2^32), u32 checksum of (tag, length, payload), payload.
constexpr size_t kMaxSectionHeaderBytes = 4 + 5 + 4;

// A tag whose first letter is lowercase is optional: readers that do not know it skip it (PNG's convention).
inline bool is_optional(const SectionTag& tag) { return tag[0] >= 'a' && tag[0] <= 'z'; }
inline std::string tag_name(const SectionTag& tag) { return std::string(tag.begin(), tag.end()); }

}  // namespace cobra
