// The calls into Draco's edgebreaker, in one place (its options and gotchas are documented here).
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// Edgebreaker (valence coder) of a triangle list over `points` points. With with_identity_attribute, each point also
// carries its own index as a generic attribute: the encoder's probe that reveals Draco's renumbering.
// Returns an empty vector if Draco fails.
std::vector<uint8_t> draco_encode_triangles(uint32_t points, const std::vector<Triangle>& triangles,
                                            bool with_identity_attribute);

struct DracoDecoded {
  bool ok = false;
  uint32_t points = 0;
  std::vector<Triangle> triangles;
  std::vector<uint32_t> identity;  // the probe attribute per point, if present
};
DracoDecoded draco_decode_triangles(const uint8_t* data, size_t size);

}  // namespace cobra
