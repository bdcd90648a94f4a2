// Singular values of the pre-conditioned Vandermonde matrix M' from its R factor (§4.3.3).
#pragma once

#include <cstddef>

namespace jetridge::detail {

// R is the upper triangle of the n x m column-major QR factors. Gives
// kappa_2 = sigma_max / sigma_min and sigma_min (they are those of M').
void singular_range(const double* qr, std::size_t n, int m, double& condition, double& sigma_min);

}  // namespace jetridge::detail
