#include "io/gltf/gltf_animation.hpp"

#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "io/gltf/gltf_accessor.hpp"

namespace cobra::gltf {
namespace {

[[noreturn]] void bad(const Document& d, const std::string& what, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, d.path + ": " + what + ": " + problem);
}

void normalise(double* q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 0)
    for (int k = 0; k < 4; ++k) q[k] /= n;
}

// Spherical linear interpolation along the shorter arc, linear when the two are nearly equal.
void slerp(const double* a, const double* b_in, double u, double* out) {
  double b[4] = {b_in[0], b_in[1], b_in[2], b_in[3]};
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0) {
    for (double& x : b) x = -x;
    dot = -dot;
  }
  double wa = 1 - u, wb = u;
  if (dot < 1 - 1e-12) {
    const double theta = std::acos(std::min(dot, 1.0)), s = std::sin(theta);
    wa = std::sin((1 - u) * theta) / s;
    wb = std::sin(u * theta) / s;
  }
  for (int k = 0; k < 4; ++k) out[k] = wa * a[k] + wb * b[k];
  normalise(out);
}

}  // namespace

AnimationClip read_animation(const Document& d, int index) {
  const tinygltf::Animation& a = d.model.animations.at(size_t(index));
  AnimationClip clip;
  clip.name = a.name.empty() ? "animation " + std::to_string(index) : a.name;
  const std::string what = "animation " + std::to_string(index) + " ('" + clip.name + "')";
  clip.start = INFINITY;
  clip.end = -INFINITY;
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const tinygltf::AnimationChannel& ch = a.channels[c];
    const std::string where = what + " channel " + std::to_string(c);
    Channel out;
    if (ch.target_path == "translation") out.path = ChannelPath::kTranslation;
    else if (ch.target_path == "rotation") out.path = ChannelPath::kRotation;
    else if (ch.target_path == "scale") out.path = ChannelPath::kScale;
    else if (ch.target_path == "weights") out.path = ChannelPath::kWeights;
    else bad(d, where, "animates '" + ch.target_path + "', which cobra cannot bake (KHR_animation_pointer?)");
    if (ch.target_node < 0 || size_t(ch.target_node) >= d.model.nodes.size())
      bad(d, where, "targets no node");  // a channel without a node is to be ignored, but an out-of-range one is bad
    out.node = ch.target_node;
    if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size()) bad(d, where, "names no sampler");
    const tinygltf::AnimationSampler& s = a.samplers[size_t(ch.sampler)];
    if (s.interpolation.empty() || s.interpolation == "LINEAR") out.sampler.interpolation = Interpolation::kLinear;
    else if (s.interpolation == "STEP") out.sampler.interpolation = Interpolation::kStep;
    else if (s.interpolation == "CUBICSPLINE") out.sampler.interpolation = Interpolation::kCubicSpline;
    else bad(d, where, "has an unknown interpolation '" + s.interpolation + "'");
    const AccessorValues input = read_accessor(d, s.input, {1}, where + " input");
    if (input.count == 0) bad(d, where, "has no keyframes");
    for (size_t k = 0; k < input.count; ++k)
      if (!std::isfinite(input.values[k]) || (k && !(input.values[k] > input.values[k - 1])))
        bad(d, where, "keyframe times are not finite and increasing");
    const AccessorValues output = read_accessor(d, s.output, where + " output");
    const size_t per_key = out.sampler.interpolation == Interpolation::kCubicSpline ? 3 : 1;
    const size_t total = output.count * size_t(output.components);
    if (total % (input.count * per_key)) bad(d, where, "output values do not divide among the keyframes");
    out.sampler.width = int(total / (input.count * per_key));
    const int expected = out.path == ChannelPath::kRotation ? 4 : out.path == ChannelPath::kWeights ? out.sampler.width : 3;
    if (out.sampler.width != expected || out.sampler.width == 0)
      bad(d, where, "has " + std::to_string(out.sampler.width) + " values per keyframe, " + std::to_string(expected) +
                        " expected");
    for (double v : output.values)
      if (!std::isfinite(v)) bad(d, where, "has a non-finite output value");
    out.sampler.times = input.values;
    out.sampler.values = output.values;
    clip.start = std::min(clip.start, input.values.front());
    clip.end = std::max(clip.end, input.values.back());
    clip.channels.push_back(std::move(out));
  }
  if (clip.channels.empty()) bad(d, what, "has no channels");
  return clip;
}

std::vector<double> sample(const Sampler& s, double time, bool rotation) {
  const size_t w = size_t(s.width), n = s.times.size();
  const bool cubic = s.interpolation == Interpolation::kCubicSpline;
  const size_t key_stride = cubic ? 3 * w : w, value_offset = cubic ? w : 0;
  auto value = [&](size_t k) { return s.values.data() + k * key_stride + value_offset; };
  std::vector<double> out(w);
  if (n == 1 || time <= s.times.front() || time >= s.times.back()) {
    const double* v = value(time >= s.times.back() ? n - 1 : 0);
    std::copy(v, v + w, out.begin());
    if (rotation) normalise(out.data());
    return out;
  }
  const size_t k = size_t(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
  const double t0 = s.times[k], t1 = s.times[k + 1], dt = t1 - t0, u = (time - t0) / dt;
  const double* a = value(k);
  const double* b = value(k + 1);
  switch (s.interpolation) {
    case Interpolation::kStep:
      std::copy(a, a + w, out.begin());
      break;
    case Interpolation::kLinear:
      if (rotation) {
        slerp(a, b, u, out.data());
        return out;
      }
      for (size_t i = 0; i < w; ++i) out[i] = a[i] + u * (b[i] - a[i]);
      break;
    case Interpolation::kCubicSpline: {
      const double* out_tangent = s.values.data() + k * key_stride + 2 * w;  // b_k
      const double* in_tangent = s.values.data() + (k + 1) * key_stride;     // a_{k+1}
      const double u2 = u * u, u3 = u2 * u;
      for (size_t i = 0; i < w; ++i)
        out[i] = (2 * u3 - 3 * u2 + 1) * a[i] + (u3 - 2 * u2 + u) * dt * out_tangent[i] + (-2 * u3 + 3 * u2) * b[i] +
                 (u3 - u2) * dt * in_tangent[i];
      break;
    }
  }
  if (rotation) normalise(out.data());
  return out;
}

}  // namespace cobra::gltf
