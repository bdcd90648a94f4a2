// Implicit test surfaces (ellipsoid, torus, blend of two ellipsoids) and their
// exact differential quantities from the derivatives of F.
#include <jetridge/surfaces.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jetridge {
namespace {

double norm3(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Largest component of d positive (the estimator's rule, docs/conventions.md).
void fix_sign(Eigen::Vector3d& d) {
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d(k)) > std::abs(d(big))) big = k;
  if (d(big) < 0) d = -d;
}

}  // namespace

double ImplicitSurface::distance_estimate(const double p[3]) const {
  const ImplicitDerivatives d = derivatives(p);
  return std::abs(d.f) / norm3(d.grad);
}

bool ImplicitSurface::project(double p[3], double tolerance, int max_steps) const {
  for (int step = 0; step < max_steps; ++step) {
    const ImplicitDerivatives d = derivatives(p);
    const double g2 = d.grad[0] * d.grad[0] + d.grad[1] * d.grad[1] + d.grad[2] * d.grad[2];
    if (!(g2 > 0) || !std::isfinite(d.f)) return false;
    if (std::abs(d.f) <= tolerance * std::sqrt(g2)) return true;
    const double t = d.f / g2;
    for (int k = 0; k < 3; ++k) p[k] -= t * d.grad[k];
  }
  return distance_estimate(p) <= tolerance;
}

ExactQuantities ImplicitSurface::exact_quantities(const double p[3]) const {
  const ImplicitDerivatives d = derivatives(p);
  const Eigen::Vector3d g(d.grad[0], d.grad[1], d.grad[2]);
  const double gn = g.norm();
  if (!(gn > 0)) throw std::invalid_argument("exact_quantities: the gradient vanishes");
  const Eigen::Vector3d n = g / gn;
  Eigen::Matrix3d H;
  H << d.hess[0], d.hess[1], d.hess[2], d.hess[1], d.hess[3], d.hess[4], d.hess[2], d.hess[4], d.hess[5];
  // Along a curve of the surface with unit tangent v, F'' = 0 gives
  // X''.n = -v^T H v / |grad F|: the second fundamental form in the outward
  // normal's sign convention (sphere: -1/R).
  const Eigen::Vector3d helper = std::abs(n(0)) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = n.cross(helper).normalized(), t2 = n.cross(t1);
  Eigen::Matrix2d S;
  S(0, 0) = -t1.dot(H * t1) / gn;
  S(0, 1) = S(1, 0) = -t1.dot(H * t2) / gn;
  S(1, 1) = -t2.dot(H * t2) / gn;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  ExactQuantities q{};
  q.k2 = es.eigenvalues()(0);  // ascending
  q.k1 = es.eigenvalues()(1);
  Eigen::Vector3d d1 = (es.eigenvectors()(0, 1) * t1 + es.eigenvectors()(1, 1) * t2).normalized();
  fix_sign(d1);
  const Eigen::Vector3d d2 = n.cross(d1);
  for (int k = 0; k < 3; ++k) {
    q.n[k] = n(k);
    q.d1[k] = d1(k);
    q.d2[k] = d2(k);
  }
  return q;
}

// --- Ellipsoid --------------------------------------------------------------

Ellipsoid::Ellipsoid(double a_, double b_, double c_) : a(a_), b(b_), c(c_) {
  if (!(a > 0 && b > 0 && c > 0 && std::isfinite(a) && std::isfinite(b) && std::isfinite(c)))
    throw std::invalid_argument("Ellipsoid: the semi-axes must be positive and finite");
}

double Ellipsoid::value(const double p[3]) const {
  return p[0] * p[0] / (a * a) + p[1] * p[1] / (b * b) + p[2] * p[2] / (c * c) - 1;
}

ImplicitDerivatives Ellipsoid::derivatives(const double p[3]) const {
  ImplicitDerivatives d{};
  d.f = value(p);
  const double s[3] = {1 / (a * a), 1 / (b * b), 1 / (c * c)};
  for (int k = 0; k < 3; ++k) d.grad[k] = 2 * p[k] * s[k];
  d.hess[0] = 2 * s[0];
  d.hess[3] = 2 * s[1];
  d.hess[5] = 2 * s[2];
  return d;
}

std::vector<std::array<double, 3>> Ellipsoid::umbilics() const {
  const double axes[3] = {a, b, c};
  int order[3] = {0, 1, 2};  // longest, middle, shortest
  std::sort(order, order + 3, [&](int i, int j) { return axes[i] > axes[j]; });
  const double A = axes[order[0]], B = axes[order[1]], C = axes[order[2]];
  if (A == C) throw std::invalid_argument("Ellipsoid::umbilics: a sphere is umbilic everywhere");
  const double x = A * std::sqrt((A * A - B * B) / (A * A - C * C));
  const double z = C * std::sqrt((B * B - C * C) / (A * A - C * C));
  std::vector<std::array<double, 3>> out;
  for (const double sx : {1.0, -1.0})
    for (const double sz : {1.0, -1.0}) {
      std::array<double, 3> u{0, 0, 0};
      u[order[0]] = sx * x;
      u[order[2]] = sz * z;
      if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);  // spheroids: 2 poles
    }
  return out;
}

// --- Torus ------------------------------------------------------------------

Torus::Torus(double R_, double r_) : R(R_), r(r_) {
  if (!(r > 0 && R > r && std::isfinite(R))) throw std::invalid_argument("Torus: the radii must satisfy 0 < r < R");
}

ImplicitDerivatives Torus::derivatives(const double p[3]) const {
  // F = s^2 - 4 R^2 rho^2, s = |p|^2 + R^2 - r^2, rho^2 = x^2 + y^2.
  const double x = p[0], y = p[1], z = p[2];
  const double s = x * x + y * y + z * z + R * R - r * r;
  const double R2 = R * R;
  ImplicitDerivatives d{};
  d.f = s * s - 4 * R2 * (x * x + y * y);
  d.grad[0] = 4 * s * x - 8 * R2 * x;
  d.grad[1] = 4 * s * y - 8 * R2 * y;
  d.grad[2] = 4 * s * z;
  // d2F/dpi dpj = 8 pi pj + 4 s delta_ij - 8 R^2 delta_ij (i, j in x, y); no R^2 term for z.
  d.hess[0] = 8 * x * x + 4 * s - 8 * R2;
  d.hess[1] = 8 * x * y;
  d.hess[2] = 8 * x * z;
  d.hess[3] = 8 * y * y + 4 * s - 8 * R2;
  d.hess[4] = 8 * y * z;
  d.hess[5] = 8 * z * z + 4 * s;
  return d;
}

std::array<double, 3> Torus::point(double phi, double t) const {
  const double rho = R + r * std::cos(t);
  return {rho * std::cos(phi), rho * std::sin(phi), r * std::sin(t)};
}

ExactQuantities Torus::exact_quantities_at(double phi, double t) const {
  ExactQuantities q{};
  const double ct = std::cos(t), st = std::sin(t), cp = std::cos(phi), sp = std::sin(phi);
  q.n[0] = ct * cp;
  q.n[1] = ct * sp;
  q.n[2] = st;
  // Parallels (circles of radius R + r cos t) have normal curvature -cos t/(R + r cos t),
  // meridians (circles of radius r about the centre circle) -1/r, which is always smaller.
  q.k1 = -ct / (R + r * ct);
  q.k2 = -1 / r;
  Eigen::Vector3d d1(-sp, cp, 0);
  fix_sign(d1);
  const Eigen::Vector3d n(q.n[0], q.n[1], q.n[2]);
  const Eigen::Vector3d d2 = n.cross(d1);
  for (int k = 0; k < 3; ++k) {
    q.d1[k] = d1(k);
    q.d2[k] = d2(k);
  }
  return q;
}

// --- Blend of two ellipsoids (eq. 3.13-3.14) --------------------------------

EllipsoidBlend::EllipsoidBlend()
    : alpha(0.7), center{{0, 0, 0}, {0.25, 0.1, 0.1}}, axes{{0.15, 0.25, 0.35}, {0.1, 0.2, 0.3}} {}

double EllipsoidBlend::value(const double p[3]) const {
  double f = 1;
  for (int e = 0; e < 2; ++e) {
    double q = 0;
    for (int i = 0; i < 3; ++i) {
      const double u = (p[i] - center[e][i]) / axes[e][i];
      q += u * u;
    }
    f -= std::exp(-alpha * (q - 1));
  }
  return f;
}

ImplicitDerivatives EllipsoidBlend::derivatives(const double p[3]) const {
  // F = 1 - sum E_k, E_k = exp(-alpha (q_k - 1)):
  // grad F = sum alpha E_k grad q_k, Hess F = sum alpha E_k (Hess q_k - alpha grad q_k grad q_k^T).
  ImplicitDerivatives d{};
  d.f = 1;
  static constexpr int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int e = 0; e < 2; ++e) {
    double q = 0, gq[3], hq[3];
    for (int i = 0; i < 3; ++i) {
      const double s = 1 / (axes[e][i] * axes[e][i]);
      const double u = p[i] - center[e][i];
      q += u * u * s;
      gq[i] = 2 * u * s;
      hq[i] = 2 * s;
    }
    const double E = std::exp(-alpha * (q - 1));
    d.f -= E;
    for (int i = 0; i < 3; ++i) d.grad[i] += alpha * E * gq[i];
    for (int k = 0; k < 6; ++k) {
      const int i = pairs[k][0], j = pairs[k][1];
      d.hess[k] += alpha * E * ((i == j ? hq[i] : 0) - alpha * gq[i] * gq[j]);
    }
  }
  return d;
}

void EllipsoidBlend::bounding_ball(double c[3], double& radius) const {
  // The centre of the first ellipsoid is inside: there E_1 = exp(alpha) > 1.
  for (int i = 0; i < 3; ++i) c[i] = center[0][i];
  // Outside both scaled ellipsoids {q_k <= 1 + ln 2 / alpha} each E_k < 1/2, so F > 0.
  const double scale = std::sqrt(1 + std::numbers::ln2 / alpha);
  radius = 0;
  for (int e = 0; e < 2; ++e) {
    double offset = 0;
    for (int i = 0; i < 3; ++i) offset += (center[e][i] - c[i]) * (center[e][i] - c[i]);
    const double longest = *std::max_element(axes[e], axes[e] + 3);
    radius = std::max(radius, std::sqrt(offset) + scale * longest);
  }
  radius *= 1.05;
}

}  // namespace jetridge
