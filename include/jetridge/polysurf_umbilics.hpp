// jetridge/polysurf_umbilics.hpp — exact, certified umbilics of a polynomial parametric
// surface (Pouget's thesis §7.3.1–7.3.2, §7.5, §7.11): the solutions of
//   S_u = { A - D = 0, B = 0, C = 0 }   (the Weingarten map is a multiple of the identity, eq. 6.1)
// counted exactly (distinct complex, real, real in the domain), each real one in the domain in a
// certified box, and each classified 1-ridge / 3-ridge by the certified sign of the
// discriminant of its Monge cubic (Thm. 6, Prop. 6: three ridges through it when delta > 0).
//
// Method (all exact on FLINT, boxes with Arb balls):
//  1. Eliminate one variable y (v, else u) from two of the three polynomials, F and G, with the
//     subresultant sequence in y: R = Res_y(F, G) = sres_0, S_1 = sres_1(x) y + s_10(x).
//  2. Genericity, checked exactly: lc_y(F), lc_y(G) coprime (no common root at infinity), and
//     the square-free part R* of R coprime to sres_1 — so above every root x0 of R* there is
//     exactly one common point of F and G, y0 = -s_10(x0) / sres_1(x0) (a simple gcd in y).
//  3. The third polynomial H on those points: E = gcd(R*, sres_1^deg(H) H(x, -s_10 / sres_1)).
//     E is square-free, its roots are in bijection with the solutions of S_u (the projection on
//     x separates them), so deg E is the number of distinct complex solutions, its real roots
//     are the real solutions (a solution above a real x0 is unique, hence real).
//  4. Each real root of E isolated (Descartes, polysurf_roots.hpp) and refined; y in Arb balls
//     from the rational parameterization. A box [x-interval] x [y-enclosure] contains exactly
//     one solution: the x-interval holds one root of E, and y0 lies in the enclosure.
// When no pair and variable pass step 2 the system is not in generic position for this
// method and UmbilicError says so (never a wrong count).
//
// Typical use:
//   Surface s = read_surface_file("examples/bezier44_height.surf");
//   UmbilicSet u = umbilics(s);   // u.complex_solutions == 160, u.real_solutions == 16, u.in_domain == 8
#pragma once

#include <jetridge/polysurf.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jetridge::polysurf {

// S_u outside the method's reach (not zero-dimensional, or in no generic position found).
struct UmbilicError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct UmbilicOptions {
  Rational width{1, 1000000};  // every box at most this wide in u and in v (> 0)
  // Called with the name of each step as it starts (CLI progress lines).
  std::function<void(std::string_view step)> progress;
};

struct Umbilic {
  Box box;          // closed, rational (dyadic) corners: exactly one solution of S_u in it
  int ridges = 0;   // 3 (delta(P3) > 0), 1 (delta(P3) < 0); 0 if the sign could not be certified
  bool u_exact = false;  // the box is degenerate in u: the solution's u is box.u0 exactly
  // A box of this umbilic at most `width` wide in u and in v (or as narrow as the exact
  // eliminant and the Arb enclosure allow): for the topology's regularization (copies share
  // one refinement state; not thread-safe).
  std::function<Box(const Rational& width)> refine = nullptr;
};

struct UmbilicSet {
  long complex_solutions = 0;  // distinct solutions of S_u in C^2
  long real_solutions = 0;     // in R^2
  long in_domain = 0;          // in the closed domain [u0, u1] x [v0, v1]
  std::vector<Umbilic> umbilics;  // the in-domain ones, by increasing u
  // How the system was solved: "eliminating v from (A-D, B), then C" and the degrees.
  std::string method;
  long resultant_degree = 0, eliminant_degree = 0;
  double seconds = 0;  // wall time of umbilics()
};

// Throws UmbilicError (see above), SurfaceError for a degenerate surface (det I == 0), or
// std::invalid_argument for a nonpositive width.
UmbilicSet umbilics(const Surface& surface, const UmbilicOptions& options = {});

// The Monge cubic of the surface at an umbilic, up to a positive factor and a linear change
// of coordinates of the tangent plane (which keep the sign of its discriminant), in the
// parameters' directions: f0 du^3 + 3 f1 du^2 dv + 3 f2 du dv^2 + f3 dv^3 with
//   f_ijk = e <Phi_ijk, N> - k' G_ijk,  k' = <Phi_uu, N> (so that k = k' / (e |N|)),
// and G the cubic sum <Phi_l, Phi_ij> d_l d_i d_j from the tangential part of the second
// derivatives (N = Phi_u ^ Phi_v, e = <Phi_u, Phi_u>). Valid at umbilics only.
struct MongeCubicPolys {
  ZPoly f0, f1, f2, f3;
};
MongeCubicPolys monge_cubic_at_umbilics(const Surface& surface);

// Certified sign of the discriminant delta = 4(b1^2 - b0 b2)(b2^2 - b1 b3) - (b0 b3 - b1 b2)^2 of
// the cubic b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3 (Def. 1; > 0: three real factor lines)
// whose coefficients are polynomials evaluated on the box: -1, +1, or 0 when the Arb
// enclosure contains 0.
int cubic_discriminant_sign(const ZPoly& b0, const ZPoly& b1, const ZPoly& b2, const ZPoly& b3, const Box& box,
                            long precision = 256);

// The doubles just below lo and just above hi (directed rounding): [lo, hi] within them.
std::pair<double, double> enclosing_doubles(const Rational& lo, const Rational& hi);

// Certified sign of p on the box (Arb balls): -1, +1, or 0 when the enclosure contains 0.
int box_sign(const ZPoly& p, const Box& box, long precision = 256);

}  // namespace jetridge::polysurf
