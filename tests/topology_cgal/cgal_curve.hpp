// jetridge's integer polynomials as CGAL's, for the CGAL cross-check and topology_bench (both
// built with CGAL's flags, neither part of the library).
#pragma once

#include <jetridge/polysurf_poly.hpp>

#include <CGAL/Algebraic_kernel_d_2.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial_traits_d.h>

#include <flint/fmpz.h>

#include <utility>
#include <vector>

namespace cgal_curve {

using AK = CGAL::Algebraic_kernel_d_2<CGAL::Gmpz>;
using Poly2 = AK::Polynomial_2;
using PT = CGAL::Polynomial_traits_d<Poly2>;

// f(u, v) as CGAL's polynomial in (x, y) = (v, u): CGAL sweeps with lines x = const,
// jetridge's fibres are v = const.
inline Poly2 to_cgal(const jetridge::polysurf::ZPoly& f) {
  std::vector<std::pair<CGAL::Exponent_vector, CGAL::Gmpz>> monomials;
  for (long i = 0; i < f.terms(); ++i) {
    CGAL::Exponent_vector e(static_cast<int>(f.exp_v(i)), static_cast<int>(f.exp_u(i)));
    char* digits = fmpz_get_str(nullptr, 10, f.coeff(i));
    monomials.emplace_back(e, CGAL::Gmpz(digits));
    flint_free(digits);
  }
  return PT::Construct_polynomial()(monomials.begin(), monomials.end());
}

}  // namespace cgal_curve
