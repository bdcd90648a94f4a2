// Meshes of the closed test surfaces: counts, topology (V - E + F), vertices on
// the surface, outward orientation, triangle shape, and the jet estimator's
// accuracy against the exact curvatures.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

using namespace jetridge;

namespace {

long euler_characteristic(const TriMesh& m) {
  std::set<std::pair<index_t, index_t>> edges;
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return static_cast<long>(m.num_vertices()) - static_cast<long>(edges.size()) + static_cast<long>(m.num_faces());
}

// Every vertex's faces form one closed fan (the mesh is a 2-manifold at its
// vertices, not just at its edges), and every vertex is used.
bool vertex_manifold(const TriMesh& m) {
  std::vector<std::vector<std::pair<index_t, index_t>>> link(m.num_vertices());  // opposite edges, oriented
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      link[m.triangles[3 * f + k]].push_back({m.triangles[3 * f + (k + 1) % 3], m.triangles[3 * f + (k + 2) % 3]});
  for (const auto& l : link) {
    if (l.size() < 3) return false;
    // Walk the fan: from each edge (b, c), the next one starts at c.
    std::size_t steps = 0;
    index_t at = l[0].second;
    while (steps < l.size()) {
      const auto it = std::find_if(l.begin(), l.end(), [&](const auto& e) { return e.first == at; });
      if (it == l.end()) return false;
      at = it->second;
      ++steps;
      if (at == l[0].second) break;
    }
    if (steps != l.size()) return false;
  }
  return true;
}

struct Shape {
  double min_angle_deg = 180, max_edge_ratio = 0;
};
Shape shape(const TriMesh& m) {
  Shape s;
  double emin = 1e300, emax = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &m.positions[3 * static_cast<std::size_t>(m.triangles[3 * f + k])];
    for (int k = 0; k < 3; ++k) {
      const double *a = p[k], *b = p[(k + 1) % 3], *c = p[(k + 2) % 3];
      double u[3], w[3];
      for (int i = 0; i < 3; ++i) {
        u[i] = b[i] - a[i];
        w[i] = c[i] - a[i];
      }
      const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const double uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
      s.min_angle_deg = std::min(s.min_angle_deg, std::acos(uw / std::sqrt(uu * ww)) * 180 / std::numbers::pi);
      emin = std::min(emin, std::sqrt(uu));
      emax = std::max(emax, std::sqrt(uu));
    }
  }
  s.max_edge_ratio = emax / emin;
  return s;
}

// Faces whose normal points against the gradient of F at their centroid.
std::size_t faces_against_gradient(const TriMesh& m, const ImplicitSurface& s) {
  std::size_t bad = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &m.positions[3 * static_cast<std::size_t>(m.triangles[3 * f + k])];
    double u[3], w[3], c[3];
    for (int i = 0; i < 3; ++i) {
      u[i] = p[1][i] - p[0][i];
      w[i] = p[2][i] - p[0][i];
      c[i] = (p[0][i] + p[1][i] + p[2][i]) / 3;
    }
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const ImplicitDerivatives d = s.derivatives(c);
    if (n[0] * d.grad[0] + n[1] * d.grad[1] + n[2] * d.grad[2] <= 0) ++bad;
  }
  return bad;
}

double max_distance(const TriMesh& m, const ImplicitSurface& s) {
  double d = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) d = std::max(d, s.distance_estimate(&m.positions[3 * v]));
  return d;
}

// Mean and max over the vertices of |k_est - k_exact| / max(|k1|, |k2|)
// (relative to the curvature scale at the vertex: k1 vanishes on the torus).
struct Accuracy {
  double mean_k1 = 0, mean_k2 = 0, max_k1 = 0, max_k2 = 0;
  double min_normal_dot = 1;
};
Accuracy accuracy(const TriMesh& m, const ImplicitSurface& s) {
  EstimateOptions o;
  o.threads = 2;
  const std::vector<MongeForm> q = estimate_mesh(m, o);
  Accuracy a;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const ExactQuantities x = s.exact_quantities(&m.positions[3 * v]);
    const double scale = std::max(std::abs(x.k1), std::abs(x.k2));
    const double e1 = std::abs(q[v].k1 - x.k1) / scale, e2 = std::abs(q[v].k2 - x.k2) / scale;
    a.mean_k1 += e1;
    a.mean_k2 += e2;
    a.max_k1 = std::max(a.max_k1, e1);
    a.max_k2 = std::max(a.max_k2, e2);
    a.min_normal_dot = std::min(a.min_normal_dot, q[v].n[0] * x.n[0] + q[v].n[1] * x.n[1] + q[v].n[2] * x.n[2]);
  }
  a.mean_k1 /= static_cast<double>(m.num_vertices());
  a.mean_k2 /= static_cast<double>(m.num_vertices());
  return a;
}

void expect_closed(const TriMesh& m) {
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.non_manifold_edges, 0u);
  EXPECT_EQ(d.isolated_vertices, 0u);
  EXPECT_EQ(d.degenerate_faces, 0u);
  EXPECT_TRUE(vertex_manifold(m));
}

}  // namespace

TEST(EllipsoidMesh, FrequencyForAVertexCount) {
  EXPECT_EQ(ellipsoid_frequency(10242), 32);
  EXPECT_EQ(ellipsoid_frequency(10000), 32);
  EXPECT_EQ(ellipsoid_frequency(40962), 64);
  EXPECT_EQ(ellipsoid_frequency(40000), 63);  // 39692 is nearer than 40962
  EXPECT_EQ(ellipsoid_frequency(0), 1);
}

TEST(EllipsoidMesh, SmallMeshesAreClosedSpheres) {
  for (const int n : {1, 2, 3, 7}) {
    const TriMesh m = ellipsoid_mesh(Ellipsoid(), n, 20);
    EXPECT_EQ(m.num_vertices(), 10u * n * n + 2);
    EXPECT_EQ(m.num_faces(), 20u * n * n);
    EXPECT_EQ(euler_characteristic(m), 2);
    expect_closed(m);
    EXPECT_GT(signed_volume(view(m)), 0);
  }
  EXPECT_THROW(ellipsoid_mesh(Ellipsoid(), 0), std::invalid_argument);
}

TEST(EllipsoidMesh, TenThousandVertices) {
  const Ellipsoid e;
  const TriMesh m = ellipsoid_mesh(e, 32);
  ASSERT_EQ(m.num_vertices(), 10242u);
  EXPECT_EQ(euler_characteristic(m), 2);
  expect_closed(m);
  EXPECT_LT(max_distance(m, e), 1e-14);
  EXPECT_EQ(faces_against_gradient(m, e), 0u);
  // The inscribed polyhedron's volume is just below 4/3 pi abc.
  const double volume = signed_volume(view(m)), exact = 4.0 / 3 * std::numbers::pi * 0.48;
  EXPECT_LT(volume, exact);
  EXPECT_GT(volume, exact * (1 - 2e-3));
  // Relaxed: no angle below 45 degrees, edge lengths within a factor 1.6 (the
  // scaled geodesic sphere alone: 36 degrees, factor 2.3).
  const Shape s = shape(m), raw = shape(ellipsoid_mesh(e, 32, 0));
  EXPECT_GT(s.min_angle_deg, 45);
  EXPECT_LT(s.max_edge_ratio, 1.6);
  EXPECT_LT(raw.min_angle_deg, 40);
  EXPECT_GT(raw.max_edge_ratio, 2);
  const Accuracy a = accuracy(m, e);
  EXPECT_LT(a.mean_k1, 1e-4) << a.mean_k1;
  EXPECT_LT(a.mean_k2, 1e-4) << a.mean_k2;
  EXPECT_LT(a.max_k1, 1e-3) << a.max_k1;
  EXPECT_LT(a.max_k2, 1e-3) << a.max_k2;
  EXPECT_GT(a.min_normal_dot, 1 - 1e-8);
}

TEST(EllipsoidMesh, FortyThousandVerticesAndMirrorSymmetry) {
  const Ellipsoid e(1, 0.8, 0.6);
  const TriMesh m = ellipsoid_mesh(e, 64);
  ASSERT_EQ(m.num_vertices(), 40962u);
  EXPECT_EQ(euler_characteristic(m), 2);
  expect_closed(m);
  EXPECT_LT(max_distance(m, e), 1e-14);
  EXPECT_EQ(faces_against_gradient(m, e), 0u);
  const Shape s = shape(m);
  EXPECT_GT(s.min_angle_deg, 45);
  EXPECT_LT(s.max_edge_ratio, 1.6);
  // The estimator on the 40k mesh: errors shrink with the mesh size (10k: ~5e-6 mean).
  const Accuracy a = accuracy(m, e);
  EXPECT_LT(a.mean_k1, 5e-6) << a.mean_k1;
  EXPECT_LT(a.mean_k2, 5e-6) << a.mean_k2;
  EXPECT_LT(a.max_k1, 1e-4) << a.max_k1;
  EXPECT_LT(a.max_k2, 1e-4) << a.max_k2;
  // Mirror images of the vertices in the three coordinate planes are vertices
  // (umbilic positions of later code are then symmetric too).
  std::set<std::array<long long, 3>> keys;
  const auto key = [](double x, double y, double z) {
    return std::array<long long, 3>{std::llround(x * 1e9), std::llround(y * 1e9), std::llround(z * 1e9)};
  };
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    keys.insert(key(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]));
  std::size_t unmatched = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double* p = &m.positions[3 * v];
    if (!keys.count(key(-p[0], p[1], p[2])) || !keys.count(key(p[0], -p[1], p[2])) || !keys.count(key(p[0], p[1], -p[2])))
      ++unmatched;
  }
  EXPECT_EQ(unmatched, 0u);
}

TEST(TorusMesh, ResolutionCountsAndTopology) {
  const Torus t;  // R = 1, r = 0.4
  const auto r10 = torus_resolution(t, 10000);
  EXPECT_EQ(r10[1] % 2, 0);
  EXPECT_NEAR(static_cast<double>(r10[0]) * r10[1], 10000, 150);
  EXPECT_NEAR(static_cast<double>(r10[0]) / r10[1], std::sqrt(3.0) / 2 * 2.5, 0.1);
  const TriMesh m = torus_mesh(t, 12, 8);
  EXPECT_EQ(m.num_vertices(), 96u);
  EXPECT_EQ(m.num_faces(), 192u);
  EXPECT_EQ(euler_characteristic(m), 0);
  expect_closed(m);
  EXPECT_GT(signed_volume(view(m)), 0);
  EXPECT_EQ(faces_against_gradient(m, t), 0u);
  EXPECT_THROW(torus_mesh(t, 12, 7), std::invalid_argument);
  EXPECT_THROW(torus_mesh(t, 2, 8), std::invalid_argument);
}

TEST(TorusMesh, FortyThousandVertices) {
  const Torus t(1.0, 0.4);
  const auto res = torus_resolution(t, 40000);
  const TriMesh m = torus_mesh(t, res[0], res[1]);
  EXPECT_NEAR(static_cast<double>(m.num_vertices()), 40000, 300);
  EXPECT_EQ(euler_characteristic(m), 0);
  expect_closed(m);
  EXPECT_LT(max_distance(m, t), 1e-14);
  EXPECT_EQ(faces_against_gradient(m, t), 0u);
  const double volume = signed_volume(view(m)), exact = 2 * std::numbers::pi * std::numbers::pi * 1.0 * 0.16;
  EXPECT_LT(volume, exact);
  EXPECT_GT(volume, exact * (1 - 1e-3));
  // Triangles on the top of the tube near-equilateral, the inner ones squeezed
  // by (R - r)/(R + r) along the parallels.
  EXPECT_GT(shape(m).min_angle_deg, 35);
  const Accuracy a = accuracy(m, t);
  EXPECT_LT(a.mean_k1, 2e-5) << a.mean_k1;
  EXPECT_LT(a.mean_k2, 2e-5) << a.mean_k2;
  EXPECT_LT(a.max_k1, 1e-4) << a.max_k1;
  EXPECT_LT(a.max_k2, 1e-4) << a.max_k2;
  EXPECT_GT(a.min_normal_dot, 1 - 1e-8);
}

TEST(OrientOutward, RepairsScrambledAndReversedFaces) {
  TriMesh m = ellipsoid_mesh(Ellipsoid(), 6, 0);
  TriMesh torus = torus_mesh(Torus(), 20, 10);
  const TriMesh reference = m;
  // Two components: the ellipsoid and a torus far away, both with every third face reversed, the torus all reversed.
  for (std::size_t f = 0; f < torus.num_faces(); ++f) std::swap(torus.triangles[3 * f + 1], torus.triangles[3 * f + 2]);
  const index_t offset = static_cast<index_t>(m.num_vertices());
  for (std::size_t v = 0; v < torus.num_vertices(); ++v) torus.positions[3 * v] += 5;
  m.positions.insert(m.positions.end(), torus.positions.begin(), torus.positions.end());
  for (const index_t i : torus.triangles) m.triangles.push_back(i + offset);
  for (std::size_t f = 0; f < m.num_faces(); f += 3) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
  orient_outward(m);
  const auto split = static_cast<std::ptrdiff_t>(reference.triangles.size());
  TriMesh ellipsoid_part{m.positions, {m.triangles.begin(), m.triangles.begin() + split}};
  TriMesh torus_part{m.positions, {m.triangles.begin() + split, m.triangles.end()}};
  EXPECT_EQ(faces_against_gradient(ellipsoid_part, Ellipsoid()), 0u);
  // The torus (moved by 5 along x) outward too: its volume is positive, near 2 pi^2 R r^2 = 3.16.
  EXPECT_GT(signed_volume(view(torus_part)), 2.8);
  // An open mesh is refused.
  TriMesh open = reference;
  open.triangles.resize(open.triangles.size() - 3);
  EXPECT_THROW(orient_outward(open), std::runtime_error);
}

// The blend of two ellipsoids through CGAL's Surface_mesher, generated once at
// a moderate size (about 1 s): the 40k default is exercised by hand (README).
TEST(BlendMesh, ClosedManifoldOnTheSurfaceOutwardAndAccurate) {
  const EllipsoidBlend b;
  const TriMesh m = blend_mesh(b, blend_criteria(10000));
  EXPECT_NEAR(static_cast<double>(m.num_vertices()), 10000, 1000);
  EXPECT_EQ(euler_characteristic(m), 2);  // genus 0
  expect_closed(m);
  EXPECT_LT(max_distance(m, b), 1e-12);
  EXPECT_EQ(faces_against_gradient(m, b), 0u);
  const double volume = signed_volume(view(m));
  EXPECT_GT(volume, 0);
  // More than the first ellipsoid's 4/3 pi abc, which the blend contains.
  EXPECT_GT(volume, 4.0 / 3 * std::numbers::pi * 0.15 * 0.25 * 0.35);
  // The mesher's angle bound (30 degrees) survives the projection.
  EXPECT_GT(shape(m).min_angle_deg, 29.5);
  // The jet estimator against the exact curvatures (measured: ~1e-3 at 10k, ~2.5e-4 at 40k).
  const Accuracy a = accuracy(m, b);
  EXPECT_LT(a.mean_k1, 2e-3) << a.mean_k1;
  EXPECT_LT(a.mean_k2, 2e-3) << a.mean_k2;
  EXPECT_GT(a.min_normal_dot, 0.999);
}

TEST(BlendMeshSeed, SameSeedSameMesh) {
  SurfaceMesherCriteria c = blend_criteria(1500);
  const TriMesh a = blend_mesh(EllipsoidBlend(), c), b = blend_mesh(EllipsoidBlend(), c);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(euler_characteristic(a), 2);
  c.angle = 40;
  EXPECT_THROW(blend_mesh(EllipsoidBlend(), c), std::invalid_argument);
}
