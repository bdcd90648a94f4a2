// Randomly perturbed triangulated grids over a height field (thesis §4.7.1 setup).
#include <jetridge/surfaces.hpp>

#include <functional>
#include <random>
#include <stdexcept>

namespace jetridge {
namespace {

// [0, 1) from the top 53 bits: std::uniform_real_distribution is
// implementation-defined, this mapping is the same on every platform.
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

void height_field_grid_stream(const HeightField& f, double u0, double u1, double v0, double v1, int nu, int nv,
                              double perturbation, std::uint64_t seed,
                              const std::function<void(const double* xyz)>& vertex,
                              const std::function<void(const index_t* abc)>& face) {
  if (nu < 1 || nv < 1) throw std::invalid_argument("height_field_grid: nu and nv must be >= 1");
  const double hu = (u1 - u0) / nu, hv = (v1 - v0) / nv;
  std::mt19937_64 rng(seed);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      double x = u0 + i * hu, y = v0 + j * hv;
      if (perturbation != 0) {  // draw delta then delta' for every point, in row-major order
        x += perturbation * unit_uniform(rng) * hu;
        y += perturbation * unit_uniform(rng) * hv;
      }
      const double p[3] = {x, y, f.value(x, y)};
      vertex(p);
    }
  }
  // Cell (i, j) with corners a=(i,j), b=(i+1,j), c=(i+1,j+1), d=(i,j+1) split along a-c.
  const auto id = [nu](int i, int j) { return static_cast<index_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const index_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const index_t t[6] = {a, b, c, a, c, d};
      face(t);
      face(t + 3);
    }
  }
}

TriMesh height_field_grid(const HeightField& f, double u0, double u1, double v0, double v1, int nu, int nv,
                          double perturbation, std::uint64_t seed) {
  if (nu < 1 || nv < 1) throw std::invalid_argument("height_field_grid: nu and nv must be >= 1");
  TriMesh mesh;
  mesh.positions.reserve(3 * static_cast<std::size_t>(nu + 1) * (nv + 1));
  mesh.triangles.reserve(6 * static_cast<std::size_t>(nu) * nv);
  height_field_grid_stream(
      f, u0, u1, v0, v1, nu, nv, perturbation, seed,
      [&](const double* p) { mesh.positions.insert(mesh.positions.end(), p, p + 3); },
      [&](const index_t* t) { mesh.triangles.insert(mesh.triangles.end(), t, t + 3); });
  return mesh;
}

}  // namespace jetridge
