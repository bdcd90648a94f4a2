// A floating-point reference for the polysurf tests, independent of the algebra: the
// principal curvatures of a surface from its 2-jet written by hand, their gradient and
// Hessian by central differences, and the principal vectors v1, w1, v2, w2 of eq. 6.4.
#pragma once

#include <array>
#include <cmath>
#include <functional>

namespace jetridge::testing {

struct Jet2 {
  std::array<double, 3> pu, pv, puu, puv, pvv;
};
using JetFn = std::function<Jet2(double u, double v)>;

struct Curvatures {
  double w11, w12, w21, w22;  // W = I^-1 II
  double k1, k2;
  double detI;
};

inline Curvatures curvatures(const JetFn& jet, double u, double v) {
  const Jet2 j = jet(u, v);
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const std::array<double, 3> n = {j.pu[1] * j.pv[2] - j.pu[2] * j.pv[1], j.pu[2] * j.pv[0] - j.pu[0] * j.pv[2],
                                   j.pu[0] * j.pv[1] - j.pu[1] * j.pv[0]};
  const double nn = std::sqrt(dot(n, n));
  const std::array<double, 3> nu = {n[0] / nn, n[1] / nn, n[2] / nn};
  const double e = dot(j.pu, j.pu), f = dot(j.pu, j.pv), g = dot(j.pv, j.pv);
  const double l = dot(nu, j.puu), m = dot(nu, j.puv), o = dot(nu, j.pvv);
  const double det = e * g - f * f;
  Curvatures c;
  c.detI = det;
  c.w11 = (g * l - f * m) / det;
  c.w12 = (g * m - f * o) / det;
  c.w21 = (e * m - f * l) / det;
  c.w22 = (e * o - f * m) / det;
  const double tr = c.w11 + c.w22, disc = (c.w11 - c.w22) * (c.w11 - c.w22) + 4 * c.w12 * c.w21;
  c.k1 = 0.5 * (tr + std::sqrt(std::max(disc, 0.0)));
  c.k2 = 0.5 * (tr - std::sqrt(std::max(disc, 0.0)));
  return c;
}

inline double k_of(const JetFn& jet, double u, double v, int which) {
  const Curvatures c = curvatures(jet, u, v);
  return which == 1 ? c.k1 : c.k2;
}

inline std::array<double, 2> gradient(const JetFn& jet, double u, double v, int which, double h = 1e-5) {
  return {(k_of(jet, u + h, v, which) - k_of(jet, u - h, v, which)) / (2 * h),
          (k_of(jet, u, v + h, which) - k_of(jet, u, v - h, which)) / (2 * h)};
}

// {k_uu, k_uv, k_vv}
inline std::array<double, 3> hessian(const JetFn& jet, double u, double v, int which, double h = 2e-4) {
  const double k0 = k_of(jet, u, v, which);
  const double kuu = (k_of(jet, u + h, v, which) - 2 * k0 + k_of(jet, u - h, v, which)) / (h * h);
  const double kvv = (k_of(jet, u, v + h, which) - 2 * k0 + k_of(jet, u, v - h, which)) / (h * h);
  const double kuv = (k_of(jet, u + h, v + h, which) - k_of(jet, u + h, v - h, which) -
                      k_of(jet, u - h, v + h, which) + k_of(jet, u - h, v - h, which)) /
                     (4 * h * h);
  return {kuu, kuv, kvv};
}

// Eq. 6.4 up to the positive factor 2 (det I)^(3/2): v1 = (-w12, w11 - k1), w1 = (k1 - w22, w21),
// v2 = (-w12, w11 - k2), w2 = (k2 - w22, w21).
inline std::array<double, 2> principal_vector(const Curvatures& c, int which, bool w) {
  const double k = which == 1 ? c.k1 : c.k2;
  return w ? std::array<double, 2>{k - c.w22, c.w21} : std::array<double, 2>{-c.w12, c.w11 - k};
}

// A polynomial height function h with its derivatives written by hand.
struct HeightJet {
  std::function<std::array<double, 5>(double, double)> d;  // hu, hv, huu, huv, hvv
  Jet2 operator()(double u, double v) const {
    const auto [hu, hv, huu, huv, hvv] = d(u, v);
    return {{1, 0, hu}, {0, 1, hv}, {0, 0, huu}, {0, 0, huv}, {0, 0, hvv}};
  }
};

}  // namespace jetridge::testing
