// Meshes of implicit surfaces: CGAL's soup (blend_mesher.cpp), vertices moved
// onto the surface, faces oriented outward.
#include <jetridge/surfaces.hpp>

#include "surfaces/surface_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jetridge {

void orient_outward(TriMesh& mesh) {
  const std::size_t F = mesh.num_faces();
  // Every undirected edge with its (at most two) faces: sort the 3F half-edges by (min, max).
  struct HalfEdge {
    index_t lo, hi;
    std::uint32_t face;
  };
  std::vector<HalfEdge> half(3 * F);
  for (std::size_t f = 0; f < F; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = mesh.triangles[3 * f + k], b = mesh.triangles[3 * f + (k + 1) % 3];
      if (a == b) throw std::runtime_error("orient_outward: face " + std::to_string(f) + " is degenerate");
      half[3 * f + k] = {std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f)};
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  });
  // neighbour[3 f + k]: the face across edge k (from corner k to k + 1) of face f.
  std::vector<std::uint32_t> neighbour(3 * F);
  const auto edge_slot = [&](std::uint32_t f, index_t lo, index_t hi) {
    for (int k = 0; k < 3; ++k) {
      const index_t a = mesh.triangles[3 * f + k], b = mesh.triangles[3 * f + (k + 1) % 3];
      if (std::min(a, b) == lo && std::max(a, b) == hi) return 3 * static_cast<std::size_t>(f) + k;
    }
    throw std::logic_error("orient_outward: edge not found");
  };
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    if (j - i != 2)
      throw std::runtime_error("orient_outward: edge (" + std::to_string(half[i].lo) + ", " +
                               std::to_string(half[i].hi) + ") has " + std::to_string(j - i) +
                               " faces: not a closed manifold");
    neighbour[edge_slot(half[i].face, half[i].lo, half[i].hi)] = half[i + 1].face;
    neighbour[edge_slot(half[i + 1].face, half[i].lo, half[i].hi)] = half[i].face;
    i = j;
  }
  // Breadth-first over each component: a neighbour must run the shared edge the other way.
  std::vector<int> component(F, -1);
  std::vector<std::uint32_t> queue;
  int components = 0;
  for (std::size_t seed = 0; seed < F; ++seed) {
    if (component[seed] >= 0) continue;
    const std::size_t first = queue.size();
    queue.push_back(static_cast<std::uint32_t>(seed));
    component[seed] = components;
    for (std::size_t q = first; q < queue.size(); ++q) {
      const std::uint32_t f = queue[q];
      for (int k = 0; k < 3; ++k) {
        const index_t a = mesh.triangles[3 * f + k], b = mesh.triangles[3 * f + (k + 1) % 3];
        const std::uint32_t g = neighbour[3 * static_cast<std::size_t>(f) + k];
        index_t* t = &mesh.triangles[3 * static_cast<std::size_t>(g)];
        bool same_way = false;  // g also runs a -> b
        for (int m = 0; m < 3; ++m)
          if (t[m] == a && t[(m + 1) % 3] == b) same_way = true;
        if (component[g] < 0) {
          if (same_way) {  // reverse g: corners 1, 2 swap, so do its edges 0 and 2
            std::swap(t[1], t[2]);
            std::swap(neighbour[3 * static_cast<std::size_t>(g)], neighbour[3 * static_cast<std::size_t>(g) + 2]);
          }
          component[g] = components;
          queue.push_back(g);
        } else if (same_way) {
          throw std::runtime_error("orient_outward: a component is not orientable");
        }
      }
    }
    // Signed volume of this component (about the origin; closed, so any point will do).
    double volume = 0;
    for (std::size_t q = first; q < queue.size(); ++q) {
      const index_t* t = &mesh.triangles[3 * static_cast<std::size_t>(queue[q])];
      const double* a = &mesh.positions[3 * static_cast<std::size_t>(t[0])];
      const double* b = &mesh.positions[3 * static_cast<std::size_t>(t[1])];
      const double* c = &mesh.positions[3 * static_cast<std::size_t>(t[2])];
      volume += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    if (volume < 0)
      for (std::size_t q = first; q < queue.size(); ++q) std::swap(mesh.triangles[3 * queue[q] + 1], mesh.triangles[3 * queue[q] + 2]);
    ++components;
  }
}

TriMesh mesh_implicit_surface(const ImplicitSurface& surface, const double center[3], double radius,
                              const SurfaceMesherCriteria& criteria) {
  TriMesh mesh = detail::surface_mesher_soup(surface, center, radius, criteria);
  // The mesher's points are within error_bound * radius of the surface; Newton
  // steps along the gradient put them on it to rounding (a move far below the
  // edge lengths, so the triangulation stays valid).
  const double tolerance = 1e-14 * radius;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (!surface.project(&mesh.positions[3 * v], tolerance))
      throw std::runtime_error("mesh_implicit_surface: a vertex could not be projected onto the surface");
  orient_outward(mesh);
  return mesh;
}

SurfaceMesherCriteria blend_criteria(std::size_t vertices) {
  // Measured on the blend with angle 30: radius 0.0045 gives 39708 vertices
  // (10000 asked: 9941, 3000: 2965); the count goes as radius^-2. The
  // distance bound (radius / 10) is never the active one there.
  SurfaceMesherCriteria c;
  const double scale = std::sqrt(40000.0 / static_cast<double>(std::max<std::size_t>(vertices, 100)));
  c.radius = 0.0045 * scale;
  c.distance = 0.00045 * scale;
  return c;
}

TriMesh blend_mesh(const EllipsoidBlend& blend, const SurfaceMesherCriteria& criteria) {
  double center[3], radius;
  blend.bounding_ball(center, radius);
  return mesh_implicit_surface(blend, center, radius, criteria);
}

}  // namespace jetridge
