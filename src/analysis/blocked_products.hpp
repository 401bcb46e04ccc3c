// Dense products split into fixed tiles that threads share. Each tile is one single-threaded Eigen product over the
// full inner dimension, so every entry is summed in the same order whatever the thread count (Eigen's own threading
// changes its blocking with the thread count, and with it the last bits). Cost as the plain product; no extra memory.
#pragma once
#include <Eigen/Dense>

#include <algorithm>
#include <functional>

#include "common/parallel.hpp"

namespace cobra {

constexpr Eigen::Index kColumnTile = 512;

// fn(first, width) for fixed tiles of kColumnTile columns out of `columns`, on up to `threads` threads.
template <class Fn>
void for_column_tiles(Eigen::Index columns, int threads, Fn&& fn) {
  parallel_for((columns + kColumnTile - 1) / kColumnTile, threads, [&](int64_t t) {
    const Eigen::Index first = Eigen::Index(t) * kColumnTile;
    fn(first, std::min(kColumnTile, columns - first));
  });
}

constexpr Eigen::Index kRowTile = 192;

// fn(first_row, rows, first_col, cols) for every tile on or below the diagonal of an n x n matrix cut in
// `tile` squares, on up to `threads` threads.
void for_lower_tiles(Eigen::Index n, int threads,
                     const std::function<void(Eigen::Index, Eigen::Index, Eigen::Index, Eigen::Index)>& fn,
                     Eigen::Index tile = kRowTile);

// a * b, tiled over b's columns.
Eigen::MatrixXd product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int threads);

// The lower triangle of x * x^T (upper left unspecified), tiled over blocks of rows.
Eigen::MatrixXd lower_row_gram(const Eigen::MatrixXd& x, int threads);

// Copies the strict lower triangle of a square matrix onto its upper one.
void mirror_lower_triangle(Eigen::MatrixXd& m);

}  // namespace cobra
