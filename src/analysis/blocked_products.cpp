#include "analysis/blocked_products.hpp"

#include <algorithm>
#include <vector>

#include "analysis/dense_product.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

Eigen::Index tiles(Eigen::Index size, Eigen::Index tile) { return (size + tile - 1) / tile; }

}  // namespace

Eigen::MatrixXd product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int threads) {
  Eigen::MatrixXd out(a.rows(), b.cols());
  for_column_tiles(b.cols(), threads, [&](Eigen::Index first, Eigen::Index width) {
    multiply(a, Op::kPlain, b.middleCols(first, width), Op::kPlain, out.middleCols(first, width));
  });
  return out;
}

void for_lower_tiles(Eigen::Index n, int threads,
                     const std::function<void(Eigen::Index, Eigen::Index, Eigen::Index, Eigen::Index)>& fn,
                     Eigen::Index tile) {
  const Eigen::Index blocks = tiles(n, tile);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pairs;  // (row block, column block), column <= row
  for (Eigen::Index i = 0; i < blocks; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) pairs.emplace_back(i, j);
  parallel_for(int64_t(pairs.size()), threads, [&](int64_t p) {
    const auto [i, j] = pairs[size_t(p)];
    const Eigen::Index r = i * tile, c = j * tile;
    fn(r, std::min(tile, n - r), c, std::min(tile, n - c));
  });
}

Eigen::MatrixXd lower_row_gram(const Eigen::MatrixXd& x, int threads) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), x.rows());
  for_lower_tiles(x.rows(), threads, [&](Eigen::Index r, Eigen::Index rows, Eigen::Index c, Eigen::Index cols) {
    multiply(x.middleRows(r, rows), Op::kPlain, x.middleRows(c, cols), Op::kTransposed, out.block(r, c, rows, cols));
  });
  return out;
}

void mirror_lower_triangle(Eigen::MatrixXd& m) {
  for (Eigen::Index c = 1; c < m.cols(); ++c) m.col(c).head(c) = m.row(c).head(c).transpose();
}

}  // namespace cobra
