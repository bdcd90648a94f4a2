#include <jetridge/mesh.hpp>
#include <jetridge/neighborhood.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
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

namespace {
// The grid with its vertices renumbered at random (as scans and merged meshes come).
TriMesh shuffled(const TriMesh& m, unsigned seed, std::vector<index_t>& new_of_old) {
  const std::size_t nv = m.num_vertices();
  new_of_old.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) new_of_old[v] = static_cast<index_t>(v);
  std::mt19937 g(seed);
  std::shuffle(new_of_old.begin(), new_of_old.end(), g);
  TriMesh s;
  s.positions.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) s.positions[3 * new_of_old[v] + k] = m.positions[3 * v + k];
  for (index_t t : m.triangles) s.triangles.push_back(new_of_old[t]);
  return s;
}
}  // namespace

TEST(Adjacency, RowsAreSortedUniqueAndSymmetricOnAShuffledGrid) {
  std::vector<index_t> map;
  const TriMesh m = shuffled(six_regular_grid(30), 3, map);
  const Csr a = vertex_adjacency(m.triangles, m.num_vertices());
  std::size_t entries = 0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    const auto row = a.row(static_cast<index_t>(v));
    entries += row.size();
    for (std::size_t j = 1; j < row.size(); ++j) ASSERT_LT(row[j - 1], row[j]);
    for (index_t w : row) {
      ASSERT_NE(w, static_cast<index_t>(v));
      const auto back = a.row(w);
      ASSERT_TRUE(std::binary_search(back.begin(), back.end(), static_cast<index_t>(v)));
    }
  }
  EXPECT_EQ(entries, 2u * (3u * 30 * 30 + 2u * 30));  // 2 x edges of the grid
}

TEST(Reorder, BreadthFirstOrderIsAPermutationAndKeepsTheGraph) {
  std::vector<index_t> map;
  TriMesh m = shuffled(six_regular_grid(30), 7, map);
  // A second component, so the order must restart.
  const index_t base = static_cast<index_t>(m.num_vertices());
  m.positions.insert(m.positions.end(), {100, 0, 0, 101, 0, 0, 100, 1, 0});
  m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2});
  const Csr a = vertex_adjacency(m.triangles, m.num_vertices());
  const std::vector<index_t> order = breadth_first_order(a);
  ASSERT_EQ(order.size(), m.num_vertices());
  const std::vector<index_t> rank = inverse_permutation(order);
  for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(rank[order[i]], static_cast<index_t>(i));
  const Csr b = permuted_adjacency(a, order, rank);
  for (std::size_t i = 0; i < order.size(); ++i) {
    std::vector<index_t> mapped;
    for (index_t w : a.row(order[i])) mapped.push_back(rank[w]);
    const auto row = b.row(static_cast<index_t>(i));
    ASSERT_EQ(std::vector<index_t>(row.begin(), row.end()), mapped);
  }
  // Breadth-first numbers neighbours closely: far below the shuffled gap.
  EXPECT_GT(mean_index_gap(a), 200.0);
  EXPECT_LT(mean_index_gap(b), 60.0);
}

TEST(Rings, ExactlyRuleTakesTheNearestOfTheLastRingWithTiesToTheSmallerLabel) {
  // Against a brute force on a perturbed, shuffled grid: the last ring's
  // points sorted by (distance, label), the first `take` kept.
  // The regular grid has many equally distant points: ties must follow the labels.
  for (double amplitude : {0.0, 0.2}) {
  std::vector<index_t> map;
  TriMesh m = six_regular_grid(24);
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(-amplitude, amplitude);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) m.positions[3 * v] += U(g), m.positions[3 * v + 1] += U(g);
  m = shuffled(m, 5, map);
  const Csr a = vertex_adjacency(m.triangles, m.num_vertices());
  std::vector<index_t> labels(m.num_vertices());
  for (std::size_t v = 0; v < labels.size(); ++v) labels[v] = static_cast<index_t>(labels.size() - 1 - v);
  for (bool with_labels : {false, true}) {
    RingCollector rc(m.num_vertices(), with_labels ? std::span<const index_t>(labels) : std::span<const index_t>());
    RingCollector whole(m.num_vertices());
    std::vector<index_t> out, two, three;
    for (int count : {10, 30, 70}) {
      for (index_t v = 0; v < static_cast<index_t>(m.num_vertices()); v += 7) {
        const int rings = rc.collect(a, m.positions, v, {NeighborhoodRule::Kind::exactly, count, 0}, out);
        if (static_cast<int>(out.size()) < count) continue;  // near the border
        ASSERT_EQ(out.size(), static_cast<std::size_t>(count));
        whole.collect(a, m.positions, v, {NeighborhoodRule::Kind::rings, 0, rings - 1}, two);
        whole.collect(a, m.positions, v, {NeighborhoodRule::Kind::rings, 0, rings}, three);
        const std::set<index_t> inner(two.begin(), two.end());
        std::vector<std::pair<std::uint64_t, index_t>> last;  // (key, vertex)
        const double* p = &m.positions[3 * v];
        for (index_t w : three)
          if (!inner.count(w)) {
            const double* q = &m.positions[3 * w];
            const double d = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
            last.push_back({ring_key(static_cast<float>(d), with_labels ? labels[w] : w), w});
          }
        std::sort(last.begin(), last.end());
        std::set<index_t> expect = inner;
        for (std::size_t i = 0; expect.size() < static_cast<std::size_t>(count); ++i)
          expect.insert(last[i].second);
        ASSERT_EQ(std::set<index_t>(out.begin(), out.end()), expect) << v << " " << count;
      }
    }
  }
  }
}

TEST(EdgeTopology, GridEdgesFacesAndBoundary) {
  const int n = 5;
  const TriMesh m = six_regular_grid(n);
  const EdgeTopology t = edge_topology(view(m));
  // Euler: E = V + F - 1 for a disk.
  EXPECT_EQ(t.num_edges(), m.num_vertices() + m.num_faces() - 1);
  std::size_t boundary = 0;
  for (std::size_t e = 0; e < t.num_edges(); ++e) {
    EXPECT_LT(t.edge_vertices[2 * e], t.edge_vertices[2 * e + 1]);
    boundary += t.edge_faces[2 * e + 1] < 0;
    EXPECT_FALSE(t.non_manifold[e]);
  }
  EXPECT_EQ(boundary, 4u * n);
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) {
      const index_t e = t.face_edges[3 * f + i];
      const index_t a = m.triangles[3 * f + i], b = m.triangles[3 * f + (i + 1) % 3];
      EXPECT_EQ(std::minmax(a, b), std::minmax(t.edge_vertices[2 * e], t.edge_vertices[2 * e + 1]));
      const index_t g = t.opposite_face(static_cast<index_t>(f), i);
      if (g >= 0) {  // the neighbour shares the side, in the opposite direction (consistent orientation)
        bool found = false;
        for (int j = 0; j < 3; ++j)
          found |= m.triangles[3 * g + j] == b && m.triangles[3 * g + (j + 1) % 3] == a;
        EXPECT_TRUE(found);
      }
    }
  TriMesh nm;
  nm.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  nm.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  const EdgeTopology u = edge_topology(view(nm));
  const index_t e01 = u.face_edges[0];
  EXPECT_TRUE(u.non_manifold[e01]);
  EXPECT_EQ(u.opposite_face(0, 0), -1);
}
