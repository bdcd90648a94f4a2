// Random area-uniform samples of the test surfaces (point clouds without a
// mesh), by rejection from a seeded 64-bit Mersenne twister; the doubles are
// drawn from its bits directly so the clouds are the same on every platform.
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace jetridge {

namespace {

double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A uniform point of the unit sphere: a uniform point of the unit ball, normalized.
void sphere_point(std::mt19937_64& rng, double u[3]) {
  for (;;) {
    double r2 = 0;
    for (int k = 0; k < 3; ++k) u[k] = 2 * unit_uniform(rng) - 1, r2 += u[k] * u[k];
    if (r2 > 1e-6 && r2 <= 1) {
      const double r = std::sqrt(r2);
      for (int k = 0; k < 3; ++k) u[k] /= r;
      return;
    }
  }
}

void push_point(PointCloud& cloud, const double p[3], const double* n) {
  cloud.positions.insert(cloud.positions.end(), {p[0], p[1], p[2]});
  if (n) cloud.normals.insert(cloud.normals.end(), {n[0], n[1], n[2]});
}

void reserve(PointCloud& cloud, std::size_t points, bool normals) {
  cloud.positions.reserve(3 * points);
  if (normals) cloud.normals.reserve(3 * points);
}

}  // namespace

PointCloud sample_ellipsoid(const Ellipsoid& e, std::size_t points, std::uint64_t seed, bool normals) {
  std::mt19937_64 rng(seed);
  PointCloud cloud;
  reserve(cloud, points, normals);
  // Area element of u -> (a u, b v, c w) relative to the sphere's: a b c |(u/a, v/b, w/c)|, at most a b c / min axis.
  const double smallest = std::min({e.a, e.b, e.c});
  while (cloud.num_points() < points) {
    double u[3];
    sphere_point(rng, u);
    const double g[3] = {u[0] / e.a, u[1] / e.b, u[2] / e.c};
    const double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (unit_uniform(rng) > smallest * len) continue;
    const double p[3] = {e.a * u[0], e.b * u[1], e.c * u[2]};
    const double nn[3] = {g[0] / len, g[1] / len, g[2] / len};  // grad F at p is 2 g
    push_point(cloud, p, normals ? nn : nullptr);
  }
  return cloud;
}

PointCloud sample_height_field(const HeightField& f, double u0, double u1, double v0, double v1, std::size_t points,
                               std::uint64_t seed, bool normals) {
  if (!(u1 > u0 && v1 > v0)) throw std::invalid_argument("sample_height_field: empty domain");
  auto area_element = [&](double u, double v) {
    double d[6];
    f.derivatives(u, v, d);
    return std::sqrt(1 + d[1] * d[1] + d[2] * d[2]);
  };
  // A bound of the area element: its maximum on a fine grid, with a margin.
  double most = 0;
  for (int i = 0; i <= 256; ++i)
    for (int j = 0; j <= 256; ++j) most = std::max(most, area_element(u0 + (u1 - u0) * i / 256, v0 + (v1 - v0) * j / 256));
  most *= 1.05;
  std::mt19937_64 rng(seed);
  PointCloud cloud;
  reserve(cloud, points, normals);
  while (cloud.num_points() < points) {
    const double u = u0 + (u1 - u0) * unit_uniform(rng), v = v0 + (v1 - v0) * unit_uniform(rng);
    if (unit_uniform(rng) * most > area_element(u, v)) continue;
    const double p[3] = {u, v, f.value(u, v)};
    if (normals) {
      const ExactQuantities q = exact_quantities(f, u, v);
      push_point(cloud, p, q.n);
    } else {
      push_point(cloud, p, nullptr);
    }
  }
  return cloud;
}

PointCloud sample_implicit(const ImplicitSurface& surface, const TriMesh& mesh, std::size_t points, std::uint64_t seed,
                           bool normals) {
  const std::size_t nf = mesh.num_faces();
  if (nf == 0) throw std::invalid_argument("sample_implicit: the mesh has no faces");
  std::vector<double> cumulative(nf);
  double total = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const double* a = &mesh.positions[3 * mesh.triangles[3 * f]];
    const double* b = &mesh.positions[3 * mesh.triangles[3 * f + 1]];
    const double* c = &mesh.positions[3 * mesh.triangles[3 * f + 2]];
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], w[k] = c[k] - a[k];
    const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    total += std::sqrt(x * x + y * y + z * z) / 2;
    cumulative[f] = total;
  }
  std::mt19937_64 rng(seed);
  PointCloud cloud;
  reserve(cloud, points, normals);
  while (cloud.num_points() < points) {
    const std::size_t f = std::min<std::size_t>(
        nf - 1, static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), unit_uniform(rng) * total) -
                                         cumulative.begin()));
    // Uniform in the triangle: (1 - sqrt(r1), sqrt(r1) (1 - r2), sqrt(r1) r2).
    const double r1 = std::sqrt(unit_uniform(rng)), r2 = unit_uniform(rng);
    const double w[3] = {1 - r1, r1 * (1 - r2), r1 * r2};
    double p[3] = {0, 0, 0};
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[k] += w[j] * mesh.positions[3 * mesh.triangles[3 * f + j] + k];
    if (!surface.project(p)) continue;
    const ImplicitDerivatives d = surface.derivatives(p);
    const double g = std::sqrt(d.grad[0] * d.grad[0] + d.grad[1] * d.grad[1] + d.grad[2] * d.grad[2]);
    const double n[3] = {d.grad[0] / g, d.grad[1] / g, d.grad[2] / g};
    push_point(cloud, p, normals ? n : nullptr);
  }
  return cloud;
}

}  // namespace jetridge
