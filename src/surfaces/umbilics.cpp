// Umbilics of implicit surfaces, to rounding: Newton's method on the
// traceless part of the shape operator, started from a mesh of the surface.
#include <jetridge/surfaces.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace jetridge {
namespace {

struct Frame {
  Eigen::Vector3d t1, t2;  // a fixed tangent frame at the start point
};

// W = ((S11 - S22) / 2, S12), S the shape operator in the frame (e1, e2) of the
// tangent plane at p obtained by projecting t1: zero exactly at umbilics, and
// the principal directions make the angle arg(W) / 2 with e1.
Eigen::Vector2d traceless(const ImplicitSurface& s, const Eigen::Vector3d& p, const Frame& f, double* k = nullptr) {
  const ImplicitDerivatives d = s.derivatives(p.data());
  const Eigen::Vector3d g(d.grad[0], d.grad[1], d.grad[2]);
  const double gn = g.norm();
  const Eigen::Vector3d n = g / gn;
  const Eigen::Vector3d e1 = (f.t1 - f.t1.dot(n) * n).normalized(), e2 = n.cross(e1);
  Eigen::Matrix3d H;
  H << d.hess[0], d.hess[1], d.hess[2], d.hess[1], d.hess[3], d.hess[4], d.hess[2], d.hess[4], d.hess[5];
  const double s11 = -e1.dot(H * e1) / gn, s22 = -e2.dot(H * e2) / gn, s12 = -e1.dot(H * e2) / gn;
  if (k) *k = (s11 + s22) / 2;
  return {(s11 - s22) / 2, s12};
}

// The point of the surface at tangent coordinates (u, v) from p0.
bool lift(const ImplicitSurface& s, const Eigen::Vector3d& p0, const Frame& f, double u, double v, Eigen::Vector3d& out) {
  out = p0 + u * f.t1 + v * f.t2;
  return s.project(out.data(), 1e-15);
}

}  // namespace

std::vector<ImplicitUmbilic> find_umbilics(const ImplicitSurface& surface, const TriMesh& mesh) {
  const std::size_t V = mesh.num_vertices();
  const Csr adjacency = vertex_adjacency(mesh.triangles, V);
  std::vector<double> gap(V);  // k1 - k2 at each vertex
  for (std::size_t v = 0; v < V; ++v) {
    const ExactQuantities q = surface.exact_quantities(&mesh.positions[3 * v]);
    gap[v] = q.k1 - q.k2;
  }
  double edge = 0;
  for (std::size_t v = 0; v < V; ++v)
    for (const index_t w : adjacency.row(static_cast<index_t>(v)))
      edge += (Eigen::Map<const Eigen::Vector3d>(&mesh.positions[3 * v]) -
               Eigen::Map<const Eigen::Vector3d>(&mesh.positions[3 * static_cast<std::size_t>(w)]))
                  .norm();
  edge /= static_cast<double>(adjacency.indices.size());

  std::vector<ImplicitUmbilic> found;
  for (std::size_t v = 0; v < V; ++v) {
    // Seeds: local minima of k1 - k2 over the 1-ring (ties broken by index).
    bool minimum = true;
    for (const index_t w : adjacency.row(static_cast<index_t>(v)))
      if (gap[w] < gap[v] || (gap[w] == gap[v] && static_cast<std::size_t>(w) < v)) minimum = false;
    if (!minimum) continue;
    Eigen::Vector3d p(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]);
    if (!surface.project(p.data(), 1e-15)) continue;
    const ExactQuantities q0 = surface.exact_quantities(p.data());
    const Eigen::Vector3d n0(q0.n[0], q0.n[1], q0.n[2]);
    Frame f;
    f.t1 = Eigen::Vector3d(q0.d1[0], q0.d1[1], q0.d1[2]);
    f.t2 = n0.cross(f.t1);
    const double scale = std::max(std::abs(q0.k1), std::abs(q0.k2));
    // Newton on (u, v) -> W(lift(u, v)), Jacobian by central differences.
    double u = 0, w = 0;
    Eigen::Vector3d x = p;
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    bool converged = false;
    const double h = 1e-5 * edge;
    for (int it = 0; it < 40 && !converged; ++it) {
      if (!lift(surface, p, f, u, w, x)) break;
      const Eigen::Vector2d W = traceless(surface, x, f);
      for (int c = 0; c < 2; ++c) {
        Eigen::Vector3d xp, xm;
        if (!lift(surface, p, f, u + (c == 0 ? h : 0), w + (c == 1 ? h : 0), xp) ||
            !lift(surface, p, f, u - (c == 0 ? h : 0), w - (c == 1 ? h : 0), xm))
          break;
        J.col(c) = (traceless(surface, xp, f) - traceless(surface, xm, f)) / (2 * h);
      }
      if (W.norm() <= 1e-11 * scale) {
        converged = true;
        break;
      }
      const Eigen::Vector2d step = J.fullPivLu().solve(-W);
      if (!step.allFinite()) break;
      u += step(0);
      w += step(1);
      if (std::hypot(u, w) > 5 * edge) break;  // wandered off: not this seed's umbilic
    }
    if (!converged) continue;
    ImplicitUmbilic um;
    for (int k = 0; k < 3; ++k) um.position[k] = x(k);
    traceless(surface, x, f, &um.k);
    // The principal directions turn by half the turning of W around the point.
    const double det = J.determinant();
    if (det == 0) continue;
    um.index = det > 0 ? 0.5 : -0.5;
    const bool duplicate = std::any_of(found.begin(), found.end(), [&](const ImplicitUmbilic& o) {
      return std::hypot(o.position[0] - um.position[0], o.position[1] - um.position[1], o.position[2] - um.position[2]) <
             0.5 * edge;
    });
    if (!duplicate) found.push_back(um);
  }
  std::sort(found.begin(), found.end(), [](const ImplicitUmbilic& a, const ImplicitUmbilic& b) { return a.position < b.position; });
  return found;
}

}  // namespace jetridge
