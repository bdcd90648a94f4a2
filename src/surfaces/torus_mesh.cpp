// The torus on a regular grid of its parameters, every other ring shifted by
// half a step.
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jetridge {

TriMesh torus_mesh(const Torus& torus, int around, int tube) {
  if (around < 3 || tube < 4 || tube % 2 != 0)
    throw std::invalid_argument("torus_mesh: needs around >= 3 and an even tube >= 4");
  if (static_cast<double>(around) * tube > 2e9) throw std::invalid_argument("torus_mesh: too many vertices");
  constexpr double two_pi = 2 * std::numbers::pi;
  TriMesh mesh;
  const std::size_t V = static_cast<std::size_t>(around) * tube;
  mesh.positions.reserve(3 * V);
  // Ring j (t = 2 pi j / tube), point i at phi = 2 pi (i + (j odd ? 1/2 : 0)) / around.
  for (int j = 0; j < tube; ++j) {
    const double t = two_pi * j / tube, shift = (j % 2) * 0.5;
    for (int i = 0; i < around; ++i) {
      const auto p = torus.point(two_pi * (i + shift) / around, t);
      mesh.positions.insert(mesh.positions.end(), p.begin(), p.end());
    }
  }
  // Counter-clockwise in the (phi, t) plane is outward: X_phi x X_t is along +n.
  mesh.triangles.reserve(6 * V);
  const auto id = [&](int j, int i) {
    return static_cast<index_t>(((j + tube) % tube) * around + ((i % around) + around) % around);
  };
  for (int j = 0; j < tube; ++j) {
    const int u = j + 1;
    for (int i = 0; i < around; ++i) {
      if (j % 2 == 0) {  // the upper ring is shifted by +1/2: upper point i sits between lower i and i + 1
        mesh.triangles.insert(mesh.triangles.end(), {id(j, i), id(j, i + 1), id(u, i)});
        mesh.triangles.insert(mesh.triangles.end(), {id(j, i + 1), id(u, i + 1), id(u, i)});
      } else {  // the upper ring is shifted by -1/2: upper point i + 1 sits between lower i and i + 1
        mesh.triangles.insert(mesh.triangles.end(), {id(j, i), id(j, i + 1), id(u, i + 1)});
        mesh.triangles.insert(mesh.triangles.end(), {id(j, i), id(u, i + 1), id(u, i)});
      }
    }
  }
  return mesh;
}

std::array<int, 2> torus_resolution(const Torus& torus, std::size_t vertices) {
  // around / tube = (sqrt(3) / 2) R / r makes the triangles at the top of the tube equilateral.
  const double ratio = std::sqrt(3.0) / 2 * torus.R / torus.r;
  const double n = static_cast<double>(std::max<std::size_t>(vertices, 12));
  int tube = 2 * static_cast<int>(std::lround(std::sqrt(n / ratio) / 2));
  tube = std::max(tube, 4);
  const int around = std::max(3, static_cast<int>(std::lround(n / tube)));
  return {around, tube};
}

}  // namespace jetridge
