// Householder least squares on a small dense system, and the singular values
// of its triangular factor (§4.3.3). Row-major storage with the right-hand side
// as the last column and rows padded to a multiple of 8, so the inner loops are
// contiguous and vectorize; nothing is allocated.
#pragma once

#include <cstddef>

namespace jetridge::detail {

// Leading dimension for m unknowns plus the right-hand side column.
constexpr int padded_width(int m) { return ((m + 1 + 7) / 8) * 8; }

// A is n x ld row-major: columns 0..m-1 the matrix, column m the right-hand side.
// Overwrites A with R (rows 0..m-1, zero below the diagonal) and Q^T b in column m,
// and writes the least-squares solution to y. Returns false on an exactly zero pivot.
bool householder_least_squares(double* A, std::size_t n, int m, int ld, double* y);

// kappa_2 = sigma_max / sigma_min and sigma_min of the m x m upper triangle R
// (row-major, leading dimension ld) left by householder_least_squares.
void singular_range(const double* R, int m, int ld, double& condition, double& sigma_min);

}  // namespace jetridge::detail
