// Third-order classification of umbilics from the Monge cubic (§3.3.1,
// §3.4.4): 1- or 3-ridge by the discriminant of the cubic (Thm. 6), lemon /
// monstar / star by the index and the discriminant U of the Jacobian cubic
// (eq. 3.8, Thm. 3), symmetric 3-ridge umbilics by the sign of T.
//
// The four invariants D, U, S, T are invariant under rotations of the tangent
// frame and under (d1, d2) -> (-d1, -d2) (they are of even degree in b), so
// they read on the cubic in any orthonormal tangent frame.
#include "ridges/umbilic_detail.hpp"

#include <cmath>
#include <limits>

namespace jetridge::detail {
namespace {
inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

double cubic_discriminant(const Cubic& b) {
  const double t = b[0] * b[3] - b[1] * b[2];
  return 4 * (b[1] * b[1] - b[0] * b[2]) * (b[2] * b[2] - b[1] * b[3]) - t * t;
}

Cubic jacobian_cubic(const Cubic& b) {
  return {b[1], (2 * b[2] - b[0]) / 3, -(2 * b[1] - b[3]) / 3, -b[2]};
}

double cubic_S(const Cubic& b) { return (b[0] - b[2]) * b[2] - b[1] * (b[1] - b[3]); }

double cubic_T(const Cubic& b) { return b[0] * b[0] + b[3] * b[3] + 3 * (b[0] * b[2] + b[1] * b[3]); }

Cubic substitute(const Cubic& b, double a, double bb, double c, double d) {
  // x = a X + bb Y, y = c X + d Y; coefficients of X^3, X^2 Y, X Y^2, Y^3.
  const double x3[4] = {a * a * a, 3 * a * a * bb, 3 * a * bb * bb, bb * bb * bb};
  const double x2y[4] = {a * a * c, a * a * d + 2 * a * bb * c, 2 * a * bb * d + bb * bb * c, bb * bb * d};
  const double xy2[4] = {a * c * c, 2 * a * c * d + bb * c * c, a * d * d + 2 * bb * c * d, bb * d * d};
  const double y3[4] = {c * c * c, 3 * c * c * d, 3 * c * d * d, d * d * d};
  double m[4];
  for (int i = 0; i < 4; ++i) m[i] = b[0] * x3[i] + 3 * b[1] * x2y[i] + 3 * b[2] * xy2[i] + b[3] * y3[i];
  return {m[0], m[1] / 3, m[2] / 3, m[3]};
}

void face_frame(const MeshView& mesh, std::span<const MongeForm> monge, index_t f, double n[3], double e1[3],
                double e2[3]) {
  const index_t* v = &mesh.triangles[3 * static_cast<std::size_t>(f)];
  for (int k = 0; k < 3; ++k) n[k] = monge[v[0]].n[k] + monge[v[1]].n[k] + monge[v[2]].n[k];
  double l = std::sqrt(dot3(n, n));
  if (!(l > 0)) {  // no usable normal: the geometric one
    const double* p = mesh.positions.data();
    const double* a = p + 3 * v[0];
    const double* b = p + 3 * v[1];
    const double* c = p + 3 * v[2];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    l = std::sqrt(dot3(n, n));
  }
  for (int k = 0; k < 3; ++k) n[k] /= l;
  // e1: d1 of the first vertex projected on the plane, or any tangent vector.
  const double* d = monge[v[0]].d1;
  double s = dot3(d, n);
  for (int k = 0; k < 3; ++k) e1[k] = d[k] - s * n[k];
  l = std::sqrt(dot3(e1, e1));
  if (!(l > 1e-6)) {
    const double ax[3] = {std::abs(n[0]) < 0.6 ? 1.0 : 0.0, std::abs(n[0]) < 0.6 ? 0.0 : 1.0, 0.0};
    s = dot3(ax, n);
    for (int k = 0; k < 3; ++k) e1[k] = ax[k] - s * n[k];
    l = std::sqrt(dot3(e1, e1));
  }
  for (int k = 0; k < 3; ++k) e1[k] /= l;
  e2[0] = n[1] * e1[2] - n[2] * e1[1];
  e2[1] = n[2] * e1[0] - n[0] * e1[2];
  e2[2] = n[0] * e1[1] - n[1] * e1[0];
}

Cubic mean_cubic(const MeshView& mesh, std::span<const MongeForm> monge, index_t f, const double e1[3],
                 const double e2[3]) {
  Cubic sum{0, 0, 0, 0};
  const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const index_t* v = &mesh.triangles[3 * static_cast<std::size_t>(f)];
  for (int j = 0; j < 3; ++j) {
    const MongeForm& m = monge[v[j]];
    // Coordinates in the vertex's Monge frame of the tangent vector X e1 + Y e2;
    // heights along a normal opposite to the face's count negatively.
    const Cubic c = substitute({m.b[0], m.b[1], m.b[2], m.b[3]}, dot3(e1, m.d1), dot3(e2, m.d1), dot3(e1, m.d2),
                               dot3(e2, m.d2));
    const double sign = dot3(m.n, n) < 0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) sum[i] += sign * c[i] / 3;
  }
  return sum;
}

UmbilicClass classify_umbilic(const Cubic& b, double index) {
  UmbilicClass c;
  c.D = cubic_discriminant(b);
  c.U = cubic_discriminant(jacobian_cubic(b));
  c.S = cubic_S(b);
  c.T = cubic_T(b);
  c.ridges = c.D > 0 ? 3 : 1;
  c.symmetric = c.ridges == 3 && c.T < 0;
  // The index (second order, §5.4.2) decides star against lemon/monstar; U
  // (third order) splits index +1/2 into lemon (one limiting direction) and
  // monstar (three). Without third order: lemon.
  if (index < 0)
    c.kind = UmbilicKind::star;
  else
    c.kind = c.U > 0 ? UmbilicKind::monstar : UmbilicKind::lemon;
  return c;
}

}  // namespace jetridge::detail
