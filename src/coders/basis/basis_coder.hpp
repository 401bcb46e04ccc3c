// Coding of the PCA basis (3F x N_B) and the means (3F).
//
// Stream: u8 method, then
//   COBRA (0, the default): per vector the physical predictor of order 1-4 with the lowest trial entropy,
//     quantisation steps from the power law (basis) and Q_m (means): f64 k, q, a, f64 Q_m, u8 means order, u8 order
//     per basis vector, the residuals of all basis vectors (N_B * 3F) and of the means (3F), range coded
//     (basis_residuals.hpp);
//   raw float32 / float64 (1, 2; what most PCA codecs ship, a comparison point): the basis column by column, then
//     the means;
//   parametric (3; the paper's comparison coders): u8 step layout, then f64 k, q, a (power law) | f64 step
//     (uniform) | N_B f64 (explicit); f64 Q_m; u8 predictor kind; for the means then each basis vector u8 order
//     (0 without prediction) and, for LPC, that many f64 weights; the residuals as in COBRA.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "coders/basis/basis_quantisation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

enum class BasisMethod : uint8_t { kCobra = 0, kFloat32 = 1, kFloat64 = 2, kParametric = 3 };

enum class SignalPredictor : uint8_t { kBestPhysical = 0, kPhysical = 1, kLpc = 2, kNone = 3 };
struct PredictorChoice {
  SignalPredictor kind = SignalPredictor::kBestPhysical;
  int order = 0;  // kPhysical, kLpc: 1..4
  // kLpc: one set of weights fitted over all basis vectors together (as Karni and Gotsman fit one set per
  // sequence) instead of a set per vector. The stream still carries them per vector.
  bool shared_weights = false;
};

// What encoder and decoder both end up with: the decoded basis and means and how they were coded.
struct CodedBasis {
  Eigen::MatrixXd basis;  // decoded B^
  Eigen::VectorXd means;  // decoded m^
  PowerLaw law;
  double means_step = 0;
  std::vector<int> orders;  // per basis vector
  int means_order = 1;
  BasisMethod method = BasisMethod::kCobra;
  // Encoder side, for studies: zero-order entropy of the basis residuals, and the bytes the means' residuals take.
  double basis_entropy_bits = 0;
  size_t means_residual_bytes = 0;
};

// Each vector's predictor is chosen on up to `threads` threads; the bytes do not depend on the count.
CodedBasis encode_basis(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const PowerLaw& law,
                        double means_step, ByteWriter& out, int threads = 1);
// The basis and means encode_basis would give the decoder, and nothing written: no predictor trials, no coding. For
// an encoder that needs only the values (a basis that is fitted again before it is coded: basis_refit.hpp).
// Cost O(3F N).
CodedBasis quantise_basis(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, const PowerLaw& law,
                          double means_step);
// The same for encode_basis_parametric (whose values do not depend on the predictor).
CodedBasis quantise_basis_parametric(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                                     const BasisSteps& steps);
CodedBasis encode_basis_raw(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means, BasisMethod precision,
                            ByteWriter& out);
CodedBasis encode_basis_parametric(const Eigen::MatrixXd& basis, const Eigen::VectorXd& means,
                                   const BasisSteps& steps, const PredictorChoice& predictor, ByteWriter& out);

// A basis's fields as read and its coded values cut out, not yet decoded: a segment's clusters' bases are read one
// after another, then decoded side by side (read_basis is O(N_B); decode_basis O(N_B F)).
struct BasisBytes {
  uint32_t frames = 0, bases = 0;
  CodedBasis header;  // method, power law, means step, predictor orders; no basis or means yet
  BasisSteps steps;   // the steps' layout (COBRA: its power law)
  SignalPredictor predictor = SignalPredictor::kPhysical;  // COBRA: physical, of each vector's order
  std::vector<std::vector<double>> lpc_weights;            // parametric LPC: the means', then each vector's
  ByteReader payload{nullptr, 0, "basis"};                 // the range-coded residuals; raw: the values
};
BasisBytes read_basis(ByteReader& in, uint32_t frames, uint32_t bases);
CodedBasis decode_basis(const BasisBytes& bytes);
CodedBasis decode_basis(ByteReader& in, uint32_t frames, uint32_t bases);  // both in turn

}  // namespace cobra
