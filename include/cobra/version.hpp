#pragma once
#include "cobra/export.hpp"
namespace cobra {
constexpr int kVersionMajor = 0;
constexpr int kVersionMinor = 1;
constexpr int kVersionPatch = 0;
COBRA_EXPORT const char* version_string();
}  // namespace cobra
