// An animation as one OBJ file per frame: a directory (natural sort) or a printf pattern such as "frame_%04d.obj".
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

bool is_printf_pattern(const std::string& path);
// The frame files a directory or pattern names, in frame order.
std::vector<std::string> obj_sequence_files(const std::string& path);
Animation read_obj_sequence(const std::string& path);

}  // namespace cobra
