// G against the certified plot (polysurf_plot.hpp, §7.8): every edge of G, refined where needed
// into a polyline through the curve's points on rational fibres between its ends (the k-th root
// of the fibre for the k-th edge between two fibres), stays within lit pixels (or their
// neighbours, for the chords); every vertex box meets a lit pixel; every sampled fibre has as
// many roots as G has edges there. A wrong connection makes the polyline jump across unlit pixels.
#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_topology.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "topology/topology_detail.hpp"

namespace ps = jetridge::polysurf;
using ps::Rational;
using ps::VertexKind;

namespace {

ps::ZPoly U() { return ps::ZPoly::u(); }
ps::ZPoly V() { return ps::ZPoly::v(); }
ps::ZPoly C(long c) { return ps::ZPoly(c); }
ps::Box around(Rational u, Rational v, Rational r) { return ps::Box{u - r, u + r, v - r, v + r}; }

struct Pt {
  double u, v;
};

void check_against_plot(const ps::ZPoly& f, const ps::Box& d, const ps::RidgeGraph& g, int n) {
  const ps::Domain dom{d.u0, d.u1, d.v0, d.v1};
  ps::PlotOptions po;
  po.resolution = n;
  po.threads = 1;
  const ps::CertifiedPlot plot = ps::certified_plot(ps::normalize_to_unit_square(f, dom), po);
  const double u0 = d.u0.to_double(), su = d.u1.to_double() - u0, v0 = d.v0.to_double(), sv = d.v1.to_double() - v0;
  auto pixel = [&](double x, double lo, double s) { return std::clamp(static_cast<int>(std::floor((x - lo) / s * n)), 0, n - 1); };
  auto near_lit = [&](const Pt& p) {
    const int i = pixel(p.u, u0, su), j = pixel(p.v, v0, sv);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (i + di >= 0 && i + di < n && j + dj >= 0 && j + dj < n && plot.lit(i + di, j + dj)) return true;
    return false;
  };
  // Vertex boxes: the pixels of their corners (a box is far smaller than a pixel here).
  for (const ps::GraphVertex& x : g.vertices) {
    const int i0 = pixel(x.box.u0.to_double(), u0, su), i1 = pixel(x.box.u1.to_double(), u0, su);
    const int j0 = pixel(x.box.v0.to_double(), v0, sv), j1 = pixel(x.box.v1.to_double(), v0, sv);
    bool lit = false;
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) lit = lit || plot.lit(i, j);
    EXPECT_TRUE(lit) << ps::to_string(x.kind) << " at " << x.u.to_double() << ", " << x.v.to_double();
  }
  // Edges, fibre gap by fibre gap, in slot order: the chord from P (at v = va) to Q (at vb)
  // is checked at steps of a quarter pixel; where it leaves the lit pixels (a curved arc), it is
  // split at the curve's point of the same slot on the rational fibre (va + vb) / 2, down to
  // 2^-24 of the gap. An edge to the wrong vertex never passes: its ends stay apart.
  auto chord_lit = [&](const Pt& p, const Pt& r) {
    const double len = std::hypot((r.u - p.u) / su, (r.v - p.v) / sv) * n;
    const int steps = 1 + static_cast<int>(4 * len);
    for (int w = 0; w <= steps; ++w) {
      const double t = static_cast<double>(w) / steps;
      if (!near_lit({p.u + t * (r.u - p.u), p.v + t * (r.v - p.v)})) return false;
    }
    return true;
  };
  long segments = 0;
  std::function<bool(const Rational&, const Pt&, const Rational&, const Pt&, std::size_t, std::size_t, int)> arc_lit =
      [&](const Rational& va, const Pt& p, const Rational& vb, const Pt& q, std::size_t slot, std::size_t slots, int depth) {
        if (chord_lit(p, q)) return ++segments, true;
        if (depth == 24) return false;
        const Rational vm = (va + vb) / Rational(2);
        auto roots = ps::topology::fibre_roots(f, ps::var_v, vm, d.u0, d.u1);
        if (roots.size() != slots) return false;  // the gap holds another number of arcs than G says
        ps::topology::XPoly r;
        f.restrict_to(r.get(), ps::var_v, vm);
        ps::refine_root(r.get(), roots[slot], (d.u1 - d.u0) / Rational(64L * n));
        const Pt m{((roots[slot].lo + roots[slot].hi) / Rational(2)).to_double(), vm.to_double()};
        return arc_lit(va, p, vm, m, slot, slots, depth + 1) && arc_lit(vm, m, vb, q, slot, slots, depth + 1);
      };
  std::size_t e = 0;
  while (e < g.edges.size()) {
    const int k = g.vertices[g.edges[e].a].fibre;
    std::size_t end = e;
    while (end < g.edges.size() && g.vertices[g.edges[end].a].fibre == k) ++end;
    for (std::size_t s = e; s < end; ++s) {
      const ps::GraphVertex &a = g.vertices[g.edges[s].a], &b = g.vertices[g.edges[s].b];
      EXPECT_TRUE(arc_lit(g.fibres[k].v1, {a.u.to_double(), a.v.to_double()}, g.fibres[k + 1].v0,
                          {b.u.to_double(), b.v.to_double()}, s - e, end - e, 0))
          << "edge " << s << " from (" << a.u.to_double() << ", " << a.v.to_double() << ") leaves the lit pixels";
    }
    e = end;
  }
  EXPECT_GT(segments, 0);
}

}  // namespace

TEST(PlotAgreement, CircleEllipseAndTriplePoint) {
  {
    const ps::ZPoly f = C(4) * U() * U() + C(4) * V() * V() - C(1);
    const ps::Box d{-1, 1, -1, 1};
    const auto g = ps::curve_topology(f, d, {{around(0, Rational(-1, 2), Rational(1, 100)), VertexKind::critical},
                                             {around(0, Rational(1, 2), Rational(1, 100)), VertexKind::critical}});
    check_against_plot(f, d, g, 256);
  }
  {
    const ps::ZPoly f = C(16) * U() * U() - C(24) * U() + C(16) * V() * V() + C(5);
    const ps::Box d{0, 1, -1, 1};
    const auto g = ps::curve_topology(
        f, d,
        {{around(Rational(3, 4), Rational(-1, 2), Rational(1, 100)), VertexKind::critical},
         {around(Rational(3, 4), Rational(1, 2), Rational(1, 100)), VertexKind::critical},
         {ps::Box{Rational(99, 100), 1, Rational(-434, 1000), Rational(-432, 1000)}, VertexKind::border},
         {ps::Box{Rational(99, 100), 1, Rational(432, 1000), Rational(434, 1000)}, VertexKind::border}});
    check_against_plot(f, d, g, 256);
  }
  {
    const ps::ZPoly lines = U() * U() * U() - C(2) * U() * U() * V() - U() * V() * V() + C(2) * V() * V() * V();
    const ps::ZPoly oval = C(100) * U() * U() - C(160) * U() + C(400) * V() * V() + C(63);
    const ps::ZPoly f = lines * oval;
    const ps::Box d{-1, 1, Rational(-1, 4), Rational(1, 4)};
    const auto g = ps::curve_topology(f, d,
                                      {{around(0, 0, Rational(1, 64)), VertexKind::umbilic3},
                                       {around(Rational(4, 5), Rational(-1, 20), Rational(1, 200)), VertexKind::critical},
                                       {around(Rational(4, 5), Rational(1, 20), Rational(1, 200)), VertexKind::critical}});
    check_against_plot(f, d, g, 512);
  }
}
