// Imperfect meshes of the test surfaces: irregular vertices (Delaunay
// refinement, CGAL's meshers in blend_mesher.cpp) and Gaussian noise along the
// normals, the data a scan gives.
#include <jetridge/surfaces.hpp>

#include "surfaces/surface_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace jetridge {
namespace {

// [0, 1) from the top 53 bits (as height_field_grid): the same on every platform.
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// One standard normal draw by Box-Muller from two uniforms (the cosine branch
// only: one draw per pair keeps the sequence simple to reproduce).
double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1 - unit_uniform(rng);  // (0, 1]: the logarithm is finite
  const double u2 = unit_uniform(rng);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// The count goes as radius^-2 (Delaunay balls of a uniform size) once the radius bound is the
// active criterion; coarser meshes are denser than that rule says (the angle and distance bounds
// refine curved parts). So: a coarse run (about 1/16 of the count) for a first guess, then runs at
// the corrected bound until the count is within 4 % (at most three).
TriMesh surface_mesher_near_count(const ImplicitSurface& surface, const double center[3], double radius,
                                  std::size_t vertices, std::uint64_t seed, double error_bound) {
  if (vertices < 100) throw std::invalid_argument("irregular mesh: at least 100 vertices");
  SurfaceMesherCriteria c;
  c.error_bound = error_bound;
  c.seed = seed;
  // A sphere of the ball's radius has area 4 pi radius^2, a surface inside it less; V r^2 / area
  // is about 1.1 (measured on the blend).
  const double target = static_cast<double>(vertices);
  c.radius = radius * std::sqrt(4 * std::numbers::pi * 1.1 / std::max(target / 16, 400.0));
  c.distance = c.radius / 10;
  double count = static_cast<double>(detail::surface_mesher_soup(surface, center, radius, c).num_vertices());
  TriMesh mesh;
  for (int run = 0; run < 3; ++run) {
    c.radius *= std::sqrt(count / target);
    c.distance = c.radius / 10;
    mesh = detail::surface_mesher_soup(surface, center, radius, c);
    count = static_cast<double>(mesh.num_vertices());
    if (std::abs(count / target - 1) < 0.04) break;
  }
  return mesh;
}

}  // namespace

std::vector<double> exact_normals(const HeightField& f, const MeshView& mesh) {
  const std::size_t V = mesh.num_vertices();
  std::vector<double> n(3 * V);
  for (std::size_t v = 0; v < V; ++v) {
    const ExactQuantities q = exact_quantities(f, mesh.positions[3 * v], mesh.positions[3 * v + 1]);
    std::copy(q.n, q.n + 3, &n[3 * v]);
  }
  return n;
}

std::vector<double> exact_normals(const ImplicitSurface& surface, const MeshView& mesh) {
  const std::size_t V = mesh.num_vertices();
  std::vector<double> n(3 * V);
  for (std::size_t v = 0; v < V; ++v) {
    double p[3] = {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    if (!surface.project(p))
      throw std::runtime_error("exact_normals: vertex " + std::to_string(v) + " could not be projected onto the surface");
    const ImplicitDerivatives d = surface.derivatives(p);
    const double g = std::sqrt(d.grad[0] * d.grad[0] + d.grad[1] * d.grad[1] + d.grad[2] * d.grad[2]);
    for (int k = 0; k < 3; ++k) n[3 * v + k] = d.grad[k] / g;
  }
  return n;
}

std::vector<double> perturb_along_normals(TriMesh& mesh, std::span<const double> normals, double sigma_relative,
                                          std::uint64_t seed) {
  const std::size_t V = mesh.num_vertices();
  if (!(sigma_relative >= 0) || !std::isfinite(sigma_relative))
    throw std::invalid_argument("perturb_along_normals: sigma must be a finite number >= 0");
  if (normals.size() != 3 * V)
    throw std::invalid_argument("perturb_along_normals: " + std::to_string(normals.size()) + " normal components for " +
                                std::to_string(V) + " vertices");
  std::vector<double> offsets(V, 0.0);
  if (sigma_relative == 0) return offsets;
  const double sigma = sigma_relative * mean_edge_length(view(mesh));
  std::mt19937_64 rng(seed);
  for (std::size_t v = 0; v < V; ++v) {
    const double s = sigma * standard_normal(rng);
    offsets[v] = s;
    for (int k = 0; k < 3; ++k) mesh.positions[3 * v + k] += s * normals[3 * v + k];
  }
  return offsets;
}

TriMesh irregular_implicit_mesh(const ImplicitSurface& surface, const double center[3], double radius,
                                std::size_t vertices, std::uint64_t seed, double error_bound) {
  TriMesh mesh = surface_mesher_near_count(surface, center, radius, vertices, seed, error_bound);
  orient_outward(mesh);
  return mesh;
}

TriMesh irregular_ellipsoid_mesh(const Ellipsoid& e, std::size_t vertices, std::uint64_t seed) {
  const double center[3] = {0, 0, 0};
  return irregular_implicit_mesh(e, center, 1.05 * std::max({e.a, e.b, e.c}), vertices, seed);
}

TriMesh irregular_blend_mesh(const EllipsoidBlend& blend, std::size_t vertices, std::uint64_t seed) {
  double center[3], radius;
  blend.bounding_ball(center, radius);
  return irregular_implicit_mesh(blend, center, radius, vertices, seed);
}

TriMesh irregular_height_field_mesh(const HeightField& f, double u0, double u1, double v0, double v1,
                                    std::size_t vertices) {
  if (vertices < 16) throw std::invalid_argument("irregular_height_field_mesh: at least 16 vertices");
  if (!(u1 > u0 && v1 > v0)) throw std::invalid_argument("irregular_height_field_mesh: empty domain");
  // Edge bound for the count: a coarse run measures the density, which goes as bound^-2.
  const double area = (u1 - u0) * (v1 - v0);
  double bound = std::sqrt(area / std::max<double>(vertices / 16.0, 100.0));
  double count = static_cast<double>(detail::delaunay_rectangle(u0, u1, v0, v1, bound).num_vertices());
  TriMesh mesh;
  for (int run = 0; run < 3; ++run) {  // as surface_mesher_near_count
    bound *= std::sqrt(count / static_cast<double>(vertices));
    mesh = detail::delaunay_rectangle(u0, u1, v0, v1, bound);
    count = static_cast<double>(mesh.num_vertices());
    if (std::abs(count / static_cast<double>(vertices) - 1) < 0.04) break;
  }
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    mesh.positions[3 * v + 2] = f.value(mesh.positions[3 * v], mesh.positions[3 * v + 1]);
  return mesh;
}

}  // namespace jetridge
