// jetridge/polysurf.hpp — the exact ridge curve and turning points of a polynomial
// parametric surface (Pouget's thesis, ch. 6: §6.2–6.4, Thm. 14–15, Def. 15–16).
//
// Everything is exact (FLINT integers and rationals); certified signs on boxes use Arb
// balls. The layer is independent of the mesh/jets layers.
//
// Scaling convention. Phi is first multiplied by the common denominator sigma of its
// coefficients (all of x, y, z), which multiplies A, B, C, D (eq. 6.1) by sigma^5 and det I
// by sigma^4; then A..D are divided by the gcd of their contents and det I by its content.
// So the stored A..D and det I are *positive* rational multiples of the thesis's, and
// every derived polynomial (p2, a, b, a', b', alpha, ..., P, Q) is the thesis's expression
// evaluated on them: a positive multiple of the thesis's quantity, with the same zero set
// and the same signs. The exact thesis values are A_thesis = A / scale_ABCD, etc.
//
// Typical use:
//   Surface s = read_surface_file("examples/bezier44_height.surf");
//   RidgeCurve r = ridge_curve(s);        // r.P: 1907 terms, total degree 84
//   RidgeSign c = sign_ridge(r, Rational(1, 3), Rational(2, 5));
//   TurningCurve t = turning_curve(r);
// The umbilics (S_u = {A - D = 0, B = 0, C = 0}) are r.w.A_minus_D(), r.w.B, r.w.C.
#pragma once

#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_poly.hpp>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace jetridge::polysurf {

// A surface outside the theory: det I identically zero (nowhere regular), or a ridge
// polynomial that vanishes identically (every point is a ridge point or an umbilic).
struct SurfaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class SelfCheck {
  none,     // trust the algebra
  modular,  // the identities at 4 random points modulo a 62-bit prime (negligible cost)
  exact,    // the identities as polynomials (about as costly as computing P)
};

struct ComputeOptions {
  SelfCheck check = SelfCheck::exact;
  // Called from the computing thread with the name of each step as it starts.
  std::function<void(std::string_view step)> progress;
};

// Eq. 6.1: W = (det I)^(-3/2) [[A, B], [C, D]], with A = g<N,Phi_uu> - f<N,Phi_uv>,
// B = g<N,Phi_uv> - f<N,Phi_vv>, C = e<N,Phi_uv> - f<N,Phi_uu>, D = e<N,Phi_vv> - f<N,Phi_uv>,
// N = Phi_u ^ Phi_v unnormalized, det I = eg - f^2 (integer multiples, see the top of the file).
struct Weingarten {
  ZPoly A, B, C, D, detI;
  Rational scale_ABCD, scale_detI;  // A = scale_ABCD * A_thesis, detI = scale_detI * detI_thesis
  bool height = false;              // the input was a height function (u, v, h)
  ZPoly A_minus_D() const { return A - D; }
  ZPoly p2() const;                 // (A - D)^2 + 4BC
  QPoly exact_A() const;            // the thesis's A, B, C, D, det I (rational coefficients)
  QPoly exact_B() const;
  QPoly exact_C() const;
  QPoly exact_D() const;
  QPoly exact_detI() const;
};
// Throws SurfaceError when det I vanishes identically.
Weingarten weingarten(const Surface& surface);

// Thm. 14. With s = sqrt(p2) and X_i = 2 detI (A+D)_i - 3 (A+D) detI_i, Y_i = detI p2_i - 3 p2 detI_i
// (the numerator of dk1 is s X + Y, over 4 s detI^(5/2)) and v1 = (-2B, A-D-s), w1 = (A-D+s, 2C):
//   a s + b = <s X + Y, v1>,  a' s + b' = <s X + Y, w1>   (Lemma 4, eq. 6.5).
// P = 2(a'b - ab') / (factor * detI^detI_power): primitive integer coefficients, positive leading
// coefficient in lex order u > v; det I is divided out as often as it divides (twice for a
// height function, as in the thesis). Identities: factor detI^k P B = a^2 p2 - b^2 and
// factor detI^k P C = -(a'^2 p2 - b'^2).
struct RidgeCurve {
  Weingarten w;
  ZPoly p2, a, b, ap, bp;
  ZPoly P;
  Integer factor;
  int detI_power = 0;
  double seconds = 0;  // wall time of ridge_curve
};
// Throws SurfaceError when det I or P vanishes identically; std::logic_error if a self-check fails.
RidgeCurve ridge_curve(const Surface& surface, const ComputeOptions& options = {});
// The identities of Thm. 14 for the final P (factor detI^k P = 2(a'b - ab'), P B, P C), as
// polynomials (exact) or at random points modulo a prime (modular); "" when they hold, else
// which one failed.
std::string check_ridge_identities(const RidgeCurve& r, SelfCheck mode = SelfCheck::exact);

// Thm. 15. H_ij = s U_ij + V_ij is the numerator of the Hessian of k1 over 8 p2 s detI^(7/2):
//   U_ij = p2 (2 detI (X_i)_j - 5 detI_j X_i),  V_ij = 2 p2 detI (Y_i)_j - detI p2_j Y_i - 5 p2 detI_j Y_i,
// and alpha s + beta = H(v1, v1), alpha' s + beta' = H(w1, w1) with H(x, y) = H_uu x^2 + 2 H_uv x y + H_vv y^2
// (the true Hessian form; the Maple listing of §6.6.3 writes the mixed term without the factor 2).
// Q = (alpha^2 p2 - beta^2) / (B^2 factor detI^detI_power), primitive as P. Identities:
// factor detI^k Q C^2 = alpha'^2 p2 - beta'^2 and factor detI^k Q (D - A) = 2 (alpha' beta - alpha beta').
struct TurningCurve {
  ZPoly alpha, beta, alphap, betap;
  ZPoly Q;
  Integer factor;
  int detI_power = 0;
  double seconds = 0;
};
TurningCurve turning_curve(const RidgeCurve& r, const ComputeOptions& options = {});
std::string check_turning_identities(const RidgeCurve& r, const TurningCurve& t, SelfCheck mode = SelfCheck::exact);

// Def. 15 (Sign_ridge) / Def. 16 (Sign_turn) from the signs of ab and a'b'.
enum class RidgeSign {
  blue = -1,       // ab < 0, a'b' <= 0 or ab <= 0, a'b' < 0: a blue ridge point (on P = 0, p2 != 0)
  purple = 0,      // ab = a'b' = 0
  red = 1,         // ab > 0, a'b' >= 0 or ab >= 0, a'b' > 0
  mixed = 2,       // ab and a'b' of strictly opposite signs: Def. 15 undefined (never on P = 0)
  undecided = 3,   // boxes only: a ball contained 0
};
const char* to_string(RidgeSign s);

// An axis-parallel box [u0,u1] x [v0,v1] with rational corners (u0 <= u1, v0 <= v1).
struct Box {
  Rational u0, u1, v0, v1;
};

// Sign_ridge / Sign_turn of four polynomials (a, b, a', b') or (alpha, beta, alpha', beta'),
// evaluated exactly at rational points and with Arb balls on boxes. Built once, reused.
// On a box the answer is certified for every point of the curve (P = 0, resp. Q = 0) in it:
// blue when ab < 0 or a'b' < 0 holds on the whole box (on the curve the two products never
// have opposite signs, so every curve point of the box is blue), red symmetrically, mixed
// when one is certified negative and the other positive (the box holds no non-umbilic curve
// point), purple only when ab and a'b' vanish identically, undecided otherwise.
class PairSign {
 public:
  PairSign(const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp);
  ~PairSign();
  PairSign(PairSign&&) noexcept;
  PairSign& operator=(PairSign&&) noexcept;
  RidgeSign at(const Rational& u, const Rational& v) const;
  // precision: Arb working precision in bits (retried at 4x when undecided).
  RidgeSign on(const Box& box, long precision = 128) const;

  // The same on segments [u0, u1] x {v} of one rational fibre: the four polynomials restricted
  // to v once, exactly, then univariate enclosures (far cheaper than on(box) per segment).
  class OnFibre {
   public:
    const Rational& v() const { return v_; }
    RidgeSign on(const Rational& u0, const Rational& u1, long precision = 128) const;

   private:
    friend class PairSign;
    struct Impl;
    Rational v_;
    std::shared_ptr<const Impl> impl_;
  };
  OnFibre on_fibre(const Rational& v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

RidgeSign sign_ridge(const RidgeCurve& r, const Rational& u, const Rational& v);
RidgeSign sign_ridge(const RidgeCurve& r, const Box& box);
RidgeSign sign_turn(const TurningCurve& t, const Rational& u, const Rational& v);
RidgeSign sign_turn(const TurningCurve& t, const Box& box);

// Exact signs (-1, 0, +1) at a rational point of the four directional derivatives of Lemma 4,
// up to positive factors: <dk1, v1> ~ a s + b, <dk1, w1> ~ a' s + b', <dk2, v2> ~ a s - b,
// <dk2, w2> ~ a' s - b' (v, w as vectors of the (u, v) plane, s = sqrt(p2)).
struct ExtremalitySigns {
  int dk1_v1, dk1_w1, dk2_v2, dk2_w2;
};
ExtremalitySigns extremality_signs(const RidgeCurve& r, const Rational& u, const Rational& v);
// The same for the Hessians of Lemma 6: Hess(k1)(v1,v1) ~ alpha s + beta, Hess(k1)(w1,w1) ~
// alpha' s + beta', Hess(k2)(v2,v2) ~ alpha s - beta, Hess(k2)(w2,w2) ~ alpha' s - beta'.
ExtremalitySigns hessian_signs(const RidgeCurve& r, const TurningCurve& t, const Rational& u, const Rational& v);
// Sign of x sqrt(z) + y for rationals, z >= 0.
int sign_of_root_form(const Rational& x, const Rational& z, const Rational& y);

// Size figures of a polynomial (for --stats).
struct PolyStats {
  long terms = 0, total_degree = -1, degree_u = -1, degree_v = -1, max_coeff_digits = 0;
};
PolyStats stats(const ZPoly& p);

}  // namespace jetridge::polysurf
