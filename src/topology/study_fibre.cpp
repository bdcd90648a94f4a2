// Step 3 (thesis §7.7.5): the regular points of a study fibre.
//
// The fibre v = alpha of the study point is known only inside the strip [a, b] of its regular
// box (or boxes: points on one fibre share a strip, side by side). Outside the boxes the curve
// has no critical point in the strip (every critical point is a study point, and the strips
// are disjoint) and does not meet the sides of D (border points
// are study points too), so each arc there is monotone in v and crosses the strip from the
// bottom fibre v = a to the top fibre v = b; arcs do not cross, so the k-th root of f(u, a)
// left of the box and the k-th root of f(u, b) are the ends of one arc. This needs only exact
// roots on two rational fibres (no interval polynomial). Each arc gets a certified box
// [u-, u+] x [a, b]: no root of f(u-, v), f(u+, v) on [a, b], so the arc stays between.
#include "topology/topology_detail.hpp"

#include <algorithm>
#include <string>

namespace jetridge::polysurf::topology {

namespace {

RealRoot refined(const ZPoly& f, const Rational& v, RealRoot r, const Rational& w) {
  XPoly g;
  f.restrict_to(g.get(), var_v, v);
  refine_root(g.get(), r, w);
  return r;
}

// The arcs between bot[i] (on v = a) and top[i] (on v = b) in the part [lo, hi] of the strip.
void arc_boxes(const ZPoly& f, const Rational& a, const Rational& b, const Rational& lo, const Rational& hi,
               const std::vector<RealRoot>& bot, const std::vector<RealRoot>& top, std::vector<FibrePoint>& out) {
  const std::size_t n = bot.size();
  if (n == 0) return;
  Rational w = (hi - lo) / Rational(1 << 16);  // vertices drawn near their points
  const Rational strip = (b - a) * Rational(1024);
  if (strip < w) w = strip;
  auto clear = [&](const Rational& u) { return fibre_roots(f, var_u, u, a, b).empty(); };
  for (int attempt = 0; attempt < 24; ++attempt, w = w / Rational(16)) {
    // The hull of each arc's two ends, then widened (the arc may bulge out of it) until no root
    // on its vertical sides, without meeting the next arc's hull.
    std::vector<Box> hull(n);
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      const RealRoot rb = refined(f, a, bot[i], w), rt = refined(f, b, top[i], w);
      hull[i] = Box{std::min(rb.lo, rt.lo), std::max(rb.hi, rt.hi), a, b};
      if (i > 0 && !(hull[i - 1].u1 < hull[i].u0)) ok = false;
    }
    std::vector<Box> boxes;
    for (std::size_t i = 0; i < n && ok; ++i) {
      const Rational left_limit = i > 0 ? boxes[i - 1].u1 : lo, right_limit = i + 1 < n ? hull[i + 1].u0 : hi;
      bool found = false;
      for (Rational m = w / Rational(8); !found && m < hi - lo; m = m * Rational(2)) {
        Box x = hull[i];
        x.u0 = std::max(x.u0 - m, lo);
        x.u1 = std::min(x.u1 + m, hi);
        if ((i > 0 && !(left_limit < x.u0)) || (i + 1 < n && !(x.u1 < right_limit))) break;
        // lo and hi are sides already known clear (D's side or the study box's).
        found = (x.u0 == lo || clear(x.u0)) && (x.u1 == hi || clear(x.u1));
        if (found) boxes.push_back(std::move(x));
      }
      ok = found;
    }
    if (!ok) continue;
    for (Box& x : boxes) out.push_back(FibrePoint{std::move(x), VertexKind::regular, 1, 1});
    return;
  }
  throw TopologyError("the regular arcs of the strip v in [" + a.str() + ", " + b.str() + "] do not separate");
}

void regular_part(const ZPoly& f, const Rational& a, const Rational& b, const Rational& lo, const Rational& hi,
                  std::vector<FibrePoint>& out) {
  if (!(lo < hi)) return;
  const auto bot = fibre_roots(f, var_v, a, lo, hi), top = fibre_roots(f, var_v, b, lo, hi);
  if (bot.size() != top.size())
    throw TopologyError("strip v in [" + a.str() + ", " + b.str() + "], u in [" + lo.str() + ", " + hi.str() + "]: " +
                        std::to_string(bot.size()) + " roots below, " + std::to_string(top.size()) +
                        " above (a study point is missing)");
  arc_boxes(f, a, b, lo, hi, bot, top, out);
}

}  // namespace

FibrePoints study_fibre(const ZPoly& f, const Box& d, const std::vector<RegularBox>& strip) {
  const Rational &a = strip.front().study.box.v0, &b = strip.front().study.box.v1;
  const auto border_at = [&](const Rational& side) {
    for (const RegularBox& rb : strip)
      if (rb.study.kind == VertexKind::border && (side == d.u0 ? rb.study.box.u0 == d.u0 : rb.study.box.u1 == d.u1))
        return true;
    return false;
  };
  const bool left = border_at(d.u0), right = border_at(d.u1);
  for (const auto& [side, own] : {std::pair{&d.u0, left}, std::pair{&d.u1, right}})
    if (!own && !fibre_roots(f, var_u, *side, a, b).empty())
      throw TopologyError("the curve meets the side u = " + side->str() + " in the strip v in [" + a.str() + ", " +
                          b.str() + "] (a border point is missing)");
  FibrePoints fp;
  fp.v0 = a;
  fp.v1 = b;
  fp.study = true;
  // The regular arcs between D's sides and the study boxes (side by side, by increasing u).
  Rational lo = d.u0;
  for (const RegularBox& rb : strip) {
    const Box& B = rb.study.box;
    if (B.v0 != a || B.v1 != b) throw std::logic_error("study_fibre: the boxes of one strip differ in v");
    if (!(lo <= B.u0)) throw std::logic_error("study_fibre: the boxes of one strip overlap in u");
    regular_part(f, a, b, lo, B.u0, fp.points);
    fp.points.push_back(FibrePoint{B, rb.study.kind, rb.below, rb.above});
    lo = B.u1;
  }
  regular_part(f, a, b, lo, d.u1, fp.points);
  return fp;
}

// Step 4 (thesis §7.7.6): a rational fibre, its roots exact.
FibrePoints intermediate_fibre(const ZPoly& f, const Box& d, const Rational& delta) {
  FibrePoints fp;
  fp.v0 = fp.v1 = delta;
  XPoly g;
  f.restrict_to(g.get(), var_v, delta);
  const Rational width = (d.u1 - d.u0) / Rational(1 << 16);  // so that drawings put vertices near their points
  for (RealRoot r : fibre_roots(f, var_v, delta, d.u0, d.u1)) {
    refine_root(g.get(), r, width);
    if (r.lo == d.u0 || r.hi == d.u1) {
      const Rational& side = r.lo == d.u0 ? d.u0 : d.u1;
      if (f.sign_at(side, delta) == 0) {
        if (delta != d.v0 && delta != d.v1)  // on a side u = const: a border point, whose strip holds it
          throw TopologyError("the curve meets the side u = " + side.str() + " at v = " + delta.str() +
                              " outside the border points' strips (a border point is missing)");
        // A corner (transversal, checked by curve_topology): the arc's tangent (f_v, -f_u) points
        // into D from the bottom-left and top-right corners iff f_u, f_v differ in sign, from the
        // other two iff they agree. Otherwise the curve only touches D there (an isolated point).
        const int su = f.du().sign_at(side, delta), sv = f.dv().sign_at(side, delta);
        const bool rising = su != sv;  // dv/du = -f_u / f_v > 0
        const bool into = (side == d.u0) == (delta == d.v0) ? rising : !rising;
        if (!into)
          throw TopologyError("the curve touches D only at its corner (" + side.str() + ", " + delta.str() +
                              ") (an isolated point of the curve in D: not handled)");
      }
    }
    FibrePoint p;
    p.box = Box{r.lo, r.hi, delta, delta};
    p.kind = delta == d.v0 || delta == d.v1 ? VertexKind::border : VertexKind::regular;
    p.below = delta == d.v0 ? 0 : 1;
    p.above = delta == d.v1 ? 0 : 1;
    fp.points.push_back(std::move(p));
  }
  return fp;
}

}  // namespace jetridge::polysurf::topology
