// PC2 (3ds Max, little-endian) and MDD (LightWave/Blender, big-endian) point caches: positions only.
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// Fill frames, vertices, positions, start_frame, sample_rate from a file's bytes. Throw kBadInput naming `name`.
// Every length is checked against the bytes present before anything is allocated.
void parse_pc2(const uint8_t* data, size_t size, const std::string& name, Animation& animation);
void parse_mdd(const uint8_t* data, size_t size, const std::string& name, Animation& animation);
std::vector<uint8_t> pc2_bytes(const Animation& animation);
std::vector<uint8_t> mdd_bytes(const Animation& animation);

}  // namespace cobra
