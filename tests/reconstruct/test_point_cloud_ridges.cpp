// Ridges and umbilics of point clouds (no mesh): random area-uniform samples of
// the ellipsoid (axes 1, 0.8, 0.6), of the thesis's (4,4) Bézier surface and of
// the blend of two ellipsoids, through jets on the points, the advancing-front
// surface through them and ch. 5 on it. Umbilic counts, indices and positions
// against the exact ones; ridge lines against the exact ridges (the ellipsoid's
// principal sections) or the mesh pipeline on a fine grid of the same surface.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/reconstruct.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include "reconstruct/cloud_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

using namespace jetridge;
using namespace jetridge::testing_detail;

namespace {

double index_sum(const RidgeReport& r) {
  double s = 0;
  for (const Umbilic& u : r.umbilics) s += u.index;
  return s;
}

// Ramanujan's approximation of the perimeter of an ellipse (relative error below 1e-9 here).
double ellipse_perimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return std::numbers::pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

struct Expected {
  std::vector<std::array<double, 3>> positions;
  std::vector<double> indices;
};

// Umbilics found one to one within `tol` of the exact ones, with the same index.
void expect_umbilics(const RidgeReport& r, const Expected& e, double tol, const char* what) {
  EXPECT_EQ(r.umbilics.size(), e.positions.size()) << what;
  const auto m = match_umbilics(r.umbilics, e.positions);
  double worst = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    ASSERT_GE(m[k].second, 0) << what;
    EXPECT_LT(m[k].first, tol) << what << ": exact umbilic " << e.positions[k][0] << ", " << e.positions[k][1] << ", "
                               << e.positions[k][2];
    EXPECT_EQ(r.umbilics[m[k].second].index, e.indices[k]) << what << ": exact umbilic " << k;
    worst = std::max(worst, m[k].first);
  }
  std::printf("[ %s ] %zu umbilics (exact %zu), worst distance %.4f\n", what, r.umbilics.size(), e.positions.size(), worst);
}

PointCloudRidges cloud_ridges(const PointCloud& cloud) {
  return extract_ridges_point_cloud(cloud, EstimateOptions{}, RidgeOptions{});
}

void print_surface(const char* what, const PointCloudRidges& r) {
  std::printf("[ %s ] %zu points, %zu used, %zu faces, %zu boundary edges, %zu components (%zu closed), %zu normals "
              "turned; %zu lines\n",
              what, r.surface.mesh.num_vertices(), r.surface.points_used, r.surface.mesh.num_faces(),
              r.surface.boundary_edges, r.surface.components, r.surface.closed_components, r.surface.normals_flipped,
              r.report.lines.size());
}

}  // namespace

// ------------------------------------------------------------------ Monge forms and the surface

TEST(PointCloudSurface, FlippedMongeFormIsTheFitWithTheOppositeNormal) {
  const PointCloud cloud = sample_height_field(HeightField::from_name("bezier"), 0, 1, 0, 1, 3000, 7);
  JetFitter fitter;
  for (std::size_t i : {10u, 500u, 2999u}) {
    // The 40 points nearest to point i.
    std::vector<std::pair<double, std::size_t>> d;
    for (std::size_t j = 0; j < cloud.num_points(); ++j) d.emplace_back(dist3(&cloud.positions[3 * i], &cloud.positions[3 * j]), j);
    std::sort(d.begin(), d.end());
    std::vector<double> pts;
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 3; ++k) pts.push_back(cloud.positions[3 * d[j].second + k]);
    const double up[3] = {0, 0, 1}, down[3] = {0, 0, -1};
    MongeForm a, b;
    fitter.fit(pts, up, a);
    fitter.fit(pts, down, b);
    ASSERT_GT(a.k1 - a.k2, 1e-3);  // not an umbilic: the frames are defined
    flip_monge_form(a);
    const double tol = 1e-9 * (1 + std::abs(b.k1) + std::abs(b.c[0]));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(a.n[k], b.n[k], 1e-12);
      EXPECT_NEAR(a.d1[k], b.d1[k], 1e-9);
      EXPECT_NEAR(a.d2[k], b.d2[k], 1e-9);
    }
    EXPECT_NEAR(a.k1, b.k1, tol);
    EXPECT_NEAR(a.k2, b.k2, tol);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a.b[k], b.b[k], tol) << "b" << k;
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(a.c[k], b.c[k], 10 * tol) << "c" << k;
    EXPECT_NEAR(a.P1, b.P1, 10 * tol * (1 + std::abs(b.P1)));
    EXPECT_NEAR(a.P2, b.P2, 10 * tol * (1 + std::abs(b.P2)));
    flip_monge_form(a);
    flip_monge_form(a);
    EXPECT_NEAR(a.k1, b.k1, tol);  // twice: the same again
  }
}

TEST(PointCloudSurface, EllipsoidCloudGetsAClosedOutwardSurfaceThroughAllItsPoints) {
  const Ellipsoid e(1, 0.8, 0.6);
  const PointCloud cloud = sample_ellipsoid(e, 20000, 3, /*normals=*/true);
  // Oriented by inward normals: a closed component is made outward anyway.
  std::vector<double> inward = cloud.normals;
  for (double& x : inward) x = -x;
  const Reconstruction r = reconstruct_surface(cloud.positions, inward);
  print_surface("ellipsoid surface", {r, {}, {}, 0});
  EXPECT_EQ(r.points_used, 20000u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.closed_components, 1u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.mesh.num_faces(), 2 * 20000u - 4);  // Euler: V - E + F = 2 with 3F = 2E
  const double exact_volume = 4.0 / 3 * std::numbers::pi * 1 * 0.8 * 0.6;
  EXPECT_GT(signed_volume(view(r.mesh)), 0.99 * exact_volume);
  EXPECT_LT(signed_volume(view(r.mesh)), exact_volume);  // inscribed
  // Every face's normal agrees with the exact outward normals of its corners.
  std::size_t against = 0;
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
    const index_t* t = &r.mesh.triangles[3 * f];
    const double *a = &r.mesh.positions[3 * t[0]], *b = &r.mesh.positions[3 * t[1]], *c = &r.mesh.positions[3 * t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double* m = &cloud.normals[3 * t[0]];
    against += n[0] * m[0] + n[1] * m[1] + n[2] * m[2] <= 0;
  }
  EXPECT_EQ(against, 0u);

  // The Monge forms fitted with inward normals are turned outward by the surface.
  EstimateOptions fit;
  PointCloud given = cloud;
  given.normals = inward;
  std::vector<MongeForm> monge = estimate_point_cloud(given, fit);
  Reconstruction s = surface_for_ridges(given, monge);
  EXPECT_EQ(s.normals_flipped, 20000u);
  std::size_t outward = 0;
  for (std::size_t i = 0; i < monge.size(); ++i) {
    const double* m = &cloud.normals[3 * i];
    outward += monge[i].n[0] * m[0] + monge[i].n[1] * m[1] + monge[i].n[2] * m[2] > 0.9;
    EXPECT_FALSE(monge[i].flags & monge_flag::unoriented);
    EXPECT_LT(monge[i].k1, 0);  // outward: convex means k1, k2 < 0
  }
  EXPECT_EQ(outward, 20000u);
}

TEST(PointCloudSurface, DuplicatePointsAreLeftOffAndFlatCloudsRefused) {
  PointCloud cloud = sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 2000, 5);
  for (int k = 0; k < 3; ++k) cloud.positions.push_back(cloud.positions[3 * 7 + k]);  // point 2000 repeats point 7
  std::vector<MongeForm> monge = estimate_point_cloud(cloud, EstimateOptions{});
  const Reconstruction r = surface_for_ridges(cloud, monge);
  EXPECT_EQ(r.points_used, 2000u);
  EXPECT_TRUE(r.on_surface[7]);
  EXPECT_FALSE(r.on_surface[2000]);
  EXPECT_TRUE(monge[2000].flags & monge_flag::isolated);
  EXPECT_FALSE(monge[7].flags & monge_flag::isolated);

  std::vector<double> flat;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) flat.insert(flat.end(), {0.1 * i, 0.1 * j, 0.0});
  EXPECT_THROW(reconstruct_surface(flat, {}), std::invalid_argument);
  EXPECT_THROW(reconstruct_surface(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}, {}), std::invalid_argument);
}

// ------------------------------------------------------------------ ridges and umbilics

TEST(PointCloudRidges, EllipsoidSampleFourUmbilicsAndThePrincipalSections) {
  const Ellipsoid e(1, 0.8, 0.6);
  Expected exact;
  for (const auto& p : e.umbilics()) exact.positions.push_back(p), exact.indices.push_back(0.5);
  for (const bool normals : {false, true}) {
    const PointCloud cloud = sample_ellipsoid(e, 20000, 11, normals);
    const PointCloudRidges r = cloud_ridges(cloud);
    print_surface(normals ? "ellipsoid 20k with normals" : "ellipsoid 20k", r);
    const double spacing = std::sqrt(4 * std::numbers::pi * 0.8 / 20000);  // about the mean distance between points
    expect_umbilics(r.report, exact, 2 * spacing, "ellipsoid cloud");
    EXPECT_EQ(index_sum(r.report), 2.0);
    // The three principal sections x = 0, y = 0, z = 0 are the ridges: most of the
    // reported length lies on them, and they are covered.
    const double tol = 0.5 * spacing;
    const auto [on, total] = length_near(r.report.lines, -1, tol, [](const double* m) {
      return std::min({std::abs(m[0]), std::abs(m[1]), std::abs(m[2])});
    });
    std::printf("[ ellipsoid cloud ] %.1f %% of %.2f ridge length within %.4f of a principal section\n", 100 * on / total,
                total, tol);
    EXPECT_GT(on / total, 0.9);
    const double axes[3] = {1, 0.8, 0.6};
    for (int plane = 0; plane < 3; ++plane) {
      const auto [near, unused] = length_near(r.report.lines, -1, tol, [&](const double* m) { return std::abs(m[plane]); });
      const double perimeter = ellipse_perimeter(axes[(plane + 1) % 3], axes[(plane + 2) % 3]);
      std::printf("[ ellipsoid cloud ] section %c = 0: %.1f %% of its perimeter covered\n", "xyz"[plane], 100 * near / perimeter);
      EXPECT_GT(near / perimeter, 0.85) << "plane " << plane;
      EXPECT_LT(near / perimeter, 1.15) << "plane " << plane;
    }
  }
}

TEST(PointCloudRidges, BezierSampleEightUmbilicsAndTheRidgesOfTheMesh) {
  const HeightField f = HeightField::from_name("bezier");
  Expected exact;
  for (const ExactUmbilic& u : height_field_umbilics(f)) exact.positions.push_back(u.position), exact.indices.push_back(u.index);
  ASSERT_EQ(exact.positions.size(), 8u);
  const PointCloud cloud = sample_height_field(f, 0, 1, 0, 1, 50000, 1);
  const PointCloudRidges r = cloud_ridges(cloud);
  print_surface("bezier 50k", r);
  EXPECT_EQ(r.surface.points_used, 50000u);
  EXPECT_GT(r.surface.folded_faces, 0u);  // slivers over the border, removed
  EXPECT_LT(r.surface.folded_faces, 400u);
  EXPECT_EQ(r.surface.normals_flipped, 0u);  // none left against the faces
  for (const MongeForm& m : r.monge) ASSERT_GT(m.n[2], 0);  // all up, as the propagation made them
  expect_umbilics(r.report, exact, 0.015, "bezier cloud");

  // The mesh pipeline on the 245^2 grid of the same surface as the reference ridge lines.
  const TriMesh grid = height_field_grid(f, 0, 1, 0, 1, 244, 244);
  const RidgeReport mesh = extract_ridges(view(grid), estimate_mesh(grid, EstimateOptions{}), RidgeOptions{});
  const double tol = 0.01;  // two mean spacings of the cloud
  for (int color = 0; color < 2; ++color) {
    CurveIndex mesh_lines(tol), cloud_lines(tol);
    for (const RidgeLine& l : mesh.lines)
      if (static_cast<int>(l.color) == color) mesh_lines.add_polyline(l.points, tol / 4);
    for (const RidgeLine& l : r.report.lines)
      if (static_cast<int>(l.color) == color) cloud_lines.add_polyline(l.points, tol / 4);
    const auto [on, total] = length_near(r.report.lines, color, tol, [&](const double* m) { return mesh_lines.distance(m); });
    const auto [covered, mesh_total] =
        length_near(mesh.lines, color, tol, [&](const double* m) { return cloud_lines.distance(m); });
    std::printf("[ bezier cloud ] %s: %.1f %% of the cloud's %.2f within %.3f of the mesh's; %.1f %% of the mesh's %.2f "
                "covered\n",
                color ? "red" : "blue", 100 * on / total, total, tol, 100 * covered / mesh_total, mesh_total);
    EXPECT_GT(on / total, 0.95);
    EXPECT_GT(covered / mesh_total, 0.8);
  }
}

TEST(PointCloudRidges, BlendSampleSixLemonsOrMonstarsAndTwoStars) {
  const EllipsoidBlend blend;
  const TriMesh mesh = blend_mesh(blend, blend_criteria(20000));
  Expected exact;
  for (const ImplicitUmbilic& u : find_umbilics(blend, mesh)) exact.positions.push_back(u.position), exact.indices.push_back(u.index);
  ASSERT_EQ(exact.positions.size(), 8u);
  const PointCloud cloud = sample_implicit(blend, mesh, 30000, 1);
  const PointCloudRidges r = cloud_ridges(cloud);
  print_surface("blend 30k", r);
  expect_umbilics(r.report, exact, 0.02, "blend cloud");
  EXPECT_EQ(index_sum(r.report), 2.0);
}


// Noisy clouds: each point moved along the exact normal by 1 % and 2 % of the
// mean spacing. The automatic scale measures the noise on the surface through
// the points and fits the jets again there: the ellipsoid's four umbilics, its
// principal sections, nothing of the noise's.
TEST(PointCloudRidges, NoisyEllipsoidSampleAtTheAutomaticScale) {
  const Ellipsoid e(1, 0.8, 0.6);
  Expected exact;
  for (const auto& p : e.umbilics()) exact.positions.push_back(p), exact.indices.push_back(0.5);
  const double spacing = std::sqrt(4 * std::numbers::pi * 0.8 / 20000);
  for (const double sigma : {0.01, 0.02}) {
    PointCloud cloud = sample_ellipsoid(e, 20000, 11, /*normals=*/true);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal(0.0, sigma * spacing);
    for (std::size_t i = 0; i < cloud.num_points(); ++i) {
      const double s = normal(rng);
      for (int k = 0; k < 3; ++k) cloud.positions[3 * i + k] += s * cloud.normals[3 * i + k];
    }
    EstimateOptions fit;
    fit.automatic_scale = true;
    const PointCloudRidges r = extract_ridges_point_cloud(cloud, fit, RidgeOptions{});
    const std::string what = "noisy ellipsoid cloud " + std::to_string(sigma);
    EXPECT_FALSE(r.scale.negligible) << what;
    EXPECT_EQ(r.fit_used.neighborhood.kind, NeighborhoodRule::Kind::radius) << what;
    EXPECT_NEAR(r.scale.noise / spacing, sigma, 0.4 * sigma) << what;  // spacing is not the surface's mean edge
    expect_umbilics(r.report, exact, 4 * spacing, what.c_str());
    EXPECT_EQ(index_sum(r.report), 2.0) << what;
    EXPECT_LE(r.report.lines.size(), 10u) << what;
    const auto [on, total] = length_near(r.report.lines, -1, spacing, [](const double* m) {
      return std::min({std::abs(m[0]), std::abs(m[1]), std::abs(m[2])});
    });
    EXPECT_GT(on / total, 0.9) << what;
  }
}

// The Bézier patch and the blend as noisy clouds (2 % of the spacing along the
// exact normal): their eight umbilics with the exact indices at the automatic scale.
TEST(PointCloudRidges, NoisyBezierAndBlendSamplesAtTheAutomaticScale) {
  auto noisy = [](PointCloud cloud, double spacing) {
    std::mt19937_64 rng(9);
    std::normal_distribution<double> normal(0.0, 0.02 * spacing);
    for (std::size_t i = 0; i < cloud.num_points(); ++i) {
      const double s = normal(rng);
      for (int k = 0; k < 3; ++k) cloud.positions[3 * i + k] += s * cloud.normals[3 * i + k];
    }
    cloud.normals.clear();  // as a scan without normals
    return cloud;
  };
  EstimateOptions fit;
  fit.automatic_scale = true;
  {
    const HeightField f = HeightField::from_name("bezier");
    Expected exact;
    for (const ExactUmbilic& u : height_field_umbilics(f)) exact.positions.push_back(u.position), exact.indices.push_back(u.index);
    const double spacing = std::sqrt(1.0 / 50000);
    const PointCloudRidges r = extract_ridges_point_cloud(noisy(sample_height_field(f, 0, 1, 0, 1, 50000, 1, true), spacing), fit, RidgeOptions{});
    EXPECT_FALSE(r.scale.negligible);
    expect_umbilics(r.report, exact, 0.03, "noisy bezier cloud");
    EXPECT_EQ(index_sum(r.report), -2.0);
    EXPECT_LE(r.report.lines.size(), 40u);
  }
  {
    const EllipsoidBlend blend;
    const TriMesh mesh = blend_mesh(blend, blend_criteria(20000));
    Expected exact;
    for (const ImplicitUmbilic& u : find_umbilics(blend, mesh)) exact.positions.push_back(u.position), exact.indices.push_back(u.index);
    const PointCloudRidges r = extract_ridges_point_cloud(noisy(sample_implicit(blend, mesh, 30000, 1, true), 0.004), fit, RidgeOptions{});
    EXPECT_FALSE(r.scale.negligible);
    expect_umbilics(r.report, exact, 0.04, "noisy blend cloud");
    EXPECT_EQ(index_sum(r.report), 2.0);
    EXPECT_LE(r.report.lines.size(), 25u);
  }
}
