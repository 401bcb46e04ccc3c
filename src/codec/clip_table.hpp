// The clip table (optional section `clip`): named runs of frames, in order and not overlapping. Written by the
// encoder, read by both decoders; the same rules refuse bad input to the encoder and corrupt tables in a stream.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

// What is wrong with a clip table for `frames` frames ("" when nothing): clips empty, out of order, overlapping,
// beyond the frames, with a negative or non-finite frame rate, or two of one name.
std::string clip_table_problem(const std::vector<Clip>& clips, uint32_t frames);

std::vector<uint8_t> write_clip_table(const std::vector<Clip>& clips);
// Throws kCorrupt (through `in`) if the table is malformed or clip_table_problem finds fault.
std::vector<Clip> read_clip_table(ByteReader in, uint32_t frames);

}  // namespace cobra
