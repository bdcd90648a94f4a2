// Test helper: does a point lie on a triangle of the mesh?
#pragma once

#include <jetridge/mesh.hpp>

#include <cmath>

namespace jetridge::testing_detail {

// x lies on triangle f: barycentric coordinates in [-tol, 1 + tol], within tol of its plane.
inline bool on_triangle(const TriMesh& m, index_t f, const double* x, double tol) {
  const double* a = &m.positions[3 * m.triangles[3 * f]];
  const double* b = &m.positions[3 * m.triangles[3 * f + 1]];
  const double* c = &m.positions[3 * m.triangles[3 * f + 2]];
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k], w[k] = x[k] - a[k];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double wu = w[0] * u[0] + w[1] * u[1] + w[2] * u[2], wv = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
  const double det = uu * vv - uv * uv;
  const double s = (vv * wu - uv * wv) / det, t = (uu * wv - uv * wu) / det;
  double r[3];
  for (int k = 0; k < 3; ++k) r[k] = a[k] + s * u[k] + t * v[k] - x[k];
  return s >= -tol && t >= -tol && s + t <= 1 + tol && std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) < tol;
}

}  // namespace jetridge::testing_detail
