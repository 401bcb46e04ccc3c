#include <algorithm>
#include <cmath>
#include <string>

#include "cobra/animation.hpp"
#include "cobra/error.hpp"

namespace cobra {

std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles) {
  for (Triangle& t : triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

void validate(const Animation& a) {
  auto fail = [](const std::string& problem) { throw Error(ErrorCode::kInvalidArgument, problem); };
  if (a.frames == 0) fail("the animation has no frames");
  if (a.vertices == 0) fail("the animation has no vertices");
  if (a.positions.size() != size_t(a.frames) * a.vertices * 3)
    fail("positions hold " + std::to_string(a.positions.size()) + " values, expected F*V*3 = " +
         std::to_string(size_t(a.frames) * a.vertices * 3));
  for (size_t t = 0; t < a.triangles.size(); ++t)
    for (uint32_t i : a.triangles[t])
      if (i >= a.vertices)
        fail("triangle " + std::to_string(t) + " uses vertex " + std::to_string(i) + ", beyond the " +
             std::to_string(a.vertices) + " vertices");
  for (size_t i = 0; i < a.positions.size(); ++i)
    if (!std::isfinite(a.positions[i]))
      fail("vertex " + std::to_string((i / 3) % a.vertices) + " of frame " + std::to_string(i / 3 / a.vertices) +
           " has a non-finite coordinate");
}

}  // namespace cobra
