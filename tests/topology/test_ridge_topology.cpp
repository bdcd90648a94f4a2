// ridge_topology (polysurf_topology.hpp): the graph of the ridge curve from the study points, on
// the thesis's (4,4) patch (Fig. 7.4: 8 umbilics, 3 of them 3-ridge, 17 purple points, 19
// critical points, the bottom left 3-ridge umbilic unsymmetric). About a minute (S_c).
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/polysurf_topology.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace ps = jetridge::polysurf;
using ps::VertexKind;

namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

int count(const ps::RidgeGraph& g, VertexKind k) { return ps::count_kinds(g)[static_cast<int>(k)]; }

// Straight edges between consecutive fibres do not cross iff their ends are in the same order
// on both fibres (each fibre's vertices lie on one line v = const or in one thin strip).
void expect_no_crossing(const ps::RidgeGraph& g) {
  for (std::size_t i = 0; i + 1 < g.edges.size(); ++i) {
    const ps::GraphEdge &e = g.edges[i], &f = g.edges[i + 1];
    if (g.vertices[e.a].fibre != g.vertices[f.a].fibre) continue;
    EXPECT_LE(g.vertices[e.a].u, g.vertices[f.a].u) << i;
    EXPECT_LE(g.vertices[e.b].u, g.vertices[f.b].u) << i;
  }
}

// Colours: each edge is blue or red, and a regular vertex's two edges have the same colour
// (one branch); the colour may change only at umbilics and purple points.
void expect_colours(const ps::RidgeGraph& g) {
  std::vector<std::vector<ps::EdgeColor>> at(g.vertices.size());
  for (const ps::GraphEdge& e : g.edges) {
    EXPECT_NE(e.color, ps::EdgeColor::none);
    at[e.a].push_back(e.color);
    at[e.b].push_back(e.color);
  }
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const VertexKind k = g.vertices[i].kind;
    if (k == VertexKind::regular || k == VertexKind::critical) {
      ASSERT_EQ(at[i].size(), 2u);
      EXPECT_EQ(at[i][0], at[i][1]) << ps::to_string(k) << " vertex " << i;
    }
  }
}

// The colours of the edges round vertex i, counterclockwise from the right: those going up
// from right to left, then those going down from left to right (edges do not cross, so the
// order of their ends on the next fibre is their order round i).
std::string colours_round(const ps::RidgeGraph& g, int i) {
  std::vector<std::pair<ps::Rational, char>> up, down;
  for (const ps::GraphEdge& e : g.edges) {
    if (e.a != i && e.b != i) continue;
    const char c = e.color == ps::EdgeColor::blue ? 'b' : e.color == ps::EdgeColor::red ? 'r' : '?';
    if (e.a == i) up.emplace_back(g.vertices[e.b].u, c);  // a is on the lower fibre
    else down.emplace_back(g.vertices[e.a].u, c);
  }
  std::sort(up.begin(), up.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::sort(down.begin(), down.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string s;
  for (const auto& x : up) s += x.second;
  for (const auto& x : down) s += x.second;
  return s;
}

// Colour changes going once round (cyclically): 6 for RBRBRB, 2 for RRRBBB.
int colour_changes(const std::string& s) {
  int n = 0;
  for (std::size_t k = 0; k < s.size(); ++k) n += s[k] != s[(k + 1) % s.size()];
  return n;
}

}  // namespace

TEST(RidgeTopology, ThesisBezierPatchFigure74) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  const ps::RidgeCurve r = ps::ridge_curve(s);
  ps::StudyOptions o;
  o.threads = 2;
  const ps::StudyPoints st = ps::study_points(s, o);
  // Table 7.1's S_c (S_u and S_p: StudyPoints.ThesisBezierSurfaceTable71). In D: 20 real critical
  // points in the closed square, one exactly at (0, 1/2) on the side u = 0 (a border point of S_b:
  // P(0, 1/2) = 0); the thesis's 19 is the open square.
  ASSERT_TRUE(st.S_c.computed);
  EXPECT_EQ(st.S_c.complex_solutions, 1432);
  EXPECT_EQ(st.S_c.real_solutions, 44);
  EXPECT_EQ(st.S_c.in_domain, 19);
  EXPECT_EQ(st.S_c.on_sides, 1);
  EXPECT_EQ(r.P.sign_at(ps::Rational(0), ps::Rational(1, 2)), 0);
  const ps::ZPoly Pu = r.P.du();
  for (const ps::StudyPoint& p : st.S_c.points) {
    EXPECT_EQ(ps::box_sign(r.P, p.box), 0);  // neither P nor P_u certified nonzero on the box
    EXPECT_EQ(ps::box_sign(Pu, p.box), 0);
  }
  const ps::RidgeGraph g = ps::ridge_topology(r, s.domain, st);
  EXPECT_EQ(count(g, VertexKind::umbilic3) + count(g, VertexKind::umbilic1), 8);
  EXPECT_EQ(count(g, VertexKind::umbilic3), 3);
  EXPECT_EQ(count(g, VertexKind::purple), 17);
  EXPECT_EQ(count(g, VertexKind::critical), 19);
  // Border vertices: S_b's points on the sides u = 0, 1 and the curve's points on v = 0, 1; the
  // curve passes through the corners (0, 0) and (0, 1), counted once (on the side fibres).
  long corners = 0;
  for (const ps::StudyPoint& p : st.S_b.points)
    if (p.box.v0 == p.box.v1 && (p.box.v0 == s.domain.v0 || p.box.v0 == s.domain.v1)) ++corners;
  EXPECT_EQ(corners, 2);
  EXPECT_EQ(count(g, VertexKind::border), st.S_b.in_domain - corners + static_cast<long>(g.fibres.front().vertices.size()) +
                                              static_cast<long>(g.fibres.back().vertices.size()));
  EXPECT_TRUE(ps::degree_violations(g).empty()) << ps::degree_violations(g)[0];
  expect_no_crossing(g);
  expect_colours(g);
  // §7.9.1, Fig. 7.6: the bottom left 3-ridge umbilic is unsymmetric (its three blue branches
  // followed by the three red ones round it: RRRBBB, T > 0 in the Remark of §3.4.4); the other
  // two are symmetric (RBRBRB).
  std::vector<int> u3;
  for (std::size_t i = 0; i < g.vertices.size(); ++i)
    if (g.vertices[i].kind == VertexKind::umbilic3) u3.push_back(static_cast<int>(i));
  ASSERT_EQ(u3.size(), 3u);
  int unsymmetric = -1;
  for (int i : u3) {
    const std::string c = colours_round(g, i);
    ASSERT_EQ(c.size(), 6u) << i;
    EXPECT_EQ(std::count(c.begin(), c.end(), 'b'), 3) << c;
    const int changes = colour_changes(c);
    EXPECT_TRUE(changes == 6 || changes == 2) << c;
    if (changes == 2) {
      EXPECT_EQ(unsymmetric, -1) << "a second unsymmetric umbilic: " << c;
      unsymmetric = i;
    }
  }
  ASSERT_NE(unsymmetric, -1);
  for (int i : u3) {
    if (i == unsymmetric) continue;
    EXPECT_LT(g.vertices[unsymmetric].u, g.vertices[i].u);  // left
    EXPECT_LT(g.vertices[unsymmetric].v, g.vertices[i].v);  // bottom
  }
}

// §7.3.1 as the branch counts need it: an umbilic without delta(P3) != 0, a purple point without
// delta(P2) > 0 (an isolated point of P = 0, or undecided) and a critical point without P_v != 0
// (a singular point of P that is neither an umbilic nor a purple point) are refused with a
// message, not regularized.
TEST(RidgeTopology, NonGenericStudyPointsAreRefused) {
  const ps::Domain d{ps::Rational(0), ps::Rational(1), ps::Rational(0), ps::Rational(1)};
  const ps::Box b{ps::Rational(1, 4), ps::Rational(1, 2), ps::Rational(1, 4), ps::Rational(1, 2)};
  const auto boxes = [&](int purple_kind, int critical_kind, int umbilic_kind = 3) {
    ps::StudyPoints st;
    for (ps::StudySystem* s : {&st.S_u, &st.S_p, &st.S_c, &st.S_b}) s->computed = true;
    st.S_u.points.push_back(ps::StudyPoint{ps::Box{b.u0, b.u1, ps::Rational(1, 8), ps::Rational(3, 16)}, umbilic_kind});
    st.S_p.points.push_back(ps::StudyPoint{b, purple_kind});
    st.S_c.points.push_back(ps::StudyPoint{ps::Box{b.u0, b.u1, ps::Rational(3, 4), ps::Rational(7, 8)}, critical_kind});
    return ps::ridge_study_boxes(st, d);
  };
  EXPECT_EQ(boxes(1, -1).size(), 3u);
  EXPECT_EQ(boxes(1, 1, 1).size(), 3u);
  for (const auto& [purple, critical, umbilic, what] :
       {std::tuple{0, 1, 3, "delta(P2)"}, {-1, 1, 3, "delta(P2)"}, {1, 0, 3, "P_v"}, {1, 1, 0, "delta(P3)"}}) {
    try {
      boxes(purple, critical, umbilic);
      ADD_FAILURE() << "accepted purple kind " << purple << ", critical kind " << critical;
    } catch (const ps::TopologyError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not generic"), std::string::npos) << e.what();
    }
  }
}

namespace {

// The fibres v = const, then u = const, chosen by the library (what the command line and
// Python's polysurf.topology call): the surface whose natural projection is not
// generic (no pair of A - D, B, C generic in u, a branch along the purple point's fibre v = 0).
TEST(SurfaceTopology, OtherFibresChosenByTheLibrary) {
  const ps::Surface s = ps::parse_surface("domain -1 1 -1 1\nx u\ny v + 0.1*u^2\nz 0.5*u^2 + 0.3*v^2 + 0.2*u*v^2\n");
  std::vector<std::string> steps;
  ps::SurfaceTopologyOptions o;
  o.progress = [&](std::string_view step) { steps.emplace_back(step); };
  const ps::SurfaceTopology t = ps::surface_topology(s, o);
  ASSERT_TRUE(t.complete);
  EXPECT_TRUE(t.has_study && t.has_graph);
  EXPECT_TRUE(t.graph.fibres_along_u);
  EXPECT_NE(t.fibres_choice.find("did not regularize"), std::string::npos) << t.fibres_choice;
  const ps::RidgeGraph& g = t.graph;
  EXPECT_EQ(count(g, VertexKind::umbilic1), 1);
  EXPECT_EQ(count(g, VertexKind::purple), 1);
  EXPECT_EQ(count(g, VertexKind::critical), 2);
  EXPECT_EQ(count(g, VertexKind::border), 6);
  EXPECT_EQ(g.edges.size(), 34u);
  EXPECT_EQ(ps::connected_components(g), 2);
  EXPECT_TRUE(ps::degree_violations(g).empty());
  // In the surface's own (u, v): the purple point at the origin, the study points transposed back.
  for (const ps::GraphVertex& x : g.vertices)
    if (x.kind == VertexKind::purple)
      EXPECT_TRUE(x.box.u0.sign() <= 0 && x.box.u1.sign() >= 0 && x.box.v0.sign() <= 0 && x.box.v1.sign() >= 0);
  ASSERT_EQ(t.study.S_p.points.size(), 1u);
  const ps::Box& b = t.study.S_p.points[0].box;
  EXPECT_TRUE(b.u0.sign() <= 0 && b.u1.sign() >= 0 && b.v0.sign() <= 0 && b.v1.sign() >= 0);
  // Both attempts were made, and the seconds are those of the second.
  EXPECT_EQ(std::count(steps.begin(), steps.end(), "S_u: umbilics"), 2);
  EXPECT_EQ(t.seconds.back().first, "total");
}

// A limit stops the run without throwing, with what was certified: the surface whose
// S_p takes minutes, stopped inside the study points.
TEST(SurfaceTopology, StoppedRunKeepsWhatWasCertified) {
  const ps::Surface s = ps::parse_surface("domain -1 1 -1 1\nx u + 0.1*v^2\ny v + u^2/4\nz u*v + 0.2*u^3 + 0.1*v^3\n");
  ps::SurfaceTopologyOptions o;
  o.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  const ps::SurfaceTopology t = ps::surface_topology(s, o);
  EXPECT_FALSE(t.complete);
  EXPECT_EQ(t.stopped_reason, "time limit");
  EXPECT_EQ(t.stopped_when.rfind("during ", 0), 0u) << t.stopped_when;
  EXPECT_TRUE(t.has_study);
  EXPECT_FALSE(t.has_graph);
  EXPECT_FALSE(t.study.S_c.computed);
  EXPECT_TRUE(t.fibres_choice.empty());  // a limit is not a reason to change the fibres
}

}  // namespace
