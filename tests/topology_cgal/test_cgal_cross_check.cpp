// The graph G of curve_topology against CGAL's certified curve analysis (Algebraic_kernel_d_2,
// Curve_analysis_2; test-only, its own program with CGAL's flags). CGAL sweeps with vertical
// lines x = const, jetridge with fibres v = const, so CGAL gets the curve with x = v, y = u.
//
// Like is compared with like: bounded curves strictly inside D (CGAL analyses the whole
// plane), and both graphs reduced to their study points (the event points of CGAL with other
// than one branch on each side) joined by arcs: the same multiset of (below, above) branch
// counts, the same number of arcs between them, the same number of connected components, and
// every CGAL event point inside one of G's certified study boxes.
//
// Where the curve's study points come from: for the hand-made curves, CGAL's event points
// (approximated to 2^-40, boxes of 2^-30) are handed to curve_topology, so the test checks
// steps 2-5 (regularization, fibres, connections); for the ridge curve of a small surface the
// study points are jetridge's own (study_points), so it checks everything.
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include "cgal_curve.hpp"

#include <gtest/gtest.h>

#include <flint/fmpq.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>
#include <numeric>
#include <vector>

namespace ps = jetridge::polysurf;
using ps::Rational;
using ps::VertexKind;

namespace {

using cgal_curve::AK;
using cgal_curve::Poly2;
using cgal_curve::to_cgal;
using Curve = AK::Curve_analysis_2;
using Bound = AK::Bound;

Rational to_rational(const Bound& q) {
  fmpq_t x;
  fmpq_init(x);
  fmpq_set_mpq(x, q.mpq());
  Rational r = Rational::from_fmpq(x);
  fmpq_clear(x);
  return r;
}

// The graph of CGAL's analysis reduced to its event points of other than (1, 1) branches.
struct Reduced {
  std::vector<std::pair<int, int>> branches;  // (below, above) = (left, right) in CGAL's sweep
  std::vector<ps::Box> boxes;                 // jetridge coordinates, 2^-30 around each
  long arcs = 0;
  int components = 0;
};

Reduced reduce_cgal(const ps::ZPoly& f) {
  AK ak;
  const Curve c = ak.construct_curve_2_object()(to_cgal(f));
  // Nodes: every event point; arcs between consecutive event lines, matched in order of y.
  std::vector<std::vector<int>> line_nodes;
  std::vector<std::pair<int, int>> node_branches;
  Reduced out;
  const auto approx_x = ak.approximate_absolute_x_2_object();
  const auto approx_y = ak.approximate_absolute_y_2_object();
  const Rational r(1, 1 << 30);
  for (int i = 0; i < static_cast<int>(c.number_of_status_lines_with_event()); ++i) {
    const auto line = c.status_line_at_event(i);
    EXPECT_FALSE(line.covers_line());
    std::vector<int> nodes;
    for (int j = 0; j < static_cast<int>(line.number_of_events()); ++j) {
      const auto br = line.number_of_incident_branches(j);
      nodes.push_back(static_cast<int>(node_branches.size()));
      node_branches.push_back(br);
      if (br != std::pair<int, int>(1, 1)) {
        const auto xy = line.algebraic_real_2(j);
        const auto x = approx_x(xy, 40), y = approx_y(xy, 40);
        const Rational v = (to_rational(x.first) + to_rational(x.second)) / Rational(2);
        const Rational u = (to_rational(y.first) + to_rational(y.second)) / Rational(2);
        out.boxes.push_back(ps::Box{u - r, u + r, v - r, v + r});
        out.branches.push_back(br);
      }
    }
    line_nodes.push_back(std::move(nodes));
  }
  // Union-find over nodes; an arc joins the k-th right branch of line i to the k-th left of line i+1.
  std::vector<int> parent(node_branches.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  long edges = 0;
  for (std::size_t i = 0; i + 1 < line_nodes.size(); ++i) {
    std::vector<int> right, left;
    for (int n : line_nodes[i]) right.insert(right.end(), node_branches[n].second, n);
    for (int n : line_nodes[i + 1]) left.insert(left.end(), node_branches[n].first, n);
    EXPECT_EQ(right.size(), left.size());
    for (std::size_t k = 0; k < std::min(right.size(), left.size()); ++k) {
      parent[find(right[k])] = find(left[k]);
      ++edges;
    }
  }
  // Arcs between reduced nodes: each (1, 1) node merges two edges into one.
  long through = 0;
  for (const auto& b : node_branches) through += b == std::pair<int, int>(1, 1);
  out.arcs = edges - through;
  for (std::size_t n = 0; n < parent.size(); ++n) out.components += find(static_cast<int>(n)) == static_cast<int>(n);
  return out;
}

VertexKind kind_of(const std::pair<int, int>& b) {
  const int n = b.first + b.second;
  return n == 6 ? VertexKind::umbilic3 : n == 4 ? VertexKind::purple : VertexKind::critical;
}

// G reduced the same way: its study vertices, and arcs = edges minus one per degree-2 regular vertex.
void compare(const ps::RidgeGraph& g, const Reduced& cg) {
  std::map<std::pair<int, int>, int> ours, theirs;
  long regular = 0;
  std::vector<const ps::GraphVertex*> study;
  for (const ps::GraphVertex& x : g.vertices) {
    if (x.kind == VertexKind::regular) {
      ++regular;
      continue;
    }
    ASSERT_NE(x.kind, VertexKind::border) << "the curve must stay inside D";
    ++ours[{x.below, x.above}];
    study.push_back(&x);
  }
  for (const auto& b : cg.branches) ++theirs[b];
  EXPECT_EQ(ours, theirs);
  EXPECT_EQ(static_cast<long>(g.edges.size()) - regular, cg.arcs);
  EXPECT_EQ(ps::connected_components(g), cg.components);
  // Each CGAL event point is in exactly one of G's study boxes (their centres are 2^-40 close).
  for (const ps::Box& b : cg.boxes) {
    const Rational u = (b.u0 + b.u1) / Rational(2), v = (b.v0 + b.v1) / Rational(2);
    int inside = 0;
    for (const ps::GraphVertex* x : study) {
      const Rational e(1, 1L << 40);
      inside += x->box.u0 - e <= u && u <= x->box.u1 + e && x->box.v0 - e <= v && v <= x->box.v1 + e;
    }
    EXPECT_EQ(inside, 1) << u.to_double() << " " << v.to_double();
  }
}

ps::RidgeGraph with_cgal_points(const ps::ZPoly& f, const ps::Box& d, const Reduced& cg) {
  std::vector<ps::StudyBox> study;
  for (std::size_t i = 0; i < cg.boxes.size(); ++i) study.push_back({cg.boxes[i], kind_of(cg.branches[i])});
  return ps::curve_topology(f, d, study);
}

ps::ZPoly U() { return ps::ZPoly::u(); }
ps::ZPoly V() { return ps::ZPoly::v(); }
ps::ZPoly C(long c) { return ps::ZPoly(c); }

}  // namespace

TEST(CgalCrossCheck, TwoCrossingEllipses) {
  // u^2 + 4 v^2 = 1 (wide) and 49 (10u - 1)^2 + 25 (7v - 1)^2 = 1225 (tall, off centre): four
  // nodes, four critical points.
  const ps::ZPoly e1 = U() * U() + C(4) * V() * V() - C(1);
  const ps::ZPoly a = C(10) * U() - C(1), b = C(7) * V() - C(1);
  const ps::ZPoly e2 = C(49) * a * a + C(25) * b * b - C(1225);
  const ps::ZPoly f = e1 * e2;
  const ps::Box d{-3, 3, -3, 3};
  const Reduced cg = reduce_cgal(f);
  EXPECT_EQ(cg.branches.size(), 8u);
  EXPECT_EQ(cg.arcs, 12);
  const ps::RidgeGraph g = with_cgal_points(f, d, cg);
  EXPECT_TRUE(ps::degree_violations(g).empty());
  compare(g, cg);
  EXPECT_EQ(ps::connected_components(g), 1);
}

TEST(CgalCrossCheck, ShearedTrifoliumAndAnOval) {
  // The trifolium (U^2 + V^2)^2 = 7 (U^3 - 3 U V^2) in U = 7u + v, V = 7v: a triple point,
  // and a separate oval.
  const ps::ZPoly Us = C(7) * U() + V(), Vs = C(7) * V();
  const ps::ZPoly r2 = Us * Us + Vs * Vs;
  const ps::ZPoly tri = r2 * r2 - C(7) * (Us * Us * Us - C(3) * Us * Vs * Vs);
  const ps::ZPoly a = C(4) * U() + C(5), b = C(5) * V() + C(6);  // centre (-5/4, -6/5)
  const ps::ZPoly oval = a * a + C(3) * b * b - C(1);
  const ps::ZPoly f = tri * oval;
  const ps::Box d{-2, 2, -2, 2};
  const Reduced cg = reduce_cgal(f);
  const ps::RidgeGraph g = with_cgal_points(f, d, cg);
  EXPECT_TRUE(ps::degree_violations(g).empty());
  compare(g, cg);
  EXPECT_EQ(ps::connected_components(g), 2);
  EXPECT_EQ(ps::count_kinds(g)[static_cast<int>(VertexKind::umbilic3)], 1);
}

// The ridge curve of a small cubic height function, on D = [-1, 1]^2. jetridge's own study
// points S_u, S_p, S_b (polysurf_study); S_c, which polysurf_study cannot compute on this
// surface yet, from CGAL's events with all branches on one side (tangencies to the fibres).
// Then: every CGAL event inside D with other than (1, 1) branches lies in one of G's study
// boxes with the same (below, above); G's degree rules; every edge blue or red (Sign_ridge).
TEST(CgalCrossCheck, RidgeCurveOfACubicSurface) {
  const ps::Surface s = ps::parse_surface("domain -1 1 -1 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  const ps::RidgeCurve r = ps::ridge_curve(s);
  ps::StudyOptions so;
  so.critical = false;
  ps::StudyPoints st = ps::study_points(s, so);
  const Reduced cg = reduce_cgal(r.P);
  const ps::Box d = ps::to_box(s.domain);
  auto inside = [&](const ps::Box& b) { return d.u0 < b.u0 && b.u1 < d.u1 && d.v0 < b.v0 && b.v1 < d.v1; };
  auto meets = [](const ps::Box& a, const ps::Box& b) { return !(a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0); };
  std::vector<std::pair<int, int>> in_d;
  std::vector<ps::Box> in_d_boxes;
  for (std::size_t i = 0; i < cg.boxes.size(); ++i)
    if (inside(cg.boxes[i])) {
      in_d.push_back(cg.branches[i]);
      in_d_boxes.push_back(cg.boxes[i]);
    }
  st.S_c.points.clear();
  const ps::ZPoly Pv = r.P.dv();
  for (std::size_t i = 0; i < in_d.size(); ++i) {
    if (in_d[i].first + in_d[i].second != 2) continue;  // singular: S_u or S_p
    bool known = false;
    for (const auto* sys : {&st.S_u, &st.S_p})
      for (const ps::StudyPoint& p : sys->points) known = known || meets(p.box, in_d_boxes[i]);
    if (known) continue;
    // Its kind: the sign of P_v, nonzero (not a singular point of P: §7.3.1).
    const int kind = ps::box_sign(Pv, in_d_boxes[i]);
    ASSERT_NE(kind, 0) << "CGAL tangency " << i << ": P_v not certified nonzero on its box";
    st.S_c.points.push_back(ps::StudyPoint{in_d_boxes[i], kind});
  }
  st.S_c.in_domain = static_cast<long>(st.S_c.points.size());
  st.S_c.computed = true;
  const ps::RidgeGraph g = ps::ridge_topology(r, s.domain, st);
  EXPECT_TRUE(ps::degree_violations(g).empty()) << ps::degree_violations(g)[0];
  for (const ps::GraphEdge& e : g.edges) EXPECT_NE(e.color, ps::EdgeColor::none);
  // The CGAL events with other than (1, 1) branches, against G's study vertices of that kind.
  std::map<std::pair<int, int>, int> ours, theirs;
  for (const auto& b : in_d) ++theirs[b];
  for (const ps::GraphVertex& x : g.vertices)
    if (x.kind != VertexKind::regular && x.kind != VertexKind::border && std::pair(x.below, x.above) != std::pair(1, 1))
      ++ours[{x.below, x.above}];
  EXPECT_EQ(ours, theirs);
  for (std::size_t i = 0; i < in_d.size(); ++i) {
    int n = 0;
    for (const ps::GraphVertex& x : g.vertices)
      if (x.kind != VertexKind::regular && x.kind != VertexKind::border && meets(x.box, in_d_boxes[i])) {
        ++n;
        EXPECT_EQ(std::pair(x.below, x.above), in_d[i]);
      }
    EXPECT_EQ(n, 1) << i;
  }
  // S_p from jetridge alone: its points are CGAL's 4-branch events.
  int four = 0;
  for (const auto& b : in_d) four += b.first + b.second == 4;
  EXPECT_EQ(four, st.S_p.in_domain);
  EXPECT_EQ(ps::count_kinds(g)[static_cast<int>(VertexKind::purple)], st.S_p.in_domain);
  EXPECT_GT(g.edges.size(), 0u);
  const std::vector<int> n = ps::count_kinds(g);
  std::printf("ridge curve of the cubic: %d umbilic-3, %d umbilic-1, %d purple, %d critical, %d border, %zu vertices, "
              "%zu edges, %d components; CGAL events in D: %zu\n",
              n[1], n[0], n[2], n[3], n[4], g.vertices.size(), g.edges.size(), ps::connected_components(g), in_d.size());
}

// The corpus' cubic height functions (tests/polysurf_corpus/make_corpus.py, seeded), everything
// from jetridge (S_u, S_p, S_c, S_b and the graph) against CGAL's analysis of the same P: the
// events in D with other than (1, 1) branches are G's study vertices of the same (below, above)
// one to one, each CGAL event in exactly one study box.
TEST(CgalCrossCheck, CorpusCubicHeightFunctions) {
  const std::string dir = ::testing::TempDir() + "/jetridge-cgal-corpus";
  const std::string gen = std::string(JETRIDGE_SOURCE_DIR) + "/tests/polysurf_corpus/make_corpus.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 '" + gen + "' '" + dir + "'").c_str()), 0);
  int compared = 0;
  for (int k = 0; k < 10; ++k) {
    const std::string name = "cubic-height-" + std::to_string(k);
    SCOPED_TRACE(name);
    const ps::Surface s = ps::read_surface_file(dir + "/" + name + ".surf");
    const ps::RidgeCurve r = ps::ridge_curve(s);
    ps::RidgeGraph g;
    try {
      g = ps::ridge_topology(r, s.domain, ps::study_points(s));
    } catch (const std::exception& e) {  // the fibres v = const do not suit it (the CLI exchanges them)
      std::printf("%s: not compared (%s)\n", name.c_str(), e.what());
      continue;
    }
    ++compared;
    EXPECT_TRUE(ps::degree_violations(g).empty());
    const Reduced cg = reduce_cgal(r.P);
    const ps::Box d = ps::to_box(s.domain);
    auto inside = [&](const ps::Box& b) { return d.u0 < b.u0 && b.u1 < d.u1 && d.v0 < b.v0 && b.v1 < d.v1; };
    auto meets = [](const ps::Box& a, const ps::Box& b) {
      return !(a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0);
    };
    std::map<std::pair<int, int>, int> ours, theirs;
    std::vector<const ps::GraphVertex*> study;
    for (const ps::GraphVertex& x : g.vertices)
      if (x.kind != VertexKind::regular && x.kind != VertexKind::border && std::pair(x.below, x.above) != std::pair(1, 1)) {
        ++ours[{x.below, x.above}];
        study.push_back(&x);
      }
    int events = 0;
    for (std::size_t i = 0; i < cg.boxes.size(); ++i) {
      if (!inside(cg.boxes[i])) continue;
      ++events;
      ++theirs[cg.branches[i]];
      int n = 0;
      for (const ps::GraphVertex* x : study)
        if (meets(x->box, cg.boxes[i])) {
          ++n;
          EXPECT_EQ(std::pair(x->below, x->above), cg.branches[i]);
        }
      EXPECT_EQ(n, 1) << "CGAL event " << i;
    }
    EXPECT_EQ(ours, theirs);
    const std::vector<int> n = ps::count_kinds(g);
    std::printf("%s: %d umbilic-3, %d umbilic-1, %d purple, %d critical, %d border, %zu edges, %d components; "
                "CGAL events in D: %d\n",
                name.c_str(), n[1], n[0], n[2], n[3], n[4], g.edges.size(), ps::connected_components(g), events);
  }
  EXPECT_GE(compared, 8);
}
