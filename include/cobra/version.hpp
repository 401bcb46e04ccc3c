#pragma once
namespace cobra {
constexpr int kVersionMajor = 0;
constexpr int kVersionMinor = 1;
constexpr int kVersionPatch = 0;
const char* version_string();
}  // namespace cobra
