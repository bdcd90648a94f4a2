// curve_topology (polysurf_topology.hpp) on curves whose graphs are known by hand: a circle,
// a node, a triple point, an ellipse through a side of D, a line; missing study points are
// reported, never guessed.
#include <jetridge/polysurf_topology.hpp>

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace ps = jetridge::polysurf;
using ps::Rational;
using ps::VertexKind;

namespace {

// f from its terms {c, i, j}: sum c u^i v^j.
ps::ZPoly poly(std::initializer_list<std::array<long, 3>> terms) {
  ps::ZPoly f;
  const ps::ZPoly u = ps::ZPoly::u(), v = ps::ZPoly::v();
  for (const auto& [c, i, j] : terms) {
    ps::ZPoly m(c);
    for (long k = 0; k < i; ++k) m = m * u;
    for (long k = 0; k < j; ++k) m = m * v;
    f += m;
  }
  return f;
}

ps::Box box(Rational u0, Rational u1, Rational v0, Rational v1) { return ps::Box{u0, u1, v0, v1}; }
ps::Box around(Rational u, Rational v, Rational r) { return ps::Box{u - r, u + r, v - r, v + r}; }

int count(const ps::RidgeGraph& g, VertexKind k) { return ps::count_kinds(g)[static_cast<int>(k)]; }

// StudyBox::refine for a point known exactly: boxes of the asked width, off-centre (as the
// isolating boxes of an eliminant are); `calls` counts the refinements.
std::function<ps::Box(const Rational&)> exactly_at(Rational u, Rational v, int* calls = nullptr) {
  return [u, v, calls](const Rational& w) {
    if (calls) ++*calls;
    const Rational a = w / Rational(3), b = w - a;
    return ps::Box{u - a, u + b, v - b, v + a};
  };
}

bool holds(const ps::Box& b, const Rational& u, const Rational& v) { return b.u0 <= u && u <= b.u1 && b.v0 <= v && v <= b.v1; }

// The structure every graph must have: degrees by kind, edges between consecutive fibres, the
// lower end first, vertex boxes inside D and on their fibre, fibres by increasing v, each
// fibre's vertices by increasing u with boxes disjoint but for shared ends.
void check_structure(const ps::RidgeGraph& g, const ps::Box& d) {
  EXPECT_TRUE(ps::degree_violations(g).empty()) << ps::degree_violations(g)[0];
  for (const ps::GraphEdge& e : g.edges) EXPECT_EQ(g.vertices[e.b].fibre, g.vertices[e.a].fibre + 1);
  std::set<std::pair<int, int>> seen;
  for (const ps::GraphEdge& e : g.edges) EXPECT_TRUE(seen.insert({e.a, e.b}).second) << "a double edge";
  for (std::size_t k = 0; k < g.fibres.size(); ++k) {
    const ps::GraphFibre& f = g.fibres[k];
    if (k > 0) {
      EXPECT_LT(g.fibres[k - 1].v1, f.v0);
    }
    for (std::size_t j = 0; j < f.vertices.size(); ++j) {
      const ps::GraphVertex& x = g.vertices[f.vertices[j]];
      EXPECT_EQ(x.box.v0, f.v0);
      EXPECT_EQ(x.box.v1, f.v1);
      EXPECT_TRUE(d.u0 <= x.box.u0 && x.box.u1 <= d.u1 && d.v0 <= x.box.v0 && x.box.v1 <= d.v1);
      EXPECT_TRUE(x.box.u0 <= x.u && x.u <= x.box.u1);
      if (j > 0) {  // isolating intervals may share an end
        EXPECT_LE(g.vertices[f.vertices[j - 1]].box.u1, x.box.u0);
      }
    }
  }
  EXPECT_EQ(g.fibres.front().v0, d.v0);
  EXPECT_EQ(g.fibres.back().v1, d.v1);
}

}  // namespace

TEST(CurveTopology, CircleIsOneCycleThroughItsTwoCriticalPoints) {
  const ps::ZPoly f = poly({{4, 2, 0}, {4, 0, 2}, {-1, 0, 0}});  // 4u^2 + 4v^2 = 1
  const ps::Box d = box(-1, 1, -1, 1);
  const ps::RidgeGraph g = ps::curve_topology(
      f, d, {{around(0, Rational(-1, 2), Rational(1, 100)), VertexKind::critical}, {around(0, Rational(1, 2), Rational(1, 100)), VertexKind::critical}});
  check_structure(g, d);
  EXPECT_EQ(g.vertices.size(), 4u);  // 2 critical, 2 on the intermediate fibre
  EXPECT_EQ(g.edges.size(), 4u);
  EXPECT_EQ(count(g, VertexKind::critical), 2);
  EXPECT_EQ(ps::connected_components(g), 1);
  // The bottom point's branches go up, the top point's down; the fibre between has u = -+1/2.
  ASSERT_EQ(g.fibres.size(), 5u);
  const ps::GraphVertex& low = g.vertices[g.fibres[1].vertices.at(0)];
  EXPECT_EQ(low.above, 2);
  EXPECT_EQ(low.below, 0);
  const ps::GraphFibre& mid = g.fibres[2];
  ASSERT_EQ(mid.vertices.size(), 2u);
  EXPECT_EQ(mid.v0, Rational(0));
  const ps::Box& b = g.vertices[mid.vertices[0]].box;
  EXPECT_TRUE(b.u0 <= Rational(-1, 2) && Rational(-1, 2) <= b.u1);
  EXPECT_TRUE(g.fibres.front().vertices.empty());
  EXPECT_TRUE(g.fibres.back().vertices.empty());
}

TEST(CurveTopology, NodeOfTwoLinesHasFourBranches) {
  // (u - v)(u + 2v) = u^2 + uv - 2v^2: a node at 0, the lines leave D by its top and bottom.
  const ps::ZPoly f = poly({{1, 2, 0}, {1, 1, 1}, {-2, 0, 2}});
  const ps::Box d = box(-1, 1, Rational(-1, 3), Rational(1, 3));
  const ps::RidgeGraph g = ps::curve_topology(f, d, {{around(Rational(1, 1000), 0, Rational(1, 50)), VertexKind::purple}});
  check_structure(g, d);
  EXPECT_EQ(count(g, VertexKind::purple), 1);
  EXPECT_EQ(count(g, VertexKind::border), 4);
  EXPECT_EQ(g.vertices.size(), 5u);
  EXPECT_EQ(g.edges.size(), 4u);
  EXPECT_EQ(ps::connected_components(g), 1);
  const ps::GraphVertex& node = g.vertices[g.fibres[1].vertices.at(0)];
  EXPECT_EQ(node.below, 2);
  EXPECT_EQ(node.above, 2);
  // The box was flattened until the branches (slopes 1 and -1/2) left by its top and bottom.
  EXPECT_LT(node.box.v1 - node.box.v0, node.box.u1 - node.box.u0);
  EXPECT_TRUE(node.box.u0 <= 0 && 0 <= node.box.u1 && node.box.v0 <= 0 && 0 <= node.box.v1);
}

TEST(CurveTopology, TriplePointHasSixBranchesAndAnExtraComponentStaysApart) {
  // (u - v)(u + v)(u - 2v) times a far circle: a triple point at 0 and an oval with two critical points.
  const ps::ZPoly lines = poly({{1, 3, 0}, {-2, 2, 1}, {-1, 1, 2}, {2, 0, 3}});
  const ps::ZPoly oval = poly({{100, 2, 0}, {-160, 1, 0}, {400, 0, 2}, {63, 0, 0}});  // (10u-8)^2 + (20v)^2 = 1
  const ps::ZPoly f = lines * oval;
  const ps::Box d = box(-1, 1, Rational(-1, 4), Rational(1, 4));
  const std::vector<ps::StudyBox> study = {{around(0, 0, Rational(1, 64)), VertexKind::umbilic3},
                                           {around(Rational(4, 5), Rational(-1, 20), Rational(1, 200)), VertexKind::critical},
                                           {around(Rational(4, 5), Rational(1, 20), Rational(1, 200)), VertexKind::critical}};
  const ps::RidgeGraph g = ps::curve_topology(f, d, study);
  check_structure(g, d);
  EXPECT_EQ(count(g, VertexKind::umbilic3), 1);
  EXPECT_EQ(count(g, VertexKind::critical), 2);
  EXPECT_EQ(count(g, VertexKind::border), 6);
  EXPECT_EQ(ps::connected_components(g), 2);
  int degree6 = 0;
  for (const ps::GraphVertex& x : g.vertices)
    if (x.kind == VertexKind::umbilic3) degree6 += x.below == 3 && x.above == 3;
  EXPECT_EQ(degree6, 1);
}

TEST(CurveTopology, EllipseThroughTheRightSide) {
  // (4u - 3)^2 + 16 v^2 = 4: centre (3/4, 0), radius 1/2, cut by u = 1 at v = -+sqrt(3)/4.
  const ps::ZPoly f = poly({{16, 2, 0}, {-24, 1, 0}, {16, 0, 2}, {5, 0, 0}});
  const ps::Box d = box(0, 1, -1, 1);
  const ps::Rational r(1, 100);
  const std::vector<ps::StudyBox> study = {
      {around(Rational(3, 4), Rational(-1, 2), r), VertexKind::critical},
      {around(Rational(3, 4), Rational(1, 2), r), VertexKind::critical},
      {box(Rational(99, 100), 1, Rational(-434, 1000), Rational(-432, 1000)), VertexKind::border},
      {box(Rational(99, 100), 1, Rational(432, 1000), Rational(434, 1000)), VertexKind::border}};
  const ps::RidgeGraph g = ps::curve_topology(f, d, study);
  check_structure(g, d);
  EXPECT_EQ(count(g, VertexKind::critical), 2);
  EXPECT_EQ(count(g, VertexKind::border), 2);
  EXPECT_EQ(ps::connected_components(g), 1);
  // One arc: border - critical (bottom) - ... - critical (top) - border; the lower border
  // point's branch goes down to the bottom critical point, the upper one's up.
  for (const ps::GraphVertex& x : g.vertices)
    if (x.kind == VertexKind::border) {
      EXPECT_TRUE(x.box.u1 == Rational(1));
      EXPECT_EQ(x.below + x.above, 1);
      EXPECT_EQ(x.below, x.v < 0 ? 1 : 0);
    }
  // The number of edges of a path = vertices - 1.
  EXPECT_EQ(g.edges.size(), g.vertices.size() - 1);
}

TEST(CurveTopology, LineWithoutStudyPointsIsOneEdge) {
  const ps::ZPoly f = poly({{4, 1, 0}, {-2, 0, 1}, {-1, 0, 0}});  // u = v/2 + 1/4
  const ps::Box d = box(0, 1, 0, 1);
  const ps::RidgeGraph g = ps::curve_topology(f, d, {});
  check_structure(g, d);
  ASSERT_EQ(g.vertices.size(), 2u);
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(count(g, VertexKind::border), 2);
}

TEST(CurveTopology, ColoursComeFromTheRationalFibreEnd) {
  // The circle coloured by the sign of u at the queried box: the left half blue, the right red.
  const ps::ZPoly f = poly({{4, 2, 0}, {4, 0, 2}, {-1, 0, 0}});
  int asked = 0;
  const ps::EdgeColoring by_side = [&](const ps::Box& b) {
    ++asked;
    EXPECT_EQ(b.v0, b.v1);  // only rational fibres are asked
    return b.u1 < 0 ? ps::EdgeColor::blue : b.u0 > 0 ? ps::EdgeColor::red : ps::EdgeColor::none;
  };
  const ps::RidgeGraph g = ps::curve_topology(
      f, box(-1, 1, -1, 1),
      {{around(0, Rational(-1, 2), Rational(1, 100)), VertexKind::critical}, {around(0, Rational(1, 2), Rational(1, 100)), VertexKind::critical}},
      {}, by_side);
  EXPECT_EQ(asked, 2);
  for (const ps::GraphEdge& e : g.edges) {
    const ps::GraphVertex& end = g.vertices[g.fibres[g.vertices[e.a].fibre].study ? e.b : e.a];
    EXPECT_EQ(e.color, end.u < 0 ? ps::EdgeColor::blue : ps::EdgeColor::red);
  }
}

TEST(CurveTopology, MissingStudyPointsAreReported) {
  const ps::ZPoly f = poly({{4, 2, 0}, {4, 0, 2}, {-1, 0, 0}});
  // The lower half of the circle without its critical point: two branches leave v = 0
  // downward, none arrives from v = -1. (Without any study point, the whole circle strictly
  // inside D is invisible: the fibres v0, v1 do not meet it; completeness is the caller's.)
  EXPECT_THROW(ps::curve_topology(f, box(-1, 1, -1, 0), {}), ps::TopologyError);
  // With one only, its strip or the connections show the other is missing.
  EXPECT_THROW(ps::curve_topology(f, box(-1, 1, -1, 1), {{around(0, Rational(1, 2), Rational(1, 100)), VertexKind::critical}}),
               ps::TopologyError);
  // The ellipse through u = 1 without its border points.
  const ps::ZPoly e = poly({{16, 2, 0}, {-24, 1, 0}, {16, 0, 2}, {5, 0, 0}});
  EXPECT_THROW(ps::curve_topology(e, box(0, 1, -1, 1),
                                  {{around(Rational(3, 4), Rational(-1, 2), Rational(1, 100)), VertexKind::critical},
                                   {around(Rational(3, 4), Rational(1, 2), Rational(1, 100)), VertexKind::critical}}),
               ps::TopologyError);
}

// A curve through a corner of D, transversal to both sides, is a vertex of the side fibre there
// (the (4,4) patch's ridge curve passes through (0, 0) and (0, 1)); one that only touches D at
// a corner, or is tangent to a side there, is refused.
TEST(CurveTopology, CornersOnTheCurve) {
  const ps::Box d = box(0, 1, 0, 1);
  const ps::RidgeGraph g = ps::curve_topology(poly({{1, 1, 0}, {-1, 0, 1}}), d, {});  // u = v: (0, 0) and (1, 1)
  check_structure(g, d);
  ASSERT_EQ(g.vertices.size(), 2u);
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(count(g, VertexKind::border), 2);
  EXPECT_EQ(g.vertices[g.edges[0].a].u, Rational(0));
  EXPECT_EQ(g.vertices[g.edges[0].b].u, Rational(1));
  // u + v = 1 through (1, 0) and (0, 1): falling, into D from those two corners.
  const ps::RidgeGraph h = ps::curve_topology(poly({{1, 1, 0}, {1, 0, 1}, {-1, 0, 0}}), d, {});
  ASSERT_EQ(h.edges.size(), 1u);
  EXPECT_EQ(h.vertices[h.edges[0].a].u, Rational(1));
  EXPECT_EQ(h.vertices[h.edges[0].b].u, Rational(0));
  // u + v = 0 meets D at (0, 0) only; v = u^2 is tangent to v = 0 at (0, 0).
  EXPECT_THROW(ps::curve_topology(poly({{1, 1, 0}, {1, 0, 1}}), d, {}), ps::TopologyError);
  EXPECT_THROW(ps::curve_topology(poly({{1, 0, 1}, {-1, 2, 0}}), d, {}), ps::TopologyError);
}

TEST(CurveTopology, DeadlineStopsBetweenStages) {
  const ps::ZPoly f = poly({{4, 2, 0}, {4, 0, 2}, {-1, 0, 0}});
  ps::TopologyOptions o;
  o.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  try {
    ps::curve_topology(f, box(-1, 1, -1, 1), {{around(0, Rational(1, 2), Rational(1, 100)), VertexKind::critical}}, o);
    FAIL() << "no timeout";
  } catch (const ps::TopologyTimeout& t) {
    EXPECT_EQ(t.stage, "regularizing the study boxes");
    EXPECT_TRUE(t.partial.edges.empty());
  }
}

TEST(CurveTopology, RefinablePointsGetFlatBoxesAroundThemselves) {
  // The triple point and the oval of the test above, each point with an exact refinement: the
  // boxes are chosen around the point (widened in u, flattened in v), not by exclusion.
  const ps::ZPoly lines = poly({{1, 3, 0}, {-2, 2, 1}, {-1, 1, 2}, {2, 0, 3}});
  const ps::ZPoly oval = poly({{100, 2, 0}, {-160, 1, 0}, {400, 0, 2}, {63, 0, 0}});
  const ps::Box d = box(-1, 1, Rational(-1, 4), Rational(1, 4));
  int calls = 0;
  const Rational cu(4, 5), cv(1, 20);
  const std::vector<ps::StudyBox> study = {
      {around(0, 0, Rational(1, 64)), VertexKind::umbilic3, exactly_at(0, 0, &calls)},
      {around(cu, -cv, Rational(1, 200)), VertexKind::critical, exactly_at(cu, -cv, &calls)},
      {around(cu, cv, Rational(1, 200)), VertexKind::critical, exactly_at(cu, cv, &calls)}};
  const ps::RidgeGraph g = ps::curve_topology(lines * oval, d, study);
  check_structure(g, d);
  EXPECT_GT(calls, 0);
  EXPECT_EQ(count(g, VertexKind::border), 6);
  EXPECT_EQ(ps::connected_components(g), 2);
  int seen = 0;
  for (const ps::GraphVertex& x : g.vertices) {
    const ps::Box& b = x.box;
    if (x.kind == VertexKind::umbilic3) {
      ++seen;
      EXPECT_TRUE(holds(b, 0, 0));
      EXPECT_EQ(x.below, 3);
      EXPECT_EQ(x.above, 3);
    } else if (x.kind == VertexKind::critical) {
      ++seen;
      const bool top = x.v > 0;
      EXPECT_TRUE(holds(b, cu, top ? cv : -cv));
      EXPECT_EQ(x.below, top ? 2 : 0);
      EXPECT_EQ(x.above, top ? 0 : 2);
      // v - v* ~ -+5/2 (u - u*)^2: a regular box is much flatter than wide, and wider than the
      // box it was given (1/100).
      EXPECT_LT(Rational(8) * (b.v1 - b.v0), b.u1 - b.u0);
      EXPECT_GT(b.u1 - b.u0, Rational(1, 100));
    } else {
      continue;
    }
    EXPECT_LT(b.v1 - b.v0, b.u1 - b.u0);
  }
  EXPECT_EQ(seen, 3);
}

// Two circles side by side, centres (-+1/2, 0), radius 1/4: their bottoms are two critical
// points on the fibre v = -1/4, their tops two on v = 1/4. Each pair shares one strip.
void expect_two_circles_side_by_side(const ps::RidgeGraph& g, const ps::Box& d) {
  check_structure(g, d);
  EXPECT_EQ(count(g, VertexKind::critical), 4);
  EXPECT_EQ(ps::connected_components(g), 2);
  EXPECT_EQ(g.vertices.size(), 8u);  // 4 critical, 4 on the fibre between
  EXPECT_EQ(g.edges.size(), 8u);
  ASSERT_EQ(g.fibres.size(), 5u);
  for (int k : {1, 3}) {
    const ps::GraphFibre& f = g.fibres[k];
    EXPECT_TRUE(f.study);
    ASSERT_EQ(f.vertices.size(), 2u);
    const Rational v = k == 1 ? Rational(-1, 4) : Rational(1, 4);
    EXPECT_TRUE(f.v0 < v && v < f.v1);
    for (int j = 0; j < 2; ++j) {
      const ps::GraphVertex& x = g.vertices[f.vertices[j]];
      EXPECT_EQ(x.kind, VertexKind::critical);
      EXPECT_TRUE(holds(x.box, j == 0 ? Rational(-1, 2) : Rational(1, 2), v));
      EXPECT_EQ(x.below, k == 1 ? 0 : 2);
      EXPECT_EQ(x.above, k == 1 ? 2 : 0);
    }
    EXPECT_LT(g.vertices[f.vertices[0]].box.u1, g.vertices[f.vertices[1]].box.u0);
  }
  // Each circle is one cycle: its bottom, its two points on v = 0, its top.
  for (const ps::GraphEdge& e : g.edges) EXPECT_EQ(g.vertices[e.a].u < 0, g.vertices[e.b].u < 0);
}

TEST(CurveTopology, TwoCriticalPointsOnOneFibreShareAStrip) {
  // (16 (u + 1/2)^2 + 16 v^2 - 1)(16 (u - 1/2)^2 + 16 v^2 - 1)
  const ps::ZPoly left = poly({{16, 2, 0}, {16, 1, 0}, {16, 0, 2}, {3, 0, 0}});
  const ps::ZPoly right = poly({{16, 2, 0}, {-16, 1, 0}, {16, 0, 2}, {3, 0, 0}});
  const ps::Box d = box(-1, 1, -1, 1);
  std::vector<ps::StudyBox> study;
  for (const Rational& u : {Rational(-1, 2), Rational(1, 2)})
    for (const Rational& v : {Rational(-1, 4), Rational(1, 4)}) study.push_back({around(u, v, Rational(1, 100)), VertexKind::critical});
  // By exclusion (boxes inside the given ones), then around exactly known points.
  expect_two_circles_side_by_side(ps::curve_topology(left * right, d, study), d);
  for (ps::StudyBox& sb : study) sb.refine = exactly_at((sb.box.u0 + sb.box.u1) / Rational(2), (sb.box.v0 + sb.box.v1) / Rational(2));
  expect_two_circles_side_by_side(ps::curve_topology(left * right, d, study), d);
}
