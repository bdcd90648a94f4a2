// Ridge crossings, segments, lines, purple points on the ellipsoid, whose
// ridges are its three principal ellipses (Figs. 3.14-3.15), stage by stage
// (no umbilic patches: the stages must already give the pattern away from them).
#include <jetridge/differential_quantities.hpp>
#include <jetridge/surfaces.hpp>

#include "ridges/ridge_detail.hpp"
#include "ridges/on_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace jetridge;
using namespace jetridge::ridge_detail;
using jetridge::testing_detail::on_triangle;

namespace {

struct Stages {
  TriMesh mesh;
  std::vector<MongeForm> monge;
  EdgeTopology topo;
  Crossings crossings[2];
  Pieces pieces[2];
  std::vector<RidgeLine> lines;
  std::vector<std::array<double, 3>> turning;
  std::size_t odd = 0;
};

// Rotation about (1, 2, 3) by 0.7 rad and a shift: a rigid motion.
void move(const double* p, double* q) {
  const double ax[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)}, c = std::cos(0.7), s = std::sin(0.7);
  const double d = ax[0] * p[0] + ax[1] * p[1] + ax[2] * p[2];
  const double x[3] = {ax[1] * p[2] - ax[2] * p[1], ax[2] * p[0] - ax[0] * p[2], ax[0] * p[1] - ax[1] * p[0]};
  const double shift[3] = {0.3, -2, 5};
  for (int k = 0; k < 3; ++k) q[k] = p[k] * c + x[k] * s + ax[k] * d * (1 - c) + shift[k];
}

Stages run(TriMesh mesh, int tag, bool crest = false) {
  Stages s;
  s.mesh = std::move(mesh);
  s.monge = estimate_mesh(s.mesh, EstimateOptions{});
  const MeshView mv = view(s.mesh);
  s.topo = edge_topology(mv);
  RidgeOptions ro;
  ro.tag = tag;
  ro.crest = crest;
  const double size = bounding_box_diagonal(s.mesh.positions);
  find_crossings(mv, s.topo, s.monge, {}, 2, s.crossings);
  for (int c = 0; c < 2; ++c) {
    const RidgeColor color = static_cast<RidgeColor>(c);
    triangle_pieces(mv, s.topo, s.monge, {}, s.crossings[c], color, tag, 1, s.pieces[c], s.odd);
    assemble_lines(s.crossings[c], {}, s.pieces[c], color, size, ro, s.lines, s.turning);
  }
  return s;
}

double ellipse_perimeter(double a, double b, double (*weight)(double, double) = nullptr) {
  // Numerically, with an optional weight w(x, y) (for the strength).
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * M_PI * i / n, t1 = 2 * M_PI * (i + 1) / n, tm = 0.5 * (t0 + t1);
    const double ds = std::hypot(a * (std::cos(t1) - std::cos(t0)), b * (std::sin(t1) - std::sin(t0)));
    sum += ds * (weight ? weight(a * std::cos(tm), b * std::sin(tm)) : 1.0);
  }
  return sum;
}

}  // namespace

TEST(RidgeCrossings, LieOnThePrincipalPlanesAwayFromTheUmbilics) {
  const Ellipsoid e(1, 0.8, 0.6);
  const Stages s = run(ellipsoid_mesh(e, ellipsoid_frequency(10000)), 3);
  const auto umbilics = e.umbilics();
  for (int c = 0; c < 2; ++c) {
    std::size_t far = 0;
    for (const RidgePoint& p : s.crossings[c].point) {
      double du = 1e9;
      for (const auto& u : umbilics) du = std::min(du, std::hypot(p.x[0] - u[0], p.x[1] - u[1], p.x[2] - u[2]));
      if (du < 0.15) continue;
      ++far;
      EXPECT_LT(std::min({std::abs(p.x[0]), std::abs(p.x[1]), std::abs(p.x[2])}), 1e-6) << c;
    }
    EXPECT_GT(far, 400u);
  }
}

TEST(RidgeLines, EllipsoidPatternTwoClosedEllipticFourHyperbolicNoTurningPoint) {
  const Ellipsoid e(1, 0.8, 0.6);
  for (int tag : {3, 4}) {
    const Stages s = run(ellipsoid_mesh(e, ellipsoid_frequency(10000)), tag);
    int closed_elliptic[2] = {0, 0}, open_hyperbolic[2] = {0, 0};
    for (const RidgeLine& l : s.lines) {
      if (l.num_points() < 10) continue;  // stubs ending at the umbilics, without their patches
      double ext[3] = {0, 0, 0};
      for (std::size_t i = 0; i < l.num_points(); ++i)
        for (int k = 0; k < 3; ++k) ext[k] = std::max(ext[k], std::abs(l.points[3 * i + k]));
      const int c = static_cast<int>(l.color);
      if (l.closed) {
        EXPECT_EQ(l.type, RidgeType::elliptic);
        ++closed_elliptic[c];
        // Blue (k1): the ellipse x = 0 (axes 0.8, 0.6); red (k2): z = 0 (axes 1, 0.8).
        const double a = c == 0 ? 0.8 : 1.0, b = c == 0 ? 0.6 : 0.8;
        EXPECT_LT(ext[c == 0 ? 0 : 2], 1e-6);
        EXPECT_NEAR(l.length, ellipse_perimeter(a, b), 2e-3 * l.length) << tag;
        EXPECT_TRUE(l.crest == (c == 1)) << "the red one is the crest: |k2| > |k1| there (outward normals)";
      } else {
        EXPECT_EQ(l.type, RidgeType::hyperbolic);
        EXPECT_LT(ext[1], 1e-6);  // in the plane y = 0 of the umbilics
        ++open_hyperbolic[c];
      }
    }
    EXPECT_EQ(closed_elliptic[0], 1) << tag;
    EXPECT_EQ(closed_elliptic[1], 1) << tag;
    EXPECT_EQ(open_hyperbolic[0], 2) << tag;
    EXPECT_EQ(open_hyperbolic[1], 2) << tag;
    EXPECT_TRUE(s.turning.empty()) << tag;
  }
}

TEST(RidgeLines, StrengthIsTheIntegralOfTheCurvature) {
  // The red closed ridge is the ellipse z = 0 of axes (1, 0.8): k2 there is the
  // exact minimal curvature; compare the integral of |k2| with a fine quadrature.
  const Ellipsoid e(1, 0.8, 0.6);
  static const Ellipsoid* ep = &e;
  const Stages s = run(ellipsoid_mesh(e, ellipsoid_frequency(40000)), 3);
  const double exact = ellipse_perimeter(1.0, 0.8, [](double x, double y) {
    const double p[3] = {x, y, 0};
    return std::abs(ep->exact_quantities(p).k2);
  });
  int seen = 0;
  for (const RidgeLine& l : s.lines)
    if (l.closed && l.color == RidgeColor::red) {
      ++seen;
      EXPECT_NEAR(l.strength, exact, 5e-3 * exact);
      EXPECT_GT(l.sharpness, 0);
    }
  EXPECT_EQ(seen, 1);
}

TEST(RidgeLines, PurplePointsAreTheSixPointsWhereTheEllipsesMeet) {
  const Ellipsoid e(1, 0.8, 0.6);
  const Stages s = run(ellipsoid_mesh(e, ellipsoid_frequency(10000)), 3);
  const auto purple = purple_points(view(s.mesh), s.lines);
  const double expect[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 0.8, 0}, {0, -0.8, 0}, {0, 0, 0.6}, {0, 0, -0.6}};
  ASSERT_EQ(purple.size(), 6u);
  for (const auto& x : expect) {
    double best = 1e9;
    for (const auto& p : purple) best = std::min(best, std::hypot(p[0] - x[0], p[1] - x[1], p[2] - x[2]));
    EXPECT_LT(best, 2e-3);
  }
}

TEST(RidgeLines, EveryPolylineLiesOnTheMeshAndMovesWithIt) {
  // Jittered on the surface: the symmetric mesh has vertices exactly on the
  // ridges (b = 0 up to rounding), where a rigid motion may flip a sign.
  const Ellipsoid e(1, 0.8, 0.6);
  TriMesh m = ellipsoid_mesh(e, ellipsoid_frequency(3000));
  std::mt19937 g(3);
  std::uniform_real_distribution<double> U(-2e-3, 2e-3);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    double* p = &m.positions[3 * v];
    for (int k = 0; k < 3; ++k) p[k] += U(g);
    const double t = 1 / std::sqrt(p[0] * p[0] + p[1] * p[1] / 0.64 + p[2] * p[2] / 0.36);
    for (int k = 0; k < 3; ++k) p[k] *= t;
  }
  const Stages s = run(m, 3);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    double q[3];
    move(&m.positions[3 * v], q);
    std::copy(q, q + 3, &m.positions[3 * v]);
  }
  const Stages t = run(m, 3);
  const double tol = 1e-9;
  for (const Stages* r : {&s, &t}) {
    for (const RidgeLine& l : r->lines) {
      ASSERT_EQ(l.segment_types.size() + 1, l.num_points());
      ASSERT_EQ(l.segment_faces.size() + 1, l.num_points());
      for (std::size_t i = 0; i < l.num_points(); ++i)
        ASSERT_TRUE(on_triangle(r->mesh, l.point_faces[i], &l.points[3 * i], tol));
      // Each segment inside its triangle: the face holds both its ends.
      for (std::size_t i = 0; i + 1 < l.num_points(); ++i) {
        ASSERT_TRUE(on_triangle(r->mesh, l.segment_faces[i], &l.points[3 * i], tol)) << i;
        ASSERT_TRUE(on_triangle(r->mesh, l.segment_faces[i], &l.points[3 * i + 3], tol)) << i;
      }
    }
  }
  // The moved mesh gives the moved lines.
  ASSERT_EQ(s.lines.size(), t.lines.size());
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    const RidgeLine &a = s.lines[i], &b = t.lines[i];
    ASSERT_EQ(a.num_points(), b.num_points());
    EXPECT_EQ(a.color, b.color);
    EXPECT_EQ(a.type, b.type);
    EXPECT_NEAR(a.length, b.length, 1e-6 * a.length);
    EXPECT_NEAR(a.strength, b.strength, 1e-6 * (1 + a.strength));
    for (std::size_t j = 0; j < a.num_points(); ++j) {
      double q[3];
      move(&a.points[3 * j], q);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(q[k], b.points[3 * j + k], 1e-6);
    }
  }
}

TEST(RidgeLines, CrestKeepsTheEllipticRidgeOfTheLargerCurvatureOnly) {
  const Ellipsoid e(1, 0.8, 0.6);
  const Stages s = run(ellipsoid_mesh(e, ellipsoid_frequency(10000)), 3, true);
  // Outward normals: k1, k2 < 0; the crest is the red elliptic ellipse z = 0.
  double total = 0;
  for (const RidgeLine& l : s.lines) {
    EXPECT_EQ(l.color, RidgeColor::red);
    EXPECT_EQ(l.type, RidgeType::elliptic);
    EXPECT_TRUE(l.crest);
    total += l.length;
  }
  EXPECT_NEAR(total, ellipse_perimeter(1.0, 0.8), 3e-3 * total);
}
