// Internal to polysurf: the solutions of a bivariate zero-dimensional system, fibre by fibre
// (the fibres are the lines v = const; u is eliminated), exactly (thesis §7.7.3, §7.11).
//
// For a pair (F, G) with u eliminated by subresultants (bivariate_solve.hpp), the square-free
// resultant R* splits into (triangular decomposition):
//  - fibres with exactly one common point: R_1 (first subresultant coefficient s11 != 0 there,
//    u = -s10 / s11), and the fibres of R_2 (s11 = 0, s22 != 0: the fibre gcd is S_2, degree 2)
//    where S_2 is a square (discriminant s21^2 - 4 s20 s22 = 0: one double point, u = -s21 / 2 s22);
//    each is a ParamPiece, one point per root of its polynomial E, by gcds in Z[v] only;
//  - the other fibres ("special": several distinct points, or both leading coefficients zero, where
//    the subresultants do not specialize): few, factored over Q, and solved exactly in the number
//    field K = Q[v] / (f) of each irreducible factor f by gcds in K[u]: a FieldPiece.
// No genericity assumption: every configuration of a fibre is decided exactly.
#pragma once

#include "polysurf/bivariate_solve.hpp"

#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_roots.hpp>

#include <flint/fmpq_poly.h>

#include <string>
#include <utility>
#include <vector>

namespace jetridge::polysurf::detail {

// RAII fmpq_poly (an element of Q[v], or of K = Q[v] / (f) when reduced).
class QX {
 public:
  QX() { fmpq_poly_init(p_); }
  QX(const QX& o) : QX() { fmpq_poly_set(p_, o.p_); }
  QX& operator=(const QX& o) {
    fmpq_poly_set(p_, o.p_);
    return *this;
  }
  ~QX() { fmpq_poly_clear(p_); }
  fmpq_poly_struct* get() { return p_; }
  const fmpq_poly_struct* get() const { return p_; }
  bool is_zero() const { return fmpq_poly_is_zero(p_); }

 private:
  fmpq_poly_t p_;
};

// One point per root v0 of the square-free E: u = -n(v0) / d(v0), d(v0) != 0.
struct ParamPiece {
  XPoly E, n, d;
};

// The points {f(v) = 0, g(v, u) = 0}: f irreducible over Q, g square-free in u over
// K = Q[v] / (f). g's coefficients are integer polynomials in w = lc(f) v reduced modulo the monic
// fw(w) = lc(f)^(deg f - 1) f(w / lc(f)) (see fibres.cpp); its leading coefficient is nonzero in K.
// deg f * deg g points.
struct FieldPiece {
  XPoly f;
  std::vector<XPoly> g;  // g[i] coefficient of u^i
  long degree() const { return static_cast<long>(g.size()) - 1; }
};

struct Pieces {
  std::vector<ParamPiece> params;
  std::vector<FieldPiece> fields;
  long count() const;  // distinct complex solutions
};

// A pair with u eliminated and its fibres decomposed (kmax = 2 also splits R_2).
struct PairFibres {
  std::string name;
  XPoly Rs;                         // square-free resultant (with the roots shared by both leading coefficients)
  std::vector<ParamPiece> singles;  // pairwise coprime; one common point per root
  XPoly special;                    // Rs / (the singles' E): the other fibres
  double seconds = 0;
};
// Throws StudyError when the pair is unusable (equal degrees, common factor, not normal).
PairFibres decompose_pair(const ZPoly& F, const ZPoly& G, const std::string& name, int kmax, int threads);

// s10 t11 - t10 s11: zero at a common root v0 of two pieces iff their points coincide.
XPoly cross(const XPoly& s10, const XPoly& s11, const XPoly& t10, const XPoly& t11);

// The roots v0 of the square-free B (d nonzero there) at which every polynomial vanishes at the
// point u = -n(v0) / d(v0): exact arithmetic in Q[v] / (B) (B of small degree).
XPoly vanishing_at_point(const XPoly& B, const XPoly& n, const XPoly& d, const std::vector<const ZPoly*>& polys);

// The points of x at which the pair Y's polynomials (and `polys`, all of the system) vanish:
// by coincidence with Y's single points (gcds), exactly on Y's special fibres.
ParamPiece impose(const ParamPiece& x, const PairFibres& Y, const std::vector<const ZPoly*>& polys);

// The solutions of `polys` (all of the system) on the fibres of the square-free B (small):
// B factored, gcd of the polynomials in K[u] for each irreducible factor. Throws StudyError when
// B has degree > max_degree, or when every polynomial vanishes on a whole fibre (the system is
// not zero-dimensional there) — except, when `v_range` is given, on fibres with no real root in
// [v_range.first, v_range.second]: such a curve component along a fibre outside the domain
// holds no point the topology in D needs, so its factor is left out and multiplied into
// `outside_fibres` (when given).
std::vector<FieldPiece> solve_on_fibres(const XPoly& B, const std::vector<const ZPoly*>& polys, long max_degree = 400,
                                        const std::pair<Rational, Rational>* v_range = nullptr,
                                        XPoly* outside_fibres = nullptr);

// Localization: the solutions minus the points of an earlier system T (its pieces and its
// polynomials; T's points are exactly the common zeros of t_polys on T's fibres).
void remove_points(Pieces& s, const Pieces& T, const std::vector<const ZPoly*>& t_polys);

// The real points of a field piece on the fibre of one real root v of f (an isolating interval,
// refined here): the real roots u of g(v0, u), certified with Arb (isolating discs, each the only
// one meeting its conjugate, so its root is real), each u-interval at most `width` and decided
// inside or outside [u0, u1] (a root exactly on a side is found exactly); the v-interval is
// decided against [v0, v1] too.
struct FieldPoint {
  Box box;
  bool u_exact = false;
};
std::vector<FieldPoint> field_points_on_fibre(const FieldPiece& fp, RealRoot v, const Rational& width, const Domain& dom);

}  // namespace jetridge::polysurf::detail
