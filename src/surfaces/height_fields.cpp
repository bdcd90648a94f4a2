// The thesis's analytic height fields and the exact differential quantities of their graphs.
#include <jetridge/surfaces.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace jetridge {
namespace {

// Eq. 3.15–3.16: coefficient of u^i v^j is kBezier[i][j].
constexpr double kBezier[5][5] = {
    {0, 0, 0, 0, 0},
    {0, 16, -72, 112, -56},
    {0, -72, 324, -504, 252},
    {0, 80, -360, 592, -312},
    {0, -24, 108, -200, 116},
};

// d^a/du^a of u^i, as a coefficient times u^(i-a); zero when a > i.
double power_derivative(int i, int a, double u) {
  if (a > i) return 0;
  double c = 1;
  for (int k = 0; k < a; ++k) c *= i - k;
  return c * std::pow(u, i - a);
}

void bezier_derivatives(double u, double v, double d[6]) {
  static constexpr int orders[6][2] = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
  for (int k = 0; k < 6; ++k) {
    double s = 0;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        if (kBezier[i][j] != 0)
          s += kBezier[i][j] * power_derivative(i, orders[k][0], u) * power_derivative(j, orders[k][1], v);
    d[k] = s;
  }
}

}  // namespace

double HeightField::value(double u, double v) const {
  double d[6];
  derivatives(u, v, d);
  return d[0];
}

void HeightField::derivatives(double u, double v, double d[6]) const {
  switch (kind) {
    case Kind::exponential: {
      // f = 0.1 e^w, w = 2u + v - v^2: every derivative is a polynomial in w's derivatives times f.
      const double f = 0.1 * std::exp(2 * u + v - v * v);
      const double wv = 1 - 2 * v;
      d[0] = f;
      d[1] = 2 * f;
      d[2] = wv * f;
      d[3] = 4 * f;
      d[4] = 2 * wv * f;
      d[5] = (wv * wv - 2) * f;
      return;
    }
    case Kind::quadratic:
      d[0] = 4 * u * u + 2 * v * v;
      d[1] = 8 * u;
      d[2] = 4 * v;
      d[3] = 8;
      d[4] = 0;
      d[5] = 4;
      return;
    case Kind::bezier44:
      bezier_derivatives(u, v, d);
      return;
  }
  throw std::logic_error("HeightField: unknown kind");
}

HeightField HeightField::from_name(const std::string& name) {
  if (name == "exp" || name == "exponential") return {Kind::exponential};
  if (name == "poly" || name == "quadratic") return {Kind::quadratic};
  if (name == "bezier" || name == "bezier44") return {Kind::bezier44};
  throw std::invalid_argument("unknown height field '" + name + "' (expected exp, poly or bezier)");
}

ExactQuantities exact_quantities(const HeightField& f, double u, double v) {
  double d[6];
  f.derivatives(u, v, d);
  const double hu = d[1], hv = d[2];
  const double w = std::sqrt(1 + hu * hu + hv * hv);

  ExactQuantities q{};
  q.n[0] = -hu / w;
  q.n[1] = -hv / w;
  q.n[2] = 1 / w;

  // W = I^-1 II: its eigenpairs are those of the symmetric-definite pencil (II, I),
  // whose eigenvectors are I-orthogonal, i.e. orthogonal once mapped to 3-D.
  Eigen::Matrix2d I, II;
  I << 1 + hu * hu, hu * hv, hu * hv, 1 + hv * hv;
  II << d[3], d[4], d[4], d[5];
  II /= w;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(II, I);
  q.k2 = es.eigenvalues()(0);  // ascending
  q.k1 = es.eigenvalues()(1);

  const Eigen::Vector2d a = es.eigenvectors().col(1);
  Eigen::Vector3d d1(a(0), a(1), a(0) * hu + a(1) * hv);  // a_u X_u + a_v X_v
  d1.normalize();
  // Same sign rule as the estimator's Monge frame: largest component of d1 positive.
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d1(k)) > std::abs(d1(big))) big = k;
  if (d1(big) < 0) d1 = -d1;
  const Eigen::Vector3d n(q.n[0], q.n[1], q.n[2]);
  const Eigen::Vector3d d2 = n.cross(d1);  // (d1, d2, n) direct
  for (int k = 0; k < 3; ++k) {
    q.d1[k] = d1(k);
    q.d2[k] = d2(k);
  }
  return q;
}

}  // namespace jetridge
