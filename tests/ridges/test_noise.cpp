// Ridges and umbilics of noisy meshes: the automatic scale measures the noise,
// the triangle indices of a discrete connection sum to the Euler
// characteristic, and the umbilics found at the automatic scale are the exact
// ones of the ellipsoid, the blend of two ellipsoids and the (4,4) Bézier
// surface under Gaussian noise along the normal of 1 % and 2 % of an edge.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/scale.hpp>
#include <jetridge/surfaces.hpp>

#include "ridges/umbilic_detail.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace jetridge;

namespace {

// Each vertex moved along the exact normal by N(0, (sigma x mean edge)^2); the mean edge.
template <class Surface>
double add_noise(TriMesh& mesh, const Surface& surface, double sigma, unsigned seed) {
  const double edge = mean_edge_length(vertex_adjacency(mesh.triangles, mesh.num_vertices()), mesh.positions);
  perturb_along_normals(mesh, exact_normals(surface, view(mesh)), sigma, seed);
  return edge;
}

struct Pipeline {
  ScaleChoice scale;
  EstimateOptions used;
  RidgeReport report;
};

// The CLI's default pipeline: automatic scale, noise-aware umbilics and lines.
Pipeline run(const TriMesh& mesh) {
  Pipeline r;
  const Csr adj = vertex_adjacency(mesh.triangles, mesh.num_vertices());
  EstimateOptions o;
  o.automatic_scale = true;
  r.used = resolve_scale(view(mesh), adj, o, &r.scale);
  std::vector<MongeForm> monge(mesh.num_vertices());
  estimate_mesh(view(mesh), adj, {}, r.used, monge);
  r.report = extract_ridges(view(mesh), monge, noise_aware(RidgeOptions{}, r.scale, r.used));
  return r;
}

double index_sum(const RidgeReport& r) {
  double s = 0;
  for (const Umbilic& u : r.umbilics) s += u.index;
  return s;
}

// Every exact umbilic has a reported one of the same index within `tol`, one to one.
void expect_matched(const RidgeReport& r, const std::vector<std::array<double, 3>>& exact,
                    const std::vector<double>& index, double tol, const std::string& what) {
  std::vector<bool> used(r.umbilics.size(), false);
  for (std::size_t k = 0; k < exact.size(); ++k) {
    double best = 1e300;
    std::size_t at = r.umbilics.size();
    for (std::size_t i = 0; i < r.umbilics.size(); ++i) {
      const auto& p = r.umbilics[i].position;
      const double d = std::hypot(p[0] - exact[k][0], p[1] - exact[k][1], p[2] - exact[k][2]);
      if (!used[i] && d < best) best = d, at = i;
    }
    ASSERT_LT(at, r.umbilics.size()) << what;
    used[at] = true;
    EXPECT_LT(best, tol) << what << ": umbilic " << k << " at " << exact[k][0] << ", " << exact[k][1] << ", "
                         << exact[k][2];
    EXPECT_EQ(r.umbilics[at].index, index[k]) << what << ": umbilic " << k;
  }
}

}  // namespace

TEST(AutomaticScale, MeasuresTheNoiseAndGrowsWithIt) {
  const Ellipsoid e;
  double previous_radius = 0;
  for (const double sigma : {0.01, 0.02, 0.05}) {
    TriMesh mesh = ellipsoid_mesh(e, 32);
    const double edge = add_noise(mesh, e, sigma, 11);
    const Csr adj = vertex_adjacency(mesh.triangles, mesh.num_vertices());
    const ScaleChoice c = choose_scale(view(mesh), adj, JetOptions{});
    // The noise along the normal is sigma x edge; the vertex normals are not the
    // exact ones, and the edge itself is noisy: within 10 %.
    EXPECT_NEAR(c.noise / edge, sigma, 0.1 * sigma) << "sigma " << sigma;
    EXPECT_FALSE(c.negligible);
    EXPECT_GE(c.radius, previous_radius) << "sigma " << sigma;
    EXPECT_GT(c.radius, 5 * edge) << "sigma " << sigma;
    previous_radius = c.radius;
    // Noise alone gives k1 - k2 a spread that shrinks with the radius: at the
    // chosen one it is well below the ellipsoid's k1 - k2 away from the umbilics.
    EXPECT_GT(c.gap_noise_median, 0);
    EXPECT_LT(c.gap_noise_q99, 0.5) << "sigma " << sigma;
  }
  // Exact vertices: the fit's own bias only, the default rule is kept.
  const TriMesh exact = ellipsoid_mesh(e, 32);
  const Csr adj = vertex_adjacency(exact.triangles, exact.num_vertices());
  const ScaleChoice c = choose_scale(view(exact), adj, JetOptions{});
  EXPECT_TRUE(c.negligible);
  EXPECT_LT(c.noise, 1e-4 * c.mean_edge);
}

TEST(TriangleIndices, SumToTheEulerCharacteristicEvenUnderNoise) {
  // The default neighbourhood under 2 % noise: hundreds of spurious singular
  // triangles, and still the sum is exactly 2 chi on a closed mesh.
  for (const int frequency : {12, 32}) {
    TriMesh mesh = ellipsoid_mesh(Ellipsoid{}, frequency);
    add_noise(mesh, Ellipsoid{}, 0.02, 5);
    const std::vector<MongeForm> monge = estimate_mesh(mesh, EstimateOptions{});
    const EdgeTopology topo = edge_topology(view(mesh));
    const detail::TriangleIndices t = detail::triangle_indices(view(mesh), topo, monge, 0);
    EXPECT_EQ(t.unresolved, 0u);
    EXPECT_EQ(t.twice_sum, 4);  // chi = 2
    long nonzero = 0;
    for (signed char x : t.twice_index) nonzero += x != 0;
    if (frequency == 32) EXPECT_GT(nonzero, 50);  // the noise's pairs are there
  }
  // The torus: chi = 0, no umbilics on the exact surface.
  const TriMesh torus = torus_mesh(Torus{}, 60, 120);
  const std::vector<MongeForm> monge = estimate_mesh(torus, EstimateOptions{});
  const detail::TriangleIndices t = detail::triangle_indices(view(torus), edge_topology(view(torus)), monge, 0);
  EXPECT_EQ(t.twice_sum, 0);
  for (signed char x : t.twice_index) EXPECT_EQ(x, 0);
}

TEST(NoisyUmbilics, EllipsoidFourUmbilicsUpToFivePercent) {
  const Ellipsoid e;
  std::vector<double> index(4, 0.5);
  for (const double sigma : {0.01, 0.02, 0.05}) {
    TriMesh mesh = ellipsoid_mesh(e, 32);
    const double edge = add_noise(mesh, e, sigma, 3);
    const Pipeline r = run(mesh);
    const std::string what = "ellipsoid, noise " + std::to_string(sigma);
    EXPECT_EQ(r.report.umbilics.size(), 4u) << what;
    EXPECT_EQ(index_sum(r.report), 2) << what;
    expect_matched(r.report, e.umbilics(), index, 3 * edge, what);
    EXPECT_TRUE(r.report.closed);
    EXPECT_EQ(r.report.euler_characteristic, 2);
    // The six principal ellipses' arcs between the umbilics, nothing of the noise's.
    EXPECT_LE(r.report.lines.size(), 10u) << what;
    EXPECT_GE(r.report.lines.size(), 4u) << what;
  }
}

TEST(NoisyUmbilics, BlendSixLemonsTwoStarsAtTwoPercent) {
  const EllipsoidBlend blend;
  const TriMesh exact_mesh = blend_mesh(blend, blend_criteria(10000));
  std::vector<std::array<double, 3>> exact;
  std::vector<double> index;
  for (const ImplicitUmbilic& u : find_umbilics(blend, exact_mesh)) exact.push_back(u.position), index.push_back(u.index);
  ASSERT_EQ(exact.size(), 8u);
  for (const double sigma : {0.01, 0.02}) {
    TriMesh mesh = exact_mesh;
    const double edge = add_noise(mesh, blend, sigma, 7);
    const Pipeline r = run(mesh);
    const std::string what = "blend, noise " + std::to_string(sigma);
    EXPECT_EQ(r.report.umbilics.size(), 8u) << what;
    EXPECT_EQ(index_sum(r.report), 2) << what;
    expect_matched(r.report, exact, index, 4 * edge, what);
    EXPECT_LE(r.report.lines.size(), 25u) << what;
  }
}

TEST(NoisyUmbilics, BezierEightCertifiedUmbilicsAtTwoPercent) {
  // The certified umbilics of the same surface (polysurf, §7.3.2) as reference.
  const polysurf::Surface s =
      polysurf::read_surface_file(std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44_height.surf");
  const polysurf::UmbilicSet u = polysurf::umbilics(s);
  ASSERT_EQ(u.umbilics.size(), 8u);
  const HeightField f = HeightField::from_name("bezier");
  std::vector<std::array<double, 3>> exact;
  for (const auto& x : u.umbilics) {
    const double uu = 0.5 * (x.box.u0.to_double() + x.box.u1.to_double());
    const double vv = 0.5 * (x.box.v0.to_double() + x.box.v1.to_double());
    exact.push_back({uu, vv, f.value(uu, vv)});
  }
  TriMesh mesh = height_field_grid(f, 0, 1, 0, 1, 245, 245);
  const double edge = add_noise(mesh, f, 0.02, 9);
  const Pipeline r = run(mesh);
  EXPECT_EQ(r.report.umbilics.size(), 8u);
  // Three 3-ridge umbilics of index -1/2 (Fig. 7.4), the rest 1-ridge.
  std::vector<double> index;
  for (const auto& p : exact) {
    double best = 1e300, idx = 0;
    for (const Umbilic& m : r.report.umbilics) {
      const double d = std::hypot(m.position[0] - p[0], m.position[1] - p[1], m.position[2] - p[2]);
      if (d < best) best = d, idx = m.index;
    }
    index.push_back(idx);
  }
  expect_matched(r.report, exact, index, 4 * edge, "bezier 2 %");
  EXPECT_EQ(index_sum(r.report), -2);
  EXPECT_FALSE(r.report.closed);
  EXPECT_LE(r.report.lines.size(), 40u);
}

TEST(NoisyUmbilics, IrregularMeshesOffTheSurfaceAndNoisy) {
  // Delaunay refinement with CGAL's default error bound: vertices off the
  // surface by a few % of an edge, irregular triangles; then 1 % noise on top.
  const Ellipsoid e;
  for (const double sigma : {0.0, 0.01}) {
    TriMesh mesh = irregular_ellipsoid_mesh(e, 12000, 3);
    const double edge = add_noise(mesh, e, sigma, 21);
    const Pipeline r = run(mesh);
    const std::string what = "irregular ellipsoid, noise " + std::to_string(sigma);
    EXPECT_FALSE(r.scale.negligible) << what;
    EXPECT_EQ(r.report.umbilics.size(), 4u) << what;
    expect_matched(r.report, e.umbilics(), std::vector<double>(4, 0.5), 3 * edge, what);
  }
  const EllipsoidBlend blend;
  TriMesh mesh = irregular_blend_mesh(blend, 12000, 3);
  const double edge = add_noise(mesh, blend, 0.01, 22);
  std::vector<std::array<double, 3>> exact;
  std::vector<double> index;
  for (const ImplicitUmbilic& u : find_umbilics(blend, blend_mesh(blend, blend_criteria(12000))))
    exact.push_back(u.position), index.push_back(u.index);
  ASSERT_EQ(exact.size(), 8u);
  const Pipeline r = run(mesh);
  EXPECT_EQ(r.report.umbilics.size(), 8u);
  // The field is known at the fit's scale: positions to half the fit radius.
  expect_matched(r.report, exact, index, std::max(4 * edge, 0.5 * r.scale.radius), "irregular blend, noise 1 %");
}

TEST(NoisyUmbilics, ExactDataKeepTheThesisPipeline) {
  // No noise: the automatic scale keeps the default rule and the thesis's
  // patches, so the results are the same as without it.
  const TriMesh mesh = ellipsoid_mesh(Ellipsoid{}, 24);
  const Pipeline r = run(mesh);
  EXPECT_TRUE(r.scale.negligible);
  EXPECT_NE(r.used.neighborhood.kind, NeighborhoodRule::Kind::radius);
  const std::vector<MongeForm> monge = estimate_mesh(mesh, EstimateOptions{});
  const RidgeReport plain = extract_ridges(view(mesh), monge, RidgeOptions{});
  ASSERT_EQ(r.report.umbilics.size(), plain.umbilics.size());
  for (std::size_t i = 0; i < plain.umbilics.size(); ++i) EXPECT_EQ(r.report.umbilics[i].triangle, plain.umbilics[i].triangle);
  EXPECT_EQ(r.report.lines.size(), plain.lines.size());
}

TEST(NoisyUmbilics, ThesisPatchesUnderNoiseAreFlagged) {
  // The thesis's patches at the default neighbourhood under 1 % noise: many
  // umbilics whose indices do not sum to 2, and the report says so.
  TriMesh mesh = ellipsoid_mesh(Ellipsoid{}, 32);
  add_noise(mesh, Ellipsoid{}, 0.01, 4);
  const std::vector<MongeForm> monge = estimate_mesh(mesh, EstimateOptions{});
  const RidgeReport r = extract_ridges(view(mesh), monge, RidgeOptions{});
  EXPECT_GT(r.umbilics.size(), 20u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("Euler characteristic 2"), std::string::npos) << r.warnings.back();
  // The regions method on the same Monge forms: the sum is 2 exactly.
  RidgeOptions o;
  o.umbilics = UmbilicMethod::regions;
  const RidgeReport g = extract_ridges(view(mesh), monge, o);
  EXPECT_EQ(index_sum(g), 2);
}

TEST(NoisyUmbilics, SphereIsUmbilicEverywhere) {
  const TriMesh mesh = ellipsoid_mesh(Ellipsoid(1, 1, 1), 10);  // 1002 vertices
  const std::vector<MongeForm> monge = estimate_mesh(mesh, EstimateOptions{});
  const RidgeReport r = extract_ridges(view(mesh), monge, RidgeOptions{});
  bool warned = false;
  for (const std::string& w : r.warnings) warned |= w.find("umbilic almost everywhere") != std::string::npos;
  EXPECT_TRUE(warned);
}
