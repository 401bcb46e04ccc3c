// Encoding an animation into a cobra stream.
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// The three knobs of the method. A zero leaves that knob to the encoder, which derives it from target_kg.
struct EncodeOptions {
  // Aimed-at KG error when a knob is left open. 0.15 keeps motion visually faithful on character animation.
  double target_kg = 0.15;
  uint32_t bases = 0;           // N_B, the number of PCA basis vectors kept
  double coefficient_step = 0;  // quantisation step of the PCA coefficients, scene units
  double basis_step = 0;        // COBRA's Q: the basis and means quantisation constant (Eq. 19)
};

// What the encoder did and what its own reconstruction (bit-identical to the decoder's) measures.
struct EncodeReport {
  uint32_t frames = 0, vertices = 0, triangles = 0;
  size_t total_bytes = 0;
  std::map<std::string, size_t> section_bytes;
  double bpfv = 0;  // 8 * total_bytes / (F * V)
  double kg_error = 0;
  double max_error = 0;
  uint32_t bases = 0;
  double coefficient_step = 0;
  double basis_step = 0;
  double means_step = 0;
  double power_law_k = 0, power_law_q = 0, power_law_a = 0;  // Q_i = k * i^q + a
  std::vector<int> predictor_orders;                          // per basis vector, 1..4
  int means_predictor_order = 0;
  int encode_passes = 0;  // encodes needed to meet the target
};

// Encodes; throws cobra::Error on invalid input. report may be null.
COBRA_EXPORT std::vector<uint8_t> encode(const Animation& animation, const EncodeOptions& options, EncodeReport* report = nullptr);

}  // namespace cobra
