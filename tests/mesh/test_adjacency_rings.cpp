#include <jetridge/mesh.hpp>
#include <jetridge/neighborhood.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace jetridge;

namespace {
// A regular triangulated grid whose interior vertices have 6 neighbours
// (each square split along the same diagonal).
TriMesh six_regular_grid(int n) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.insert(m.positions.end(), {double(i), double(j), 0.0});
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}
}  // namespace

TEST(Adjacency, TetrahedronRowsAreTheOtherThreeVertices) {
  TriMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  const Csr a = vertex_adjacency(m.triangles, 4);
  ASSERT_EQ(a.size(), 4u);
  for (index_t v = 0; v < 4; ++v) {
    std::vector<index_t> row(a.row(v).begin(), a.row(v).end()), want;
    for (index_t u = 0; u < 4; ++u)
      if (u != v) want.push_back(u);
    EXPECT_EQ(row, want);
  }
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.non_manifold_edges, 0u);
  EXPECT_NEAR(signed_volume(view(m)), 1.0 / 6.0, 1e-15);  // outward orientation
}

TEST(Adjacency, IsolatedVertexHasEmptyRowAndIsDiagnosed) {
  TriMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5};
  m.triangles = {0, 1, 2};
  const Csr a = vertex_adjacency(m.triangles, 4);
  EXPECT_EQ(a.row(3).size(), 0u);
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_EQ(d.isolated_vertices, 1u);
  EXPECT_EQ(d.boundary_edges, 3u);
}

TEST(Adjacency, NonManifoldEdgeIsCounted) {
  TriMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};  // edge 0-1 in three faces
  EXPECT_EQ(diagnose(view(m)).non_manifold_edges, 1u);
}

TEST(Rings, RegularGridRingSizesAre6kAndRuleKindsHold) {
  const TriMesh m = six_regular_grid(20);
  const Csr a = vertex_adjacency(m.triangles, m.num_vertices());
  const index_t centre = 10 * 21 + 10;
  RingCollector rc(m.num_vertices());
  std::vector<index_t> out;
  for (int r = 1; r <= 4; ++r) {
    rc.collect(a, m.positions, centre, {NeighborhoodRule::Kind::rings, 0, r}, out);
    EXPECT_EQ(out.size(), static_cast<std::size_t>(1 + 3 * r * (r + 1))) << r;  // 1 + 6 + 12 + ...
    EXPECT_EQ(out.front(), centre);
    EXPECT_EQ(std::set<index_t>(out.begin(), out.end()).size(), out.size());
  }
  // Whole rings until strictly more than 15 points: 19 (two rings).
  rc.collect(a, m.positions, centre, {NeighborhoodRule::Kind::at_least, 15, 0}, out);
  EXPECT_EQ(out.size(), 19u);
  // Exactly 10: the whole first ring (7 points) plus the 3 nearest of the second ring.
  rc.collect(a, m.positions, centre, {NeighborhoodRule::Kind::exactly, 10, 0}, out);
  ASSERT_EQ(out.size(), 10u);
  const double* c = &m.positions[3 * centre];
  for (std::size_t i = 7; i < 10; ++i) {
    const double* p = &m.positions[3 * out[i]];
    // Nearest second-ring points of this grid are at distance sqrt(2) or 2 — never the far corners sqrt(5).
    EXPECT_LT(std::hypot(p[0] - c[0], p[1] - c[1]), 2.01);
  }
}

TEST(Rings, SmallComponentStopsWithoutError) {
  TriMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.triangles = {0, 1, 2};
  const Csr a = vertex_adjacency(m.triangles, 3);
  RingCollector rc(3);
  std::vector<index_t> out;
  rc.collect(a, m.positions, 0, {NeighborhoodRule::Kind::exactly, 15, 0}, out);
  EXPECT_EQ(out.size(), 3u);
}

TEST(PointCloud, KnnReturnsSelfFirstThenNearest) {
  std::vector<double> p;
  for (int i = 0; i < 10; ++i) p.insert(p.end(), {double(i), 0.0, 0.0});
  PointCloudIndex idx(p);
  std::vector<index_t> nb;
  std::vector<double> d2;
  idx.knn(4, 3, nb, d2);
  ASSERT_EQ(nb.size(), 3u);
  EXPECT_EQ(nb[0], 4);
  EXPECT_EQ(std::set<index_t>(nb.begin() + 1, nb.end()), (std::set<index_t>{3, 5}));
}

TEST(PointCloud, RoughNormalOfPlanarSamplesIsThePlaneNormal) {
  // Points on the plane z = 0.5 x (normal proportional to (-0.5, 0, 1)).
  std::vector<double> p = {0, 0, 0};
  std::vector<index_t> nb;
  for (int i = 0; i < 12; ++i) {
    const double a = 0.5 * i, r = 0.1 + 0.01 * i;
    p.insert(p.end(), {r * std::cos(a), r * std::sin(a), 0.5 * r * std::cos(a)});
    nb.push_back(i + 1);
  }
  double n[3];
  ASSERT_TRUE(rough_normal(p, 0, nb, n));
  const double l = std::sqrt(1.25);
  EXPECT_NEAR(std::abs(n[0] * -0.5 / l + n[2] / l), 1.0, 1e-12);
}
