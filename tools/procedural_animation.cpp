#include "procedural_animation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace cobra::procedural {

Animation make_sheet_animation(const SheetOptions& o) {
  Animation a;
  const uint32_t per_sheet = o.columns * o.rows;
  a.frames = o.frames;
  a.vertices = per_sheet * o.components + o.unreferenced;
  for (uint32_t c = 0; c < o.components; ++c)
    for (uint32_t r = 0; r + 1 < o.rows; ++r)
      for (uint32_t k = 0; k + 1 < o.columns; ++k) {
        uint32_t v = c * per_sheet + r * o.columns + k;
        a.triangles.push_back({v, v + 1, v + o.columns});
        a.triangles.push_back({v + 1, v + o.columns + 1, v + o.columns});
      }
  if (o.bow_tie && o.components >= 2) {
    // Sheet 1's first corner becomes sheet 0's last corner: one vertex shared by two fans that meet only there.
    const uint32_t shared = per_sheet - 1, removed = per_sheet;
    for (Triangle& t : a.triangles)
      for (uint32_t& i : t)
        if (i == removed) i = shared;
  }
  std::mt19937 rng(o.seed);
  for (uint32_t d = 0; d < o.degenerate; ++d) {
    uint32_t v = rng() % (per_sheet * o.components);
    a.triangles.push_back({v, v, uint32_t((v + 1) % (per_sheet * o.components))});
  }
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  for (uint32_t f = 0; f < a.frames; ++f) {
    const double t = 0.15 * f;
    for (uint32_t v = 0; v < a.vertices; ++v) {
      float* p = a.vertex(f, v);
      if (v >= per_sheet * o.components) {  // unreferenced: a point circling on its own
        p[0] = float(3 + std::cos(t + v)), p[1] = float(std::sin(t + v)), p[2] = float(0.1 * v);
        continue;
      }
      const uint32_t c = v / per_sheet, local = v % per_sheet;
      const double x = double(local % o.columns) / (o.columns - 1), y = double(local / o.columns) / (o.rows - 1);
      p[0] = float(x + 1.3 * c + 0.2 * std::sin(t));
      p[1] = float(y + 0.1 * t);
      p[2] = float(0.15 * std::sin(6 * x + 2 * t) * std::cos(4 * y - t) + 0.05 * c * std::cos(3 * t));
    }
  }
  if (o.shuffle_vertices) {
    std::vector<uint32_t> new_index(a.vertices);
    std::iota(new_index.begin(), new_index.end(), 0u);
    std::shuffle(new_index.begin(), new_index.end(), rng);
    std::vector<float> moved(a.positions.size());
    for (uint32_t f = 0; f < a.frames; ++f)
      for (uint32_t v = 0; v < a.vertices; ++v)
        std::copy_n(a.vertex(f, v), 3, &moved[(size_t(f) * a.vertices + new_index[v]) * 3]);
    a.positions = std::move(moved);
    for (Triangle& t : a.triangles)
      for (uint32_t& i : t) i = new_index[i];
  }
  return a;
}

Animation played_back_and_forth(const Animation& clip, uint32_t frames, uint32_t offset) {
  std::vector<uint32_t> order;
  for (uint32_t f = 0; f < clip.frames; ++f) order.push_back(f);
  for (uint32_t f = clip.frames - 1; f-- > 1;) order.push_back(f);
  Animation a = clip;
  a.frames = frames;
  a.positions.resize(size_t(frames) * clip.vertices * 3);
  for (uint32_t f = 0; f < frames; ++f)
    std::copy_n(clip.vertex(order[(f + offset) % order.size()], 0), size_t(clip.vertices) * 3, a.vertex(f, 0));
  return a;
}

Animation concatenated(const Animation& a, const Animation& b) {
  if (a.vertices != b.vertices) throw std::invalid_argument("concatenated: the clips' vertex counts differ");
  Animation both = a;
  both.frames += b.frames;
  both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
  return both;
}

}  // namespace cobra::procedural
