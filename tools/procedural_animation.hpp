// Small procedural animations (a waving sheet, with optional messes of real assets) for the example and the tests,
// and edits that build long animations out of real clips for tests and benchmarks.
#pragma once
#include <cstdint>

#include "cobra/animation.hpp"

namespace cobra::procedural {

struct SheetOptions {
  uint32_t columns = 12, rows = 10, frames = 30;
  uint32_t components = 1;           // copies of the sheet, side by side
  uint32_t unreferenced = 0;         // extra vertices no triangle uses (placed after the sheets)
  uint32_t degenerate = 0;           // extra triangles with a repeated corner
  bool bow_tie = false;              // glue two sheets' corners into one non-manifold vertex
  bool shuffle_vertices = false;     // permute the vertex order (an incoherent input order)
  uint32_t seed = 1;
};

// A sheet of columns x rows vertices (boundary on all sides), waving and drifting over the frames.
Animation make_sheet_animation(const SheetOptions& options = SheetOptions());

// `clip` played forward then backward (the turning frames once), starting at its frame `offset`, for `frames` frames.
Animation played_back_and_forth(const Animation& clip, uint32_t frames, uint32_t offset = 0);
// b's frames after a's: both must have the same vertex count; a's triangles and timing are kept.
Animation concatenated(const Animation& a, const Animation& b);

}  // namespace cobra::procedural
