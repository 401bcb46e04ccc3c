// Joining streams of one mesh end to end: what distributed encoding puts back together (each machine encodes a
// range of frames, see EncodeOptions::first_frame and ::whole), and what cobra_cat does.
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <vector>

namespace cobra {

// The streams' frames one after the other in one stream: segments renumbered, checksums recomputed, clip tables
// merged (a clip cut at a join comes back whole). Throws kInvalidArgument naming the stream whose mesh (its
// vertices, triangles, connectivity, attributes, parts or materials) differs from the first's, kCorrupt (and the
// others) naming a stream that does not decode. When the streams are ranges encoded along encode_windows() with the
// whole animation's statistics, the result is byte for byte the whole animation's encode.
COBRA_EXPORT std::vector<uint8_t> join_streams(const std::vector<std::vector<uint8_t>>& streams);

}  // namespace cobra
