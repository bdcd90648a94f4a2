// Meshes that are not smooth or not clean finish with a result (§5.5's
// "real world" meshes): boundaries, several components, non-manifold edges,
// degenerate and needle triangles, noise, failed vertices, tiny meshes.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace jetridge;

namespace {

// Every reported point is finite and every line point lies on a face of the mesh.
void expect_sane(const TriMesh& m, const RidgeReport& r) {
  for (const Umbilic& u : r.umbilics) {
    for (double x : u.position) EXPECT_TRUE(std::isfinite(x));
    EXPECT_TRUE(u.index == 0.5 || u.index == -0.5);
    EXPECT_GE(u.triangle, 0);
  }
  for (const RidgeLine& l : r.lines) {
    ASSERT_EQ(l.point_faces.size(), l.num_points());
    ASSERT_EQ(l.segment_types.size() + 1, l.num_points());
    for (double x : l.points) ASSERT_TRUE(std::isfinite(x));
    for (index_t f : l.point_faces) ASSERT_TRUE(f >= 0 && static_cast<std::size_t>(f) < m.num_faces());
    EXPECT_TRUE(std::isfinite(l.length) && std::isfinite(l.strength));
  }
  for (const auto& p : r.purple_points) EXPECT_TRUE(std::isfinite(p[0] + p[1] + p[2]));
}

RidgeReport run(const TriMesh& m) {
  const std::vector<MongeForm> monge = estimate_mesh(m, EstimateOptions{});
  return extract_ridges(view(m), monge, RidgeOptions{});
}

void append(TriMesh& to, const TriMesh& from, double dx) {
  const index_t base = static_cast<index_t>(to.num_vertices());
  for (std::size_t i = 0; i < from.positions.size(); ++i) to.positions.push_back(from.positions[i] + (i % 3 == 0 ? dx : 0));
  for (index_t t : from.triangles) to.triangles.push_back(t + base);
}

}  // namespace

TEST(UncleanMeshes, SeveralComponentsEachGetTheirUmbilics) {
  const Ellipsoid e(1, 0.8, 0.6);
  const TriMesh one = ellipsoid_mesh(e, ellipsoid_frequency(3000));
  TriMesh two;
  append(two, one, 0);
  append(two, one, 5);
  const RidgeReport r = run(two);
  expect_sane(two, r);
  EXPECT_EQ(r.umbilics.size(), 8u);  // four on each ellipsoid
  double sum = 0;
  for (const Umbilic& u : r.umbilics) sum += u.index;
  EXPECT_EQ(sum, 4.0);  // Euler characteristic 2 + 2
}

TEST(UncleanMeshes, NoisyDegenerateNeedleAndNonManifoldMeshesFinish) {
  const Ellipsoid e(1, 0.8, 0.6);
  TriMesh m = ellipsoid_mesh(e, ellipsoid_frequency(3000));
  // Noise of 1% of the edge length along random directions (a scan).
  std::mt19937 g(1);
  std::normal_distribution<double> N(0, 5e-4);
  for (double& x : m.positions) x += N(g);
  // A fin: a triangle on an existing edge (non-manifold), a degenerate triangle
  // (repeated vertex), a collinear one and a needle.
  const index_t a = m.triangles[0], b = m.triangles[1];
  const index_t base = static_cast<index_t>(m.num_vertices());
  m.positions.insert(m.positions.end(), {0, 0, 3, 2, 2, 2, 2.5, 2.5, 2.5, 3, 3, 3, 3, 3, 3.000001});
  m.triangles.insert(m.triangles.end(), {a, b, base, a, a, b, base + 1, base + 2, base + 3, base + 1, base + 3, base + 4});
  const RidgeReport r = run(m);
  expect_sane(m, r);
  EXPECT_FALSE(r.lines.empty());
}

TEST(UncleanMeshes, BoundariesTinyMeshesAndFailedVerticesFinish) {
  // An open grid (boundary), a single triangle, two triangles.
  const TriMesh grid = height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 40, 40, 0.9);
  expect_sane(grid, run(grid));
  TriMesh tri;
  tri.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  tri.triangles = {0, 1, 2};
  expect_sane(tri, run(tri));
  TriMesh quad;
  quad.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.3};
  quad.triangles = {0, 1, 2, 1, 3, 2};
  expect_sane(quad, run(quad));
  // Monge forms that failed (NaN) at a third of the vertices.
  std::vector<MongeForm> monge = estimate_mesh(grid, EstimateOptions{});
  for (std::size_t v = 0; v < monge.size(); v += 3) {
    set_nan(monge[v]);
    monge[v].flags = monge_flag::failed;
  }
  expect_sane(grid, extract_ridges(view(grid), monge, RidgeOptions{}));
  // An empty mesh.
  TriMesh empty;
  const RidgeReport r = extract_ridges(view(empty), {}, RidgeOptions{});
  EXPECT_TRUE(r.lines.empty() && r.umbilics.empty());
}
