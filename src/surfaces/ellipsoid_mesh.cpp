// The ellipsoid's mesh: a geodesic icosahedron mapped to the ellipsoid, then
// relaxed on the surface so its triangles are near-equilateral.
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace jetridge {
namespace {

struct Icosahedron {
  double vertices[12][3];
  int faces[20][3];
};

// The 12 vertices (0, +-1, +-g) and their cyclic permutations (g the golden
// ratio), unit length; the faces are the triples of mutually adjacent vertices
// (edge length 2 before scaling), counter-clockwise seen from outside.
Icosahedron icosahedron() {
  Icosahedron ico{};
  const double g = (1 + std::sqrt(5.0)) / 2, len = std::sqrt(1 + g * g);
  int v = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (const double s1 : {-1.0, 1.0})
      for (const double s2 : {-1.0, 1.0}) {
        double p[3];
        p[axis] = 0;
        p[(axis + 1) % 3] = s1;
        p[(axis + 2) % 3] = s2 * g;
        for (int k = 0; k < 3; ++k) ico.vertices[v][k] = p[k] / len;
        ++v;
      }
  const double edge2 = 4 / (len * len);
  const auto adjacent = [&](int i, int j) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (ico.vertices[i][k] - ico.vertices[j][k]) * (ico.vertices[i][k] - ico.vertices[j][k]);
    return std::abs(d2 - edge2) < 1e-9;
  };
  int f = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const double* a = ico.vertices[i];
        const double* b = ico.vertices[j];
        const double* c = ico.vertices[k];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const bool outward = n[0] * a[0] + n[1] * a[1] + n[2] * a[2] > 0;
        ico.faces[f][0] = i;
        ico.faces[f][1] = outward ? j : k;
        ico.faces[f][2] = outward ? k : j;
        ++f;
      }
  if (f != 20) throw std::logic_error("icosahedron: wrong face count");
  return ico;
}

// The geodesic sphere of frequency n: the lattice points of each face, pushed
// to the unit sphere. A lattice point shared by faces (on an edge or a corner)
// is identified by its canonical barycentric form: the icosahedron vertices
// with non-zero weights, sorted, and their weights.
TriMesh geodesic_sphere(int n) {
  const Icosahedron ico = icosahedron();
  TriMesh mesh;
  const std::size_t V = 10 * static_cast<std::size_t>(n) * n + 2;
  mesh.positions.reserve(3 * V);
  mesh.triangles.reserve(3 * 20 * static_cast<std::size_t>(n) * n);
  std::unordered_map<std::uint64_t, index_t> ids;
  ids.reserve(V);
  std::vector<index_t> local;  // face lattice (i, j) -> vertex, row-major over i + j <= n
  for (const auto& face : ico.faces) {
    local.assign(static_cast<std::size_t>(n + 1) * (n + 1), -1);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) {
        // Zero weights get vertex 15, sorted last: the form does not depend on the face.
        std::pair<int, int> terms[3] = {{face[0], n - i - j}, {face[1], i}, {face[2], j}};
        for (auto& t : terms)
          if (t.second == 0) t.first = 15;
        std::sort(terms, terms + 3);
        std::uint64_t key = 0;
        double p[3] = {0, 0, 0};
        for (const auto& [vertex, w] : terms) {
          key = key * 16 + static_cast<std::uint64_t>(vertex);
          if (w > 0)
            for (int k = 0; k < 3; ++k) p[k] += w * ico.vertices[vertex][k];
        }
        // Weights of the first two (sorted) terms fix the third.
        key = (key << 42) | (static_cast<std::uint64_t>(terms[0].second) << 21) | static_cast<std::uint64_t>(terms[1].second);
        auto [it, inserted] = ids.try_emplace(key, static_cast<index_t>(mesh.num_vertices()));
        if (inserted) {
          const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
          mesh.positions.insert(mesh.positions.end(), {p[0] / l, p[1] / l, p[2] / l});
        }
        local[static_cast<std::size_t>(j) * (n + 1) + i] = it->second;
      }
    const auto at = [&](int i, int j) { return local[static_cast<std::size_t>(j) * (n + 1) + i]; };
    // Lattice triangles keep the face's counter-clockwise order (i along AB, j along AC).
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        mesh.triangles.insert(mesh.triangles.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < n) mesh.triangles.insert(mesh.triangles.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  if (mesh.num_vertices() != V) throw std::logic_error("geodesic_sphere: wrong vertex count");
  return mesh;
}

}  // namespace

int ellipsoid_frequency(std::size_t vertices) {
  const double n = std::sqrt(std::max(0.0, (static_cast<double>(vertices) - 2) / 10));
  // The nearer of the two neighbouring frequencies, by vertex count.
  const int lo = std::max(1, static_cast<int>(std::floor(n)));
  const auto count = [](int f) { return 10.0 * f * f + 2; };
  const double target = static_cast<double>(vertices);
  return std::abs(count(lo + 1) - target) < std::abs(count(lo) - target) ? lo + 1 : lo;
}

TriMesh ellipsoid_mesh(const Ellipsoid& e, int frequency, int relax_steps) {
  if (frequency < 1 || frequency > 100000) throw std::invalid_argument("ellipsoid_mesh: frequency must be in [1, 100000]");
  TriMesh mesh = geodesic_sphere(frequency);
  const std::size_t V = mesh.num_vertices();
  for (std::size_t v = 0; v < V; ++v) {
    double* p = &mesh.positions[3 * v];
    p[0] *= e.a;
    p[1] *= e.b;
    p[2] *= e.c;
  }
  // Springs of one rest length L on every edge, the vertices sliding on the
  // surface: the uniform lattice is the equilibrium (equilateral triangles of
  // equal size), which the umbrella operator cannot reach (every affine image
  // of the lattice is in equilibrium for it). L is that of F equilateral
  // triangles of the mesh's area. Gradient steps with heavy-ball momentum
  // (the tangential velocity kept), each followed by a projection onto the
  // ellipsoid; Jacobi steps, so the result does not depend on the vertex
  // order. About 8 n steps converge (measured: the angles stop changing by 0.1
  // degree); the result keeps the mirror symmetries of the ellipsoid, which the
  // geodesic sphere has.
  const Csr adjacency = vertex_adjacency(mesh.triangles, V);
  double area = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const double* a = &mesh.positions[3 * static_cast<std::size_t>(mesh.triangles[3 * f])];
    const double* b = &mesh.positions[3 * static_cast<std::size_t>(mesh.triangles[3 * f + 1])];
    const double* c = &mesh.positions[3 * static_cast<std::size_t>(mesh.triangles[3 * f + 2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  const double rest = std::sqrt(4 * area / (std::sqrt(3.0) * static_cast<double>(mesh.num_faces())));
  std::vector<double> next(mesh.positions.size()), velocity(mesh.positions.size(), 0.0);
  constexpr double tau = 0.1, beta = 0.95;
  const int steps = relax_steps >= 0 ? relax_steps : std::max(100, 8 * frequency);
  // One thread: a step is ~3 ms at 40k vertices, too short for a parallel
  // region to pay on a loaded machine (measured: 2 threads slower than 1).
  for (int step = 0; step < steps; ++step) {
    for (std::size_t v = 0; v < V; ++v) {
      const double* p = &mesh.positions[3 * v];
      double force[3] = {0, 0, 0};
      for (const index_t w : adjacency.row(static_cast<index_t>(v))) {
        const double* q = &mesh.positions[3 * static_cast<std::size_t>(w)];
        const double edge[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
        const double len = std::sqrt(edge[0] * edge[0] + edge[1] * edge[1] + edge[2] * edge[2]);
        const double s = (len - rest) / len;
        for (int k = 0; k < 3; ++k) force[k] += s * edge[k];
      }
      const ImplicitDerivatives d = e.derivatives(p);
      const double g2 = d.grad[0] * d.grad[0] + d.grad[1] * d.grad[1] + d.grad[2] * d.grad[2];
      const double fn = (force[0] * d.grad[0] + force[1] * d.grad[1] + force[2] * d.grad[2]) / g2;
      double* q = &next[3 * v];
      double* vel = &velocity[3 * v];
      const double vn = (vel[0] * d.grad[0] + vel[1] * d.grad[1] + vel[2] * d.grad[2]) / g2;
      for (int k = 0; k < 3; ++k) {
        vel[k] = beta * (vel[k] - vn * d.grad[k]) + tau * (force[k] - fn * d.grad[k]);
        q[k] = p[k] + vel[k];
      }
      e.project(q);
    }
    mesh.positions.swap(next);
  }
  return mesh;
}

}  // namespace jetridge
