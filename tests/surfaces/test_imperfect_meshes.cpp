// Imperfect meshes of the test surfaces: Gaussian noise along the exact normals
// (its sigma measured back from the surface) and irregular meshes by Delaunay
// refinement (closed manifolds or a disk, vertex counts, orientation, how far
// the vertices are from the surface, irregular valences).
#include <jetridge/mesh.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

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

// Every vertex's faces form one fan (closed, or open on the border of a disk).
bool vertex_manifold(const TriMesh& m) {
  std::vector<std::vector<std::pair<index_t, index_t>>> link(m.num_vertices());
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      link[m.triangles[3 * f + k]].push_back({m.triangles[3 * f + (k + 1) % 3], m.triangles[3 * f + (k + 2) % 3]});
  for (const auto& l : link) {
    if (l.empty()) return false;
    // Start at an edge whose first end is no other's second (the open fan's start), if any.
    std::size_t start = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (std::none_of(l.begin(), l.end(), [&](const auto& e) { return e.second == l[i].first; })) start = i;
    std::size_t steps = 1;
    index_t at = l[start].second;
    while (at != l[start].first) {
      const auto it = std::find_if(l.begin(), l.end(), [&](const auto& e) { return e.first == at; });
      if (it == l.end()) break;  // the end of an open fan
      at = it->second;
      if (++steps > l.size()) return false;
    }
    if (steps != l.size()) return false;
  }
  return true;
}

// Share of vertices with 6 neighbours: near 1 on a geodesic sphere or a grid's interior.
double share_of_valence_6(const TriMesh& m) {
  const Csr adj = vertex_adjacency(m.triangles, m.num_vertices(), 1);
  std::size_t six = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) six += adj.row(static_cast<index_t>(v)).size() == 6;
  return static_cast<double>(six) / static_cast<double>(m.num_vertices());
}

// RMS of |F| / |grad F| over the vertices (the distance to the surface to first order), per mean edge.
double rms_distance_per_edge(const ImplicitSurface& s, const TriMesh& m) {
  double sum = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double d = s.distance_estimate(&m.positions[3 * v]);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(m.num_vertices())) / mean_edge_length(view(m));
}

}  // namespace

TEST(MeanEdgeLength, IsTheMeanOverEdgesCountedOnce) {
  // Unit square split along a diagonal: four sides of 1 and one of sqrt(2).
  TriMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  m.triangles = {0, 1, 2, 0, 2, 3};
  EXPECT_NEAR(mean_edge_length(view(m)), (4 + std::sqrt(2.0)) / 5, 1e-15);
}

TEST(PerturbAlongNormals, TheEllipsoidsNoiseHasTheAskedSigmaMeasuredFromTheSurface) {
  const Ellipsoid e;
  const TriMesh clean = ellipsoid_mesh(e, 32);  // 10242 vertices
  const double edge = mean_edge_length(view(clean));
  const std::vector<double> normals = exact_normals(e, view(clean));
  for (const double sigma : {0.005, 0.02, 0.05}) {
    TriMesh noisy = clean;
    const std::vector<double> offsets = perturb_along_normals(noisy, normals, sigma, 7);
    ASSERT_EQ(offsets.size(), clean.num_vertices());
    // Sample moments of 10242 draws: the standard deviation within 3 % (its own error is 0.7 %),
    // the mean within 4 standard errors, about 68.3 % within one sigma.
    double sum = 0, sum2 = 0;
    std::size_t within = 0;
    for (const double s : offsets) {
      sum += s, sum2 += s * s;
      within += std::abs(s) < sigma * edge;
    }
    const double N = static_cast<double>(offsets.size());
    EXPECT_NEAR(std::sqrt(sum2 / N) / (sigma * edge), 1.0, 0.03) << sigma;
    EXPECT_LT(std::abs(sum / N), 4 * sigma * edge / std::sqrt(N)) << sigma;
    EXPECT_NEAR(static_cast<double>(within) / N, 0.6827, 0.02) << sigma;
    // Each vertex moved by its offset along its normal, and nothing else.
    for (std::size_t v = 0; v < clean.num_vertices(); ++v)
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(noisy.positions[3 * v + k], clean.positions[3 * v + k] + offsets[v] * normals[3 * v + k], 1e-15);
    // Measured back from the surface: the distance of the noisy vertices to the ellipsoid.
    EXPECT_NEAR(rms_distance_per_edge(e, noisy) / sigma, 1.0, 0.04) << sigma;
  }
}

TEST(PerturbAlongNormals, TheBezierGridsNoiseHasTheAskedSigmaMeasuredFromTheHeights) {
  const HeightField f{HeightField::Kind::bezier44};
  const TriMesh clean = height_field_grid(f, 0, 1, 0, 1, 100, 100);  // 10201 vertices
  const double edge = mean_edge_length(view(clean));
  TriMesh noisy = clean;
  perturb_along_normals(noisy, exact_normals(f, view(clean)), 0.01, 3);
  // Distance to the graph to first order: (z - h(x, y)) / sqrt(1 + h_u^2 + h_v^2).
  double sum2 = 0;
  for (std::size_t v = 0; v < noisy.num_vertices(); ++v) {
    const double* p = &noisy.positions[3 * v];
    double d[6];
    f.derivatives(p[0], p[1], d);
    const double dist = (p[2] - d[0]) / std::sqrt(1 + d[1] * d[1] + d[2] * d[2]);
    sum2 += dist * dist;
  }
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(noisy.num_vertices())) / (0.01 * edge), 1.0, 0.03);
}

TEST(PerturbAlongNormals, TheSeedDecidesTheNoise) {
  const Ellipsoid e;
  const TriMesh clean = ellipsoid_mesh(e, 8);
  const std::vector<double> normals = exact_normals(e, view(clean));
  TriMesh a = clean, b = clean, c = clean, zero = clean;
  perturb_along_normals(a, normals, 0.01, 11);
  perturb_along_normals(b, normals, 0.01, 11);
  perturb_along_normals(c, normals, 0.01, 12);
  const std::vector<double> none = perturb_along_normals(zero, normals, 0.0, 11);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_NE(a.positions, c.positions);
  EXPECT_EQ(zero.positions, clean.positions);
  EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](double s) { return s == 0; }));
  EXPECT_THROW(perturb_along_normals(a, normals, -0.01, 1), std::invalid_argument);
  EXPECT_THROW(perturb_along_normals(a, normals, NAN, 1), std::invalid_argument);
  EXPECT_THROW(perturb_along_normals(a, std::span<const double>(normals).first(normals.size() - 3), 0.01, 1),
               std::invalid_argument);
}

TEST(IrregularMeshes, TheEllipsoidsIsAClosedOutwardSphereOffTheSurfaceByAFewPercentOfAnEdge) {
  const Ellipsoid e;
  const TriMesh m = irregular_ellipsoid_mesh(e, 8000, 1);
  EXPECT_GT(m.num_vertices(), 7200u);
  EXPECT_LT(m.num_vertices(), 8800u);
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.non_manifold_edges, 0u);
  EXPECT_EQ(d.isolated_vertices, 0u);
  EXPECT_TRUE(vertex_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 2);
  // Outward, and the volume of the ellipsoid (4/3 pi abc) within 1 %.
  EXPECT_NEAR(signed_volume(view(m)) / (4.0 / 3 * std::numbers::pi * e.a * e.b * e.c), 1.0, 0.01);
  // Not on the surface to rounding (the regular mesher projects; this one does not), and
  // within CGAL's error bound (1e-3 of the ball's radius 1.05).
  const double rms = rms_distance_per_edge(e, m);
  std::printf("ellipsoid, %zu vertices: RMS distance to the surface %.2f %% of the mean edge, %.0f %% of valence 6\n",
              m.num_vertices(), 100 * rms, 100 * share_of_valence_6(m));
  EXPECT_GT(rms, 2e-3);  // measured: 0.66 % (ellipsoid, 7996 vertices), 1.18 % (blend, 7785)
  EXPECT_LT(rms, 0.05);
  double worst = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) worst = std::max(worst, e.distance_estimate(&m.positions[3 * v]));
  EXPECT_LT(worst, 1.05e-3 * 1.5);
  // Irregular: a geodesic sphere has all but 12 vertices of valence 6.
  EXPECT_LT(share_of_valence_6(m), 0.7);
  EXPECT_GT(share_of_valence_6(ellipsoid_mesh(e, 16)), 0.99);
  // The same seed gives the same mesh, another seed another one.
  const TriMesh small = irregular_ellipsoid_mesh(e, 2000, 1);
  EXPECT_EQ(irregular_ellipsoid_mesh(e, 2000, 1).positions, small.positions);
  EXPECT_NE(irregular_ellipsoid_mesh(e, 2000, 2).positions, small.positions);
}

TEST(IrregularMeshes, TheBlendsIsAClosedOutwardSphereOffTheSurface) {
  const EllipsoidBlend blend;
  const TriMesh m = irregular_blend_mesh(blend, 8000, 1);
  EXPECT_GT(m.num_vertices(), 7200u);
  EXPECT_LT(m.num_vertices(), 8800u);
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.non_manifold_edges, 0u);
  EXPECT_TRUE(vertex_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_GT(signed_volume(view(m)), 0);
  const double rms = rms_distance_per_edge(blend, m);
  std::printf("blend, %zu vertices: RMS distance to the surface %.2f %% of the mean edge, %.0f %% of valence 6\n",
              m.num_vertices(), 100 * rms, 100 * share_of_valence_6(m));
  EXPECT_GT(rms, 2e-3);  // measured: 0.66 % (ellipsoid, 7996 vertices), 1.18 % (blend, 7785)
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(share_of_valence_6(m), 0.7);
}

TEST(IrregularMeshes, TheBezierPatchsIsADiskOnTheSurfaceFacingUp) {
  const HeightField f{HeightField::Kind::bezier44};
  const TriMesh m = irregular_height_field_mesh(f, 0, 1, 0, 1, 10000);
  EXPECT_GT(m.num_vertices(), 9000u);
  EXPECT_LT(m.num_vertices(), 11000u);
  const MeshDiagnostics d = diagnose(view(m));
  EXPECT_EQ(d.non_manifold_edges, 0u);
  EXPECT_EQ(d.isolated_vertices, 0u);
  EXPECT_GT(d.boundary_edges, 100u);
  EXPECT_TRUE(vertex_manifold(m));
  EXPECT_EQ(euler_characteristic(m), 1);
  double area = 0;
  for (std::size_t f3 = 0; f3 < m.num_faces(); ++f3) {
    const double* a = &m.positions[3 * m.triangles[3 * f3]];
    const double* b = &m.positions[3 * m.triangles[3 * f3 + 1]];
    const double* c = &m.positions[3 * m.triangles[3 * f3 + 2]];
    const double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    ASSERT_GT(z, 0) << "face " << f3 << " does not face up";
    area += z / 2;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);  // the triangles tile [0, 1]^2
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double* p = &m.positions[3 * v];
    ASSERT_TRUE(p[0] >= 0 && p[0] <= 1 && p[1] >= 0 && p[1] <= 1) << v;
    ASSERT_EQ(p[2], f.value(p[0], p[1])) << v;
  }
  std::printf("Bezier patch, %zu vertices: %.0f %% of valence 6\n", m.num_vertices(), 100 * share_of_valence_6(m));
  EXPECT_LT(share_of_valence_6(m), 0.7);
  EXPECT_EQ(irregular_height_field_mesh(f, 0, 1, 0, 1, 10000).positions, m.positions);
  EXPECT_THROW(irregular_height_field_mesh(f, 0, 1, 1, 1, 10000), std::invalid_argument);
}
