// Internal to polysurf: exact elimination for bivariate zero-dimensional systems, the engine
// of the study points (study_points.cpp, thesis §7.7.3, §7.11).
//
// Subresultants of two polynomials F, G in y over Z[x], computed by evaluation/interpolation
// modulo word-size primes and the Chinese remainder theorem, with *certified* bounds:
//  - degree: the coefficients of S_j have degree <= (q - j) deg_x F + (p - j) deg_x G in x
//    (S_j is a determinant of (p - j) rows of G's and (q - j) rows of F's coefficients);
//  - size: |coefficient| <= ||F||_1^(q - j) ||G||_1^(p - j) (l1 norms are submultiplicative, so
//    the l1 norm of a polynomial determinant is at most the product of its rows' l1 sums);
//  - specialization: at a point x0 (mod a prime) where the remainder sequence of F(x0, y) and
//    G(x0, y) is normal (every degree p, q, q - 1, ..., 0 present) the Lazard–Ducos formulas
//    run with the same operations as over Z[x], and each exact division specializes to a
//    division by a nonzero element, so the values are the specializations of the S_j over
//    Z[x]. Points that are not normal are skipped; if the sequence over Z[x] itself is not
//    normal no point is, and NotNormal is thrown.
// The result equals subresultants() of subresultants.hpp (the same formulas, exactly).
#pragma once

#include "polysurf/subresultants.hpp"

#include <stdexcept>
#include <vector>

namespace jetridge::polysurf::detail {

struct NotNormal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ModularStats {
  long primes = 0, points = 0, degree_bound = 0, bits_bound = 0;
};

// S_0 .. S_kmax (S[j] of degree <= j in y; S[0] the resultant) of F and G in y,
// deg_y F > deg_y G >= max(kmax, 1). threads >= 1.
std::vector<YPoly> modular_subresultants(const YPoly& F, const YPoly& G, int kmax, ModularStats* stats = nullptr,
                                         int threads = 1);

// Helpers on fmpz_poly (x).
void make_primitive(XPoly& p);                           // primitive, positive leading coefficient
XPoly gcd(const XPoly& a, const XPoly& b);               // primitive, positive leading coefficient
XPoly exact_quotient(const XPoly& a, const XPoly& b);    // a / b, must divide (logic_error otherwise)

}  // namespace jetridge::polysurf::detail
