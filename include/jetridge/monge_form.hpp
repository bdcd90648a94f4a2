// jetridge/monge_form.hpp — the Monge form of a surface at a point (thesis §3.2).
//
// In the Monge frame (d1, d2, n), a direct orthonormal frame with d1, d2 the
// principal directions and k1 >= k2, the surface is locally
//   z = 1/2 (k1 x^2 + k2 y^2) + 1/6 (b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3)
//     + 1/24 (c0 x^4 + 4 c1 x^3 y + 6 c2 x^2 y^2 + 4 c3 x y^3 + c4 y^4) + h.o.t.   (3.1–3.2)
//
// Conventions (documented in docs/conventions.md):
// - n is oriented consistently with the input (outward on a closed oriented mesh);
//   the curvature of a sphere with outward normal is -1/R.
// - (d1, d2) and (-d1, -d2) are both valid Monge frames; switching reverses the
//   sign of the odd coefficients b0..b3. jetridge takes d1 with its component of
//   largest absolute value positive.
#pragma once

#include <cstdint>

namespace jetridge {

namespace monge_flag {
enum : std::uint32_t {
  degree_lowered = 1u << 0,    // the fit was degenerate or too small; a lower degree was used
  points_added = 1u << 1,      // more points than asked were collected to make the fit poised
  ill_conditioned = 1u << 2,   // kappa(M') large even after remedies (still reported)
  failed = 1u << 3,            // no fit possible (fewer than 3 usable points): all NaN
  isolated = 1u << 4,          // vertex referenced by no face (lenient mode)
  unoriented = 1u << 5,        // no reference to orient the normal (orientation arbitrary)
  boundary = 1u << 7,          // vertex on the mesh boundary (one-sided neighbourhood)
};
}

struct MongeForm {
  double origin[3];  // the point of the fitted jet above the vertex
  double d1[3], d2[3], n[3];
  double k1, k2;     // k1 >= k2
  double b[4];       // b0..b3, NaN if the degree is below 3
  double c[5];       // c0..c4, NaN if the degree is below 4
  double P1, P2;     // eq. 3.6–3.7, NaN if the degree is below 4
  double condition;  // kappa(M') of the fit actually used
  double sigma_min;  // least singular value of M'
  int degree;        // fitting degree actually used
  std::uint32_t flags;
};

// Fills every field with NaN (degree 0, flags 0).
void set_nan(MongeForm& m);

// P1 = 3 b1^2 + (k1 - k2)(c0 - 3 k1^3), P2 = 3 b2^2 + (k2 - k1)(c4 - 3 k2^3)  (eq. 3.6–3.7).
inline double monge_P1(const MongeForm& m) { return 3 * m.b[1] * m.b[1] + (m.k1 - m.k2) * (m.c[0] - 3 * m.k1 * m.k1 * m.k1); }
inline double monge_P2(const MongeForm& m) { return 3 * m.b[2] * m.b[2] + (m.k2 - m.k1) * (m.c[4] - 3 * m.k2 * m.k2 * m.k2); }

}  // namespace jetridge
