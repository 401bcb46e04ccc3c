// glTF animations as the specification evaluates them: per channel a sampler (keyframe times, values) interpolated
// STEP, LINEAR (rotations by spherical linear interpolation) or CUBICSPLINE (Hermite with the keyframes' tangents,
// rotations normalised), clamped to the first and last keyframe outside their range.
#pragma once
#include <string>
#include <vector>

#include "io/gltf/gltf_document.hpp"

namespace cobra::gltf {

enum class Interpolation { kStep, kLinear, kCubicSpline };
enum class ChannelPath { kTranslation, kRotation, kScale, kWeights };

struct Sampler {
  std::vector<double> times;   // increasing
  std::vector<double> values;  // per keyframe `width` values (times 3 for CUBICSPLINE: in-tangent, value, out-tangent)
  int width = 0;
  Interpolation interpolation = Interpolation::kLinear;
};

struct Channel {
  int node = -1;
  ChannelPath path = ChannelPath::kTranslation;
  Sampler sampler;
};

struct AnimationClip {
  std::string name;
  std::vector<Channel> channels;
  double start = 0, end = 0;  // the range of all its samplers' keyframe times
};

// Animation `index`, every sampler read and checked (kBadInput naming the file and the channel).
AnimationClip read_animation(const Document& d, int index);

// The sampler's value at `time` (width values; rotations as x, y, z, w, unit length).
std::vector<double> sample(const Sampler& s, double time, bool rotation);

}  // namespace cobra::gltf
