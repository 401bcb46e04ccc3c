// The basis and means residuals (basis_coder.hpp), range coded with adaptive contexts: one blob, the basis vectors'
// residuals vector by vector, then the means'. A residual's class is how large the two before it in its block were
// (the first sample of a block, predicted by 0, has a class of its own), and the classes of the basis and of the
// means have contexts of their own. The residuals shrink from vector to vector (entries of unit vectors over steps
// that grow with the index) and along a block where the motion is smooth; the classes follow both without sending a
// table, which on a short clip was a tenth of the basis.
#pragma once
#include <cstdint>
#include <vector>

#include "common/byte_stream.hpp"

namespace cobra {

// block: the samples of one block (F); both counts are multiples of it. Returns the bytes the means take: the blob's
// growth from after the basis vectors to its end.
size_t encode_basis_residuals(const std::vector<int32_t>& basis, const std::vector<int32_t>& means, size_t block,
                              ByteWriter& out);
// blob: the range-coded bytes (without their length). Throws kCorrupt (through `blob`) on a blob that is cut short.
void decode_basis_residuals(const ByteReader& blob, size_t block, std::vector<int32_t>& basis,
                            std::vector<int32_t>& means);

}  // namespace cobra
