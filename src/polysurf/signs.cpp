// Sign_ridge (Def. 15) and Sign_turn (Def. 16): exact at rational points, certified
// with Arb balls on boxes; exact signs of the directional derivatives of Lemmas 4 and 6.
#include <jetridge/polysurf.hpp>

#include "polysurf/ball.hpp"

#include <arb.h>
#include <arb_fmpz_poly.h>
#include <flint/fmpz_poly.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <vector>

namespace jetridge::polysurf {

const char* to_string(RidgeSign s) {
  switch (s) {
    case RidgeSign::blue: return "blue";
    case RidgeSign::purple: return "purple";
    case RidgeSign::red: return "red";
    case RidgeSign::mixed: return "mixed";
    case RidgeSign::undecided: return "undecided";
  }
  return "?";
}

namespace {

using detail::Ball;
using detail::set_interval;

class BallPoly {
 public:
  explicit BallPoly(const ZPoly& p) {
    if (p.is_zero()) return;
    rows_.resize(static_cast<std::size_t>(p.degree_u() + 1));
    for (auto& r : rows_) fmpz_poly_init(&r);
    for (long t = 0; t < p.terms(); ++t)
      fmpz_poly_set_coeff_fmpz(&rows_[p.exp_u(t)], static_cast<slong>(p.exp_v(t)), p.coeff(t));
  }
  ~BallPoly() {
    for (auto& r : rows_) fmpz_poly_clear(&r);
  }
  BallPoly(const BallPoly&) = delete;
  BallPoly& operator=(const BallPoly&) = delete;
  BallPoly(BallPoly&& o) noexcept : rows_(std::move(o.rows_)) { o.rows_.clear(); }

  bool is_zero() const { return rows_.empty(); }

  void eval(arb_t out, const arb_t u, const arb_t v, slong prec) const {
    arb_zero(out);
    Ball row;
    for (std::size_t k = rows_.size(); k-- > 0;) {
      arb_mul(out, out, u, prec);
      _arb_fmpz_poly_evaluate_arb_horner(row.get(), rows_[k].coeffs, rows_[k].length, v, prec);
      arb_add(out, out, row.get(), prec);
    }
  }

 private:
  std::vector<fmpz_poly_struct> rows_;
};

// A polynomial with its gradient: enclosure on a box by Horner and by the mean value form
// p(c) + p_u(B)(u - c_u) + p_v(B)(v - c_v), intersected.
struct BoxPoly {
  BallPoly p, pu, pv;
  explicit BoxPoly(const ZPoly& q) : p(q), pu(q.du()), pv(q.dv()) {}

  // The sign of p on the whole box: -1, +1, 0 (p identically zero) or 2 (undecided).
  int sign(const arb_t U, const arb_t V, const arb_t cu, const arb_t cv, bool point, slong prec) const {
    if (p.is_zero()) return 0;
    Ball direct;
    p.eval(direct.get(), U, V, prec);
    if (!point) {
      Ball mv, g, d;
      p.eval(mv.get(), cu, cv, prec);
      pu.eval(g.get(), U, V, prec);
      arb_sub(d.get(), U, cu, prec);
      arb_addmul(mv.get(), g.get(), d.get(), prec);
      pv.eval(g.get(), U, V, prec);
      arb_sub(d.get(), V, cv, prec);
      arb_addmul(mv.get(), g.get(), d.get(), prec);
      Ball both;
      if (arb_intersection(both.get(), direct.get(), mv.get(), prec)) arb_swap(direct.get(), both.get());
    }
    if (arb_is_positive(direct.get())) return 1;
    if (arb_is_negative(direct.get())) return -1;
    return 2;
  }
};

int product_sign(int x, int y) {
  if (x == 0 || y == 0) return 0;
  if (x == 2 || y == 2) return 2;
  return x * y;
}

// On a box, from the signs of a, b, a', b' there (-1, +1, 0: identically zero, 2: undecided):
// blue when ab < 0 or a'b' < 0 holds on the whole box, red symmetrically, mixed when one is
// negative and the other positive, purple when both vanish identically.
RidgeSign on_box(const std::array<int, 4>& s) {
  const int ab = product_sign(s[0], s[1]), apbp = product_sign(s[2], s[3]);
  if (ab == -1 || apbp == -1) return (ab == 1 || apbp == 1) ? RidgeSign::mixed : RidgeSign::blue;
  if (ab == 1 || apbp == 1) return RidgeSign::red;
  if (ab == 0 && apbp == 0) return RidgeSign::purple;
  return RidgeSign::undecided;
}

// Def. 15 / 16 from the exact signs of ab and a'b'.
RidgeSign definition(int ab, int apbp) {
  if ((ab < 0 && apbp <= 0) || (ab <= 0 && apbp < 0)) return RidgeSign::blue;
  if ((ab > 0 && apbp >= 0) || (ab >= 0 && apbp > 0)) return RidgeSign::red;
  if (ab == 0 && apbp == 0) return RidgeSign::purple;
  return RidgeSign::mixed;
}

}  // namespace

struct PairSign::Impl {
  std::array<ZPoly, 4> exact;
  std::array<BoxPoly, 4> box;
  Impl(const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp)
      : exact{a, b, ap, bp}, box{BoxPoly(a), BoxPoly(b), BoxPoly(ap), BoxPoly(bp)} {}
};

PairSign::PairSign(const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp)
    : impl_(std::make_unique<Impl>(a, b, ap, bp)) {}
PairSign::~PairSign() = default;
PairSign::PairSign(PairSign&&) noexcept = default;
PairSign& PairSign::operator=(PairSign&&) noexcept = default;

RidgeSign PairSign::at(const Rational& u, const Rational& v) const {
  std::array<int, 4> s;
  for (int k = 0; k < 4; ++k) s[k] = impl_->exact[k].sign_at(u, v);
  return definition(s[0] * s[1], s[2] * s[3]);
}

RidgeSign PairSign::on(const Box& box, long precision) const {
  if (box.u0 > box.u1 || box.v0 > box.v1) throw std::invalid_argument("PairSign::on: empty box");
  const bool point = box.u0 == box.u1 && box.v0 == box.v1;
  if (point) return at(box.u0, box.v0);
  const Rational cu_q = (box.u0 + box.u1) / Rational(2), cv_q = (box.v0 + box.v1) / Rational(2);
  RidgeSign result = RidgeSign::undecided;
  for (slong prec = precision; prec <= 4 * precision; prec *= 4) {
    Ball U, V, cu, cv;
    set_interval(U.get(), box.u0, box.u1, prec);
    set_interval(V.get(), box.v0, box.v1, prec);
    arb_set_fmpq(cu.get(), cu_q.get(), prec);
    arb_set_fmpq(cv.get(), cv_q.get(), prec);
    std::array<int, 4> s;
    for (int k = 0; k < 4; ++k) s[k] = impl_->box[k].sign(U.get(), V.get(), cu.get(), cv.get(), false, prec);
    result = on_box(s);
    if (result != RidgeSign::undecided) break;
  }
  return result;
}

// One polynomial restricted to the fibre, with its derivative: the enclosure on [u0, u1] by
// Horner and by the mean value form g(c) + g'(U)(U - c), intersected.
struct PairSign::OnFibre::Impl {
  std::array<fmpz_poly_struct, 4> g, dg;
  std::array<bool, 4> zero{};
  Impl() {
    for (int k = 0; k < 4; ++k) fmpz_poly_init(&g[k]), fmpz_poly_init(&dg[k]);
  }
  ~Impl() {
    for (int k = 0; k < 4; ++k) fmpz_poly_clear(&g[k]), fmpz_poly_clear(&dg[k]);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  int sign(int k, const arb_t U, const arb_t c, const arb_t d, slong prec) const {
    if (zero[k]) return 0;
    Ball direct, mv, t;
    arb_fmpz_poly_evaluate_arb(direct.get(), &g[k], U, prec);
    arb_fmpz_poly_evaluate_arb(mv.get(), &g[k], c, prec);
    arb_fmpz_poly_evaluate_arb(t.get(), &dg[k], U, prec);
    arb_addmul(mv.get(), t.get(), d, prec);
    if (arb_intersection(t.get(), direct.get(), mv.get(), prec)) arb_swap(direct.get(), t.get());
    if (arb_is_positive(direct.get())) return 1;
    if (arb_is_negative(direct.get())) return -1;
    return 2;
  }
};

PairSign::OnFibre PairSign::on_fibre(const Rational& v) const {
  auto f = std::make_shared<OnFibre::Impl>();
  for (int k = 0; k < 4; ++k) {
    impl_->exact[k].restrict_to(&f->g[k], var_v, v);  // times den(v)^D > 0: the same signs
    fmpz_poly_derivative(&f->dg[k], &f->g[k]);
    f->zero[k] = fmpz_poly_is_zero(&f->g[k]);
  }
  OnFibre out;
  out.v_ = v;
  out.impl_ = std::move(f);
  return out;
}

RidgeSign PairSign::OnFibre::on(const Rational& u0, const Rational& u1, long precision) const {
  if (u0 > u1) throw std::invalid_argument("PairSign::OnFibre::on: empty segment");
  const Rational c = (u0 + u1) / Rational(2);
  RidgeSign result = RidgeSign::undecided;
  for (slong prec = precision; prec <= 4 * precision; prec *= 4) {
    Ball U, C, D;
    set_interval(U.get(), u0, u1, prec);
    arb_set_fmpq(C.get(), c.get(), prec);
    arb_sub(D.get(), U.get(), C.get(), prec);
    std::array<int, 4> s;
    for (int k = 0; k < 4; ++k) s[k] = impl_->sign(k, U.get(), C.get(), D.get(), prec);
    result = on_box(s);
    if (result != RidgeSign::undecided) break;
  }
  return result;
}

RidgeSign sign_ridge(const RidgeCurve& r, const Rational& u, const Rational& v) {
  return PairSign(r.a, r.b, r.ap, r.bp).at(u, v);
}
RidgeSign sign_ridge(const RidgeCurve& r, const Box& box) { return PairSign(r.a, r.b, r.ap, r.bp).on(box); }
RidgeSign sign_turn(const TurningCurve& t, const Rational& u, const Rational& v) {
  return PairSign(t.alpha, t.beta, t.alphap, t.betap).at(u, v);
}
RidgeSign sign_turn(const TurningCurve& t, const Box& box) {
  return PairSign(t.alpha, t.beta, t.alphap, t.betap).on(box);
}

int sign_of_root_form(const Rational& x, const Rational& z, const Rational& y) {
  if (z.sign() < 0) throw std::domain_error("sign_of_root_form: negative radicand");
  const int sx = z.is_zero() ? 0 : x.sign(), sy = y.sign();
  if (sx == 0) return sy;
  if (sy == 0 || sx == sy) return sx;
  // Opposite signs: compare x^2 z with y^2.
  const Rational lhs = x * x * z, rhs = y * y;
  if (lhs > rhs) return sx;
  if (lhs < rhs) return sy;
  return 0;
}

namespace {
ExtremalitySigns root_form_signs(const ZPoly& p2, const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp,
                                 const Rational& u, const Rational& v) {
  const Rational z = p2.evaluate(u, v), x = a.evaluate(u, v), y = b.evaluate(u, v);
  const Rational xp = ap.evaluate(u, v), yp = bp.evaluate(u, v);
  return {sign_of_root_form(x, z, y), sign_of_root_form(xp, z, yp), sign_of_root_form(x, z, -y),
          sign_of_root_form(xp, z, -yp)};
}
}  // namespace

ExtremalitySigns extremality_signs(const RidgeCurve& r, const Rational& u, const Rational& v) {
  return root_form_signs(r.p2, r.a, r.b, r.ap, r.bp, u, v);
}

ExtremalitySigns hessian_signs(const RidgeCurve& r, const TurningCurve& t, const Rational& u, const Rational& v) {
  return root_form_signs(r.p2, t.alpha, t.beta, t.alphap, t.betap, u, v);
}

}  // namespace jetridge::polysurf
