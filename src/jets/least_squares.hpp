// Least squares on a small dense system by Golub–Kahan (Householder)
// bidiagonalization, and the extreme singular values of the matrix from its
// bidiagonal form (§4.3.3). Row-major storage with the right-hand side as the
// last column and rows padded to a multiple of 8, so the row operations are a
// fixed number of full vector instructions; nothing is allocated.
#pragma once

#include <cstddef>

namespace jetridge::detail {

// Leading dimension for m unknowns plus the right-hand side column.
constexpr int padded_width(int m) { return ((m + 1 + 7) / 8) * 8; }

// A is n x ld row-major (n >= m): columns 0..m-1 the matrix M, column m the
// right-hand side z, columns m+1..ld-1 zero. Reduces [M | z] in place by
// orthogonal transformations, U^T M V = B upper bidiagonal (diagonal d[0..m),
// superdiagonal e[0..m-1)), and writes the least-squares solution
// y = V B^-1 (U^T z)[0..m) — backward stable like Householder QR. Returns false
// on an exactly zero (or NaN) column pivot, i.e. M singular. A is left overwritten.
bool bidiagonal_least_squares(double* A, std::size_t n, int m, int ld, double* y, double* d, double* e);

// sigma_max and sigma_min of the m x m upper bidiagonal matrix (d, e), to
// 5e-10 relative (1e-8 for clusters of all the singular values within 1e-8 of
// each other), sigma_min to high relative accuracy whatever the condition (the
// qd transform is relatively stable): Laguerre's iteration
// on det(B^T B - t I) from above and from below, the determinant's
// logarithmic derivatives by the stationary qd transform. No allocation.
void bidiagonal_singular_range(const double* d, const double* e, int m, double& sigma_max, double& sigma_min);

// Both: the least-squares solution y of [M | z] (as above), kappa_2(M) =
// sigma_max / sigma_min and sigma_min. False when M is exactly singular.
bool least_squares_with_conditioning(double* A, std::size_t n, int m, int ld, double* y, double& condition,
                                     double& sigma_min);

}  // namespace jetridge::detail
