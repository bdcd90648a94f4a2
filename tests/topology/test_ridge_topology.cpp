// ridge_topology (polysurf_topology.hpp): the graph of the ridge curve from the study points, on
// the thesis's (4,4) patch (Fig. 7.4: 8 umbilics, 3 of them 3-ridge, 17 purple points, 19
// critical points). Takes minutes (S_c).
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/polysurf_topology.hpp>

#include <gtest/gtest.h>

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
}
