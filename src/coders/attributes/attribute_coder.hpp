// Static vertex attributes (optional section `attr`): texture coordinates, colours and rest-pose normals per vertex,
// coded with Draco's attribute coders (quantisation, prediction, entropy) as one point cloud of V points in vertex
// order; OBJ-style per-corner texture coordinates as a second point cloud and their corner indices.
//
// Quantisation: texture coordinates to at most half a texel of a 4096 x 4096 texture (13 bits over [0, 1], a bit more
// per doubling of a wider range), colours to 10 bits a channel, normals to 10 bits (Draco's octahedral coding).
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr int kColourBits = 10;
constexpr int kNormalBits = 10;
constexpr double kTexelsPerUnit = 4096;  // texture coordinates keep half-texel accuracy at this resolution

// Bits that hold `range` (max - min of one coordinate) to half a texel of kTexelsPerUnit texels per unit.
int texcoord_bits(double range);

// `triangles` are in the stream's (output) order; corner texcoord indices must be given in that order.
void encode_attributes(const VertexAttributes& attributes, uint32_t vertices, size_t triangles, ByteWriter& out);
// What the decoder gives back: every attribute as the encoder's own quantisation reconstructs it.
VertexAttributes decode_attributes(ByteReader& in, uint32_t vertices, size_t triangles);

}  // namespace cobra
