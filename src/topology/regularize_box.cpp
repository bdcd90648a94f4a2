// Step 2 (thesis §7.7.4): regularization of the study boxes.
//
// A box is regular when the curve meets its border exactly as many times as the study point
// has half-branches, on the top and bottom sides only. Then the box holds no other arc: any
// other arc inside would be monotone in v (its critical points would be study points) and
// add two crossings. Near a critical point the curve is v - v* ~ c (u - u*)^2, so the box
// must be much flatter than wide: it is shrunk in v, and in u only when an extra arc crosses it
// (more crossings than branches). A side crossing is cured by shrinking v alone: the study
// point's own branches then leave by the top and bottom, and another arc meets the side at
// some other v, soon outside the box (it then crosses top and bottom: an extra arc). Shrinking u
// there too would undo the flattening (v - v* ~ (u - u*)^2); it is only a last resort.
//
// Interior study points whose box the caller can refine (StudyBox::refine, from the exact
// eliminant of the umbilics and study points) need no exclusion: candidate boxes are built
// around ever narrower boxes p of the point, widened in u (doubling) and flattened in v
// (quartering) so that height << |slope| * width for every branch, and narrowed in u again
// when an extra arc crosses. The certificate is only this, checked on each candidate B:
//  - B contains p, hence the point (p is certified by the eliminant);
//  - B is disjoint from every other study point's box, so B holds no other point where f = f_u
//    = 0 and no border point: every root on its top and bottom is a transverse crossing;
//  - the exact root counts on the four sides: none on the left and right, expected_degree on
//    top and bottom. The point's half-branches are monotone in v away from it, so each leaves
//    by the top or the bottom; any other arc would add two crossings.
// How p, the widths and heights are chosen only picks the candidates.
//
// Interior study points (umbilics, purple, critical) are common zeros of f and f_u: the cells
// of a quadtree of the box where Arb cannot exclude both contain the point, and their hull
// is the next box (certified: the point is in some surviving cell). Border points are roots
// of f(u0, v), refined exactly.
#include "topology/topology_detail.hpp"

#include "polysurf/budget.hpp"

#include "polysurf/centred_form.hpp"

#include <cstdio>
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace jetridge::polysurf::topology {

namespace {

using detail::CentredForm;

struct Crossings {
  int top = 0, bottom = 0;
  bool sides_clear = true;
};

bool on_left_side(const StudyBox& sb, const Box& d) { return sb.kind == VertexKind::border && sb.box.u0 == d.u0; }

// A side u = q of the box: no root on [v0, v1], or (the border point's side) exactly one,
// strictly inside.
bool side_clear(const ZPoly& f, const Rational& q, const Box& b, bool border_side) {
  const auto roots = fibre_roots(f, var_u, q, b.v0, b.v1);
  if (!border_side) return roots.empty();
  if (roots.size() != 1) return false;
  return f.sign_at(q, b.v0) != 0 && f.sign_at(q, b.v1) != 0;
}

Crossings crossings(const ZPoly& f, const Box& b, bool left_border, bool right_border) {
  Crossings c;
  c.sides_clear = side_clear(f, b.u0, b, left_border) && side_clear(f, b.u1, b, right_border);
  if (!c.sides_clear) return c;
  // The corners are not roots (sides clear), so the closed intervals count the open sides.
  c.top = static_cast<int>(fibre_roots(f, var_v, b.v1, b.u0, b.u1).size());
  c.bottom = static_cast<int>(fibre_roots(f, var_v, b.v0, b.u0, b.u1).size());
  return c;
}

Box split(const Box& b, int k) {
  const Rational two(2);
  const Rational um = (b.u0 + b.u1) / two, vm = (b.v0 + b.v1) / two;
  Box c = b;
  if (k & 1) c.u0 = um; else c.u1 = um;
  if (k & 2) c.v0 = vm; else c.v1 = vm;
  return c;
}

// The hull of the cells, `depth` halvings deep, where f and f_u may both vanish.
Box exclusion_hull(const CentredForm& g, const CentredForm& gu, const Box& box, int depth) {
  std::vector<Box> cells{box}, next;
  for (int level = 0; level < depth && cells.size() <= 256; ++level) {
    next.clear();
    for (const Box& c : cells)
      for (int k = 0; k < 4; ++k) {
        Box s = split(c, k);
        if (g.may_vanish(s) && gu.may_vanish(s)) next.push_back(std::move(s));
      }
    if (next.empty()) throw TopologyError("a study box holds no point where f = f_u = 0");
    cells.swap(next);
  }
  Box h = cells[0];
  for (const Box& c : cells) {
    if (c.u0 < h.u0) h.u0 = c.u0;
    if (c.u1 > h.u1) h.u1 = c.u1;
    if (c.v0 < h.v0) h.v0 = c.v0;
    if (c.v1 > h.v1) h.v1 = c.v1;
  }
  return h;
}

slong local_precision(const ZPoly& f) {
  slong bits = 0;
  for (long i = 0; i < f.terms(); ++i) bits = std::max<slong>(bits, fmpz_bits(f.coeff(i)));
  return bits + 64 + 8 * (f.degree_u() + f.degree_v());
}

std::string where(const StudyBox& sb) {
  return std::string(to_string(sb.kind)) + " point near (" + std::to_string(((sb.box.u0 + sb.box.u1) / Rational(2)).to_double()) +
         ", " + std::to_string(((sb.box.v0 + sb.box.v1) / Rational(2)).to_double()) + ")";
}

RegularBox regularize_border(const ZPoly& f, const Box& d, const StudyBox& sb, int max_rounds, bool force_v) {
  const bool left = on_left_side(sb, d);
  const Rational side = left ? d.u0 : d.u1;
  XPoly g;
  f.restrict_to(g.get(), var_u, side);
  if (fmpz_poly_is_zero(g.get())) throw TopologyError("the curve contains the side u = " + side.str() + " (not generic)");
  Box cur = sb.box;
  if (cur.v0 < d.v0) cur.v0 = d.v0;
  if (cur.v1 > d.v1) cur.v1 = d.v1;
  auto roots = real_roots(g.get(), cur.v0, cur.v1);
  if (roots.size() != 1)
    throw TopologyError(where(sb) + ": its box meets the side in " + std::to_string(roots.size()) + " points, not 1");
  RealRoot r = roots[0];
  int side_fail = 0;
  const Rational two(2), four(4);
  for (int round = 0; round <= max_rounds; ++round) {
    detail::poll();
    const Crossings c = crossings(f, cur, left, !left);
    const bool inside = d.v0 < cur.v0 && cur.v1 < d.v1;
    if ((round > 0 || !force_v) && inside && c.sides_clear && c.top + c.bottom == 1) {
      RegularBox rb{StudyBox{cur, sb.kind, sb.refine}, c.bottom, c.top, round};
      return rb;
    }
    const bool shrink_u = (c.sides_clear && c.top + c.bottom > 1) || side_fail >= 12;
    side_fail = c.sides_clear ? 0 : side_fail + 1;
    // v: the root's interval, at most half the height (an exact root gets a small margin).
    const Rational h = cur.v1 - cur.v0;
    if (!r.exact()) refine_root(g.get(), r, h / two);
    if (r.exact()) {
      cur.v0 = r.lo - h / four;
      cur.v1 = r.lo + h / four;
    } else {
      cur.v0 = r.lo;
      cur.v1 = r.hi;
    }
    if (shrink_u) {
      if (left) cur.u1 = cur.u0 + (cur.u1 - cur.u0) / two;
      else cur.u0 = cur.u1 - (cur.u1 - cur.u0) / two;
      side_fail = 0;
    }
  }
  throw TopologyError(where(sb) + ": the box did not regularize in " + std::to_string(max_rounds) + " rounds");
}

std::string shortest(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

bool meet(const Box& a, const Box& b) { return !(a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0); }

// One end of a candidate's interval, a short dyadic in [near - 2r, near - r] (r > 0, towards
// lower values; use -r for the other end), not beyond the domain's `limit`: short numbers keep
// the exact fibre restrictions small.
Rational candidate_end(const Rational& near, const Rational& r, const Rational& limit, bool lower) {
  const Rational a = lower ? near - r - r : near + r, b = lower ? near - r : near + r + r;
  if (lower ? limit >= b : limit <= a) return limit;
  return dyadic_between(lower ? std::max(a, limit) : a, lower ? b : std::min(b, limit));
}

RegularBox regularize_refinable(const ZPoly& f, const Box& d, const StudyBox& sb, int max_rounds, bool force_v,
                                const std::vector<StudyBox>& others) {
  const int expected = expected_degree(sb.kind);
  const Rational two(2), four(4);
  std::vector<Box> other(others.size());
  for (std::size_t k = 0; k < others.size(); ++k) other[k] = others[k].box;
  // A regular box flattened around the point stays regular: force_v keeps its width.
  Rational W = force_v ? (sb.box.u1 - sb.box.u0) / two : std::max(sb.box.u1 - sb.box.u0, sb.box.v1 - sb.box.v0);
  Rational h = (sb.box.v1 - sb.box.v0) / (force_v ? four : two);  // W, h: half-width, half-height
  if (W.sign() <= 0) W = (d.u1 - d.u0) / Rational(1 << 20);
  if (h.sign() <= 0) h = W;
  bool grow = !force_v;  // until an extra arc or another point's box is met
  std::string side_hit;  // the side of D the last refined box crossed
  for (int round = 0; round <= max_rounds; ++round) {
    detail::poll();
    const Rational w = std::min(W, h) / four;
    const Box p = sb.refine(w);
    if (p.u1 - p.u0 > w || p.v1 - p.v0 > w)
      throw TopologyError(where(sb) + ": its box cannot be refined to width " + std::to_string(w.to_double()));
    // Near a side of D: a narrower box of the point. A point on a side (to within the
    // narrowest box) is on D's boundary, where the thesis's method (D open, the curve meeting
    // its sides transversally at border points) does not apply.
    side_hit.clear();
    if (p.u0 < d.u0) side_hit = "u = " + d.u0.str();
    if (d.u1 < p.u1) side_hit = "u = " + d.u1.str();
    if (p.v0 < d.v0) side_hit = "v = " + d.v0.str();
    if (d.v1 < p.v1) side_hit = "v = " + d.v1.str();
    if (!side_hit.empty()) {
      W = W / two;
      h = h / two;
      continue;
    }
    const Rational um = (p.u0 + p.u1) / two, vm = (p.v0 + p.v1) / two;
    const Box b{candidate_end(um, W, d.u0, true), candidate_end(um, W, d.u1, false), candidate_end(vm, h, d.v0, true),
                candidate_end(vm, h, d.v1, false)};
    if (!(b.u0 <= p.u0 && p.u1 <= b.u1 && b.v0 <= p.v0 && p.v1 <= b.v1))
      throw std::logic_error("regularize_box: a candidate box misses the point");
    bool clash = false;
    for (std::size_t k = 0; k < other.size(); ++k)
      if (meet(b, other[k])) {
        clash = true;
        if (others[k].refine) other[k] = others[k].refine(std::max(other[k].u1 - other[k].u0, other[k].v1 - other[k].v0) / four);
      }
    if (clash) {  // narrower and flatter
      W = W / two;
      h = h / two;
      grow = false;
      continue;
    }
    if (!(d.v0 < b.v0 && b.v1 < d.v1)) {
      h = h / four;
      continue;
    }
    const Crossings c = crossings(f, b, false, false);
    if (c.sides_clear && c.top + c.bottom == expected) return RegularBox{StudyBox{b, sb.kind, sb.refine}, c.bottom, c.top, round};
    if (c.sides_clear && c.top + c.bottom > expected) {  // an extra arc crosses: narrower
      W = W / two;
      grow = false;
    } else {  // a branch leaves by a side: flatter, and wider while nothing else is met
      h = h / four;
      if (grow) W = W * two;
    }
  }
  if (!side_hit.empty())
    throw TopologyError(where(sb) + " is on the side " + side_hit + " of the domain (its box of width " +
                        shortest((std::min(W, h) / four).to_double()) +
                        " still crosses it): a study point on the domain's boundary, which the method of chapter 7 "
                        "(an open domain whose sides the curve crosses transversally) does not handle; choose a domain "
                        "whose sides do not pass through it");
  throw TopologyError(where(sb) + ": the box did not regularize in " + std::to_string(max_rounds) + " rounds");
}

}  // namespace

// The stretched box holds the old one, hence the point; with no other study point in it the
// exact counts decide, as for any candidate.
bool stretch_to_strip(const ZPoly& f, const Box& d, RegularBox& rb, const Rational& a, const Rational& b) {
  Box x = rb.study.box;
  if (!(a <= x.v0 && x.v1 <= b && d.v0 < a && b < d.v1)) return false;
  x.v0 = a;
  x.v1 = b;
  const bool border = rb.study.kind == VertexKind::border, left = border && on_left_side(rb.study, d);
  const Crossings c = crossings(f, x, left, border && !left);
  if (!c.sides_clear || c.top + c.bottom != expected_degree(rb.study.kind)) return false;
  rb.study.box = std::move(x);
  rb.below = c.bottom;
  rb.above = c.top;
  return true;
}

RegularBox regularize_box(const ZPoly& f, const Box& d, const StudyBox& sb, int max_rounds, bool force_v,
                          const std::vector<StudyBox>& others) {
  if (sb.kind == VertexKind::border) return regularize_border(f, d, sb, max_rounds, force_v);
  if (sb.refine) return regularize_refinable(f, d, sb, max_rounds, force_v, others);
  Box cur = sb.box;
  if (cur.u0 < d.u0) cur.u0 = d.u0;
  if (cur.u1 > d.u1) cur.u1 = d.u1;
  if (cur.v0 < d.v0) cur.v0 = d.v0;
  if (cur.v1 > d.v1) cur.v1 = d.v1;
  const int expected = expected_degree(sb.kind);
  slong prec = local_precision(f), eval_prec = 192;
  auto make = [&](std::unique_ptr<CentredForm>& g, std::unique_ptr<CentredForm>& gu) {
    g = std::make_unique<CentredForm>(f, cur, prec, eval_prec);
    gu = std::make_unique<CentredForm>(g->derivative_u());
  };
  std::unique_ptr<CentredForm> g, gu;
  make(g, gu);
  int side_fail = 0, stalled = 0;
  for (int round = 0; round <= max_rounds; ++round) {
    detail::poll();
    const Crossings c = crossings(f, cur, false, false);
    const bool inside = d.v0 < cur.v0 && cur.v1 < d.v1;
    if ((round > 0 || !force_v) && inside && c.sides_clear && c.top + c.bottom == expected)
      return RegularBox{StudyBox{cur, sb.kind, sb.refine}, c.bottom, c.top, round};
    const bool shrink_u = (c.sides_clear && c.top + c.bottom > expected) || side_fail >= 12;
    side_fail = c.sides_clear ? 0 : side_fail + 1;
    const Box h = exclusion_hull(*g, *gu, cur, 6);
    const bool progress = h.v1 - h.v0 < cur.v1 - cur.v0 || (shrink_u && h.u1 - h.u0 < cur.u1 - cur.u0);
    cur.v0 = h.v0;
    cur.v1 = h.v1;
    if (shrink_u) {
      cur.u0 = h.u0;
      cur.u1 = h.u1;
      side_fail = 0;
    }
    if (!progress && ++stalled >= 2) {  // Arb could not exclude: more bits, centred on the box
      prec *= 2;
      eval_prec *= 2;
      make(g, gu);
      stalled = 0;
    }
  }
  throw TopologyError(where(sb) + ": the box did not regularize in " + std::to_string(max_rounds) + " rounds");
}

}  // namespace jetridge::polysurf::topology
