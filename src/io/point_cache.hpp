// PC2 (3ds Max, little-endian) and MDD (LightWave/Blender, big-endian) point caches: positions only.
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// Fills frames, vertices, positions, start_frame, sample_rate. Throws kBadInput naming the file.
void read_pc2(const std::string& path, Animation& animation);
void read_mdd(const std::string& path, Animation& animation);
std::vector<uint8_t> pc2_bytes(const Animation& animation);
std::vector<uint8_t> mdd_bytes(const Animation& animation);

}  // namespace cobra
