// The batch estimators on meshes and point clouds.
#include <jetridge/differential_quantities.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

using namespace jetridge;

namespace {

// Icosphere of radius r, outward (counter-clockwise) triangles.
TriMesh icosphere(int subdivisions, double r) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriMesh m;
  m.positions = {-1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t,
                 0, -1, -t, 0, 1, -t, t, 0, -1, t, 0, 1, -t, 0, -1, -t, 0, 1};
  m.triangles = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<index_t, index_t>, index_t> mid;
    auto midpoint = [&](index_t a, index_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const index_t id = static_cast<index_t>(m.num_vertices());
      for (int k = 0; k < 3; ++k) m.positions.push_back(0.5 * (m.positions[3 * a + k] + m.positions[3 * b + k]));
      mid[key] = id;
      return id;
    };
    std::vector<index_t> tris;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const index_t a = m.triangles[3 * f], b = m.triangles[3 * f + 1], c = m.triangles[3 * f + 2];
      const index_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      tris.insert(tris.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.triangles = tris;
  }
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    double* p = &m.positions[3 * v];
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int k = 0; k < 3; ++k) p[k] *= r / l;
  }
  return m;
}

// Samples of z = f(x, y) on a perturbed grid, as a mesh.
TriMesh wavy_grid(int n, double h) {
  TriMesh m;
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U(0, 0.5);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = (i - n / 2.0 + U(g)) * h, y = (j - n / 2.0 + U(g)) * h;
      m.positions.insert(m.positions.end(), {x, y, 0.3 * std::sin(2 * x) * std::cos(3 * y) + 0.2 * x * x});
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

}  // namespace

TEST(EstimateMesh, SphereNormalsPointOutwardAndCurvatureIsMinusOneOverR) {
  const double r = 2.5;
  TriMesh m = icosphere(4, r);  // 2562 vertices
  EstimateOptions o;
  o.threads = 2;
  std::vector<MongeForm> q = estimate_mesh(m, o);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double* p = &m.positions[3 * v];
    const double radial = (q[v].n[0] * p[0] + q[v].n[1] * p[1] + q[v].n[2] * p[2]) / r;
    ASSERT_GT(radial, 0.9999) << v;
    EXPECT_NEAR(q[v].k1, -1 / r, 2e-3 / r);
    EXPECT_NEAR(q[v].k2, -1 / r, 2e-3 / r);
    EXPECT_GE(q[v].k1, q[v].k2);
    EXPECT_FALSE(q[v].flags & monge_flag::boundary);
  }
  // The same sphere with inward-facing triangles: still outward normals (closed, negative volume).
  for (std::size_t f = 0; f < m.num_faces(); ++f) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
  q = estimate_mesh(m, o);
  for (std::size_t v = 0; v < m.num_vertices(); v += 97) {
    const double* p = &m.positions[3 * v];
    EXPECT_GT(q[v].n[0] * p[0] + q[v].n[1] * p[1] + q[v].n[2] * p[2], 0.0);
  }
}

TEST(EstimateMesh, SubsetWithHaloEqualsTheWholeRun) {
  const TriMesh m = wavy_grid(40, 0.02);
  const Csr a = vertex_adjacency(m.triangles, m.num_vertices());
  EstimateOptions o;
  std::vector<MongeForm> all(m.num_vertices());
  estimate_mesh(view(m), a, {}, o, all);
  std::vector<index_t> subset = {0, 17, 500, 841, 1680};
  std::vector<MongeForm> part(subset.size());
  estimate_mesh(view(m), a, subset, o, part);
  for (std::size_t i = 0; i < subset.size(); ++i) {
    EXPECT_EQ(part[i].k1, all[subset[i]].k1);
    EXPECT_EQ(part[i].c[2], all[subset[i]].c[2]);
  }
  // Threads do not change results.
  o.threads = 1;
  std::vector<MongeForm> one(m.num_vertices());
  estimate_mesh(view(m), a, {}, o, one);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) ASSERT_EQ(one[v].b[0], all[v].b[0]);
}

TEST(EstimateMesh, SmallComponentsAndIsolatedVerticesAreFlaggedNotFatal) {
  TriMesh m = wavy_grid(10, 0.05);
  const index_t base = static_cast<index_t>(m.num_vertices());
  // A lone triangle (3 points: only a plane fits) and an isolated vertex.
  m.positions.insert(m.positions.end(), {5, 5, 5, 5.1, 5, 5, 5, 5.1, 5, 9, 9, 9});
  m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2});
  EstimateOptions o;
  const std::vector<MongeForm> q = estimate_mesh(m, o);
  EXPECT_EQ(q[base].degree, 1);
  EXPECT_TRUE(q[base].flags & monge_flag::degree_lowered);
  EXPECT_NEAR(std::abs(q[base].n[2]), 1.0, 1e-12);
  EXPECT_TRUE(q[base + 3].flags & monge_flag::isolated);
  EXPECT_TRUE(std::isnan(q[base + 3].k1));
  EXPECT_TRUE(std::isfinite(q[60].k1));
  EXPECT_TRUE(q[0].flags & monge_flag::boundary);
}

TEST(EstimateMesh, RingsAndNeighborsOptionsAreHonoured) {
  const TriMesh m = wavy_grid(30, 0.02);
  EstimateOptions o;
  o.jet.degree = 4;
  o.neighborhood = {NeighborhoodRule::Kind::rings, 0, 1};  // 7 points < N_4 = 15: points are added
  std::vector<MongeForm> q = estimate_mesh(m, o);
  const index_t centre = 15 * 31 + 15;
  EXPECT_TRUE(q[centre].flags & monge_flag::points_added);
  EXPECT_EQ(q[centre].degree, 4);
  o.neighborhood = {NeighborhoodRule::Kind::exactly, 25, 0};
  q = estimate_mesh(m, o);
  EXPECT_EQ(q[centre].flags & monge_flag::points_added, 0u);
}

TEST(EstimatePointCloud, AgreesWithTheMeshPathOnTheSameSamples) {
  const TriMesh m = wavy_grid(60, 0.01);
  EstimateOptions o;
  o.neighborhood = {NeighborhoodRule::Kind::exactly, 30, 0};
  const std::vector<MongeForm> qm = estimate_mesh(m, o);
  PointCloud c;
  c.positions = m.positions;  // no normals: orientation by propagation
  const std::vector<MongeForm> qc = estimate_point_cloud(c, o);
  std::size_t compared = 0;
  for (int j = 10; j <= 50; ++j)
    for (int i = 10; i <= 50; ++i) {
      const std::size_t v = j * 61 + i;
      EXPECT_NEAR(qm[v].n[0] * qc[v].n[0] + qm[v].n[1] * qc[v].n[1] + qm[v].n[2] * qc[v].n[2], 1.0, 1e-6);
      EXPECT_NEAR(qm[v].k1, qc[v].k1, 2e-3);
      EXPECT_NEAR(qm[v].k2, qc[v].k2, 2e-3);
      ++compared;
    }
  EXPECT_EQ(compared, 41u * 41u);
}

TEST(EstimateMesh, RenumberedWalkGivesTheSameResultsInInputOrder) {
  // A shuffled numbering triggers the breadth-first copy; results must be the
  // same Monge forms (up to rounding from the points' order), at the same indices.
  TriMesh m = wavy_grid(80, 0.01);
  const std::size_t nv = m.num_vertices();
  std::vector<index_t> new_of_old(nv);
  for (std::size_t v = 0; v < nv; ++v) new_of_old[v] = static_cast<index_t>(v);
  std::mt19937 g(9);
  std::shuffle(new_of_old.begin(), new_of_old.end(), g);
  TriMesh s;
  s.positions.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) s.positions[3 * new_of_old[v] + k] = m.positions[3 * v + k];
  for (index_t t : m.triangles) s.triangles.push_back(new_of_old[t]);
  for (NeighborhoodRule rule : {NeighborhoodRule{}, NeighborhoodRule{NeighborhoodRule::Kind::exactly, 30, 0}}) {
    EstimateOptions o;
    o.neighborhood = rule;
    o.renumber = EstimateOptions::Renumber::never;
    const std::vector<MongeForm> plain = estimate_mesh(s, o);
    o.renumber = EstimateOptions::Renumber::always;
    const std::vector<MongeForm> copy = estimate_mesh(s, o);
    o.renumber = EstimateOptions::Renumber::automatic;
    const std::vector<MongeForm> autom = estimate_mesh(s, o);
    const std::vector<MongeForm> original = estimate_mesh(m, o);
    for (std::size_t v = 0; v < nv; ++v) {
      const MongeForm& a = plain[new_of_old[v]];
      for (const MongeForm* b : {&copy[new_of_old[v]], &autom[new_of_old[v]], &original[v]}) {
        ASSERT_NEAR(a.k1, b->k1, 1e-9 * (1 + std::abs(a.k1))) << v;
        ASSERT_NEAR(a.k2, b->k2, 1e-9 * (1 + std::abs(a.k2))) << v;
        ASSERT_NEAR(a.b[0], b->b[0], 1e-7 * (1 + std::abs(a.b[0]))) << v;
        ASSERT_EQ(a.flags, b->flags) << v;
        ASSERT_EQ(a.degree, b->degree) << v;
      }
    }
    // A subset of the shuffled mesh through the copy lands at its own slots.
    std::vector<index_t> subset = {new_of_old[0], new_of_old[3000], new_of_old[6560]};
    std::vector<MongeForm> part(subset.size());
    o.renumber = EstimateOptions::Renumber::always;
    const Csr a = vertex_adjacency(s.triangles, nv);
    estimate_mesh(view(s), a, subset, o, part);
    for (std::size_t i = 0; i < subset.size(); ++i) EXPECT_EQ(part[i].k1, copy[subset[i]].k1);
  }
}
