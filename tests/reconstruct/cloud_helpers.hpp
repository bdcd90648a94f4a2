// Test helpers for point clouds: matching umbilics, distances from ridge points to reference curves.
#pragma once

#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace jetridge::testing_detail {

inline double dist3(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// For each exact point, the distance to the nearest found umbilic not yet taken, and its index (-1 if none left).
inline std::vector<std::pair<double, int>> match_umbilics(const std::vector<Umbilic>& found,
                                                          const std::vector<std::array<double, 3>>& exact) {
  std::vector<std::pair<double, int>> m;
  std::vector<bool> used(found.size(), false);
  for (const auto& p : exact) {
    double best = 1e300;
    int at = -1;
    for (std::size_t i = 0; i < found.size(); ++i)
      if (!used[i] && dist3(found[i].position.data(), p.data()) < best)
        best = dist3(found[i].position.data(), p.data()), at = static_cast<int>(i);
    if (at >= 0) used[at] = true;
    m.emplace_back(best, at);
  }
  return m;
}

// Points sampled every `step` along polylines, hashed in cubes of side `cell`:
// the distance from a point to the polylines, when below `cell`.
class CurveIndex {
 public:
  explicit CurveIndex(double cell) : cell_(cell) {}
  void add_polyline(const std::vector<double>& p, double step) {
    for (std::size_t i = 0; i + 1 < p.size() / 3; ++i) {
      const double* a = &p[3 * i];
      const double* b = &p[3 * i + 3];
      const int n = std::max(1, static_cast<int>(std::ceil(dist3(a, b) / step)));
      for (int s = 0; s <= n; ++s) {
        const double t = static_cast<double>(s) / n;
        add({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
      }
    }
  }
  void add(const std::array<double, 3>& q) { cells_[key(q.data(), 0, 0, 0)].push_back(q); }
  // Distance to the nearest sample, or +inf when farther than a cell.
  double distance(const double* q) const {
    double best = INFINITY;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const auto it = cells_.find(key(q, i, j, k));
          if (it == cells_.end()) continue;
          for (const auto& s : it->second) best = std::min(best, dist3(q, s.data()));
        }
    return best <= cell_ ? best : INFINITY;
  }

 private:
  std::int64_t key(const double* q, int di, int dj, int dk) const {
    const std::int64_t i = static_cast<std::int64_t>(std::floor(q[0] / cell_)) + di + (1 << 20);
    const std::int64_t j = static_cast<std::int64_t>(std::floor(q[1] / cell_)) + dj + (1 << 20);
    const std::int64_t k = static_cast<std::int64_t>(std::floor(q[2] / cell_)) + dk + (1 << 20);
    return (i << 42) | (j << 21) | k;
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::array<double, 3>>> cells_;
};

// Length of the segments of `lines` (of colour `color`, or any when color < 0) whose
// midpoints are within `tol` of the reference (near(midpoint) <= tol), and their total length.
template <class Near>
std::pair<double, double> length_near(const std::vector<RidgeLine>& lines, int color, double tol, Near near) {
  double inside = 0, total = 0;
  for (const RidgeLine& l : lines) {
    if (color >= 0 && static_cast<int>(l.color) != color) continue;
    for (std::size_t i = 0; i + 1 < l.num_points(); ++i) {
      const double* a = &l.points[3 * i];
      const double* b = &l.points[3 * i + 3];
      const double m[3] = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
      const double len = dist3(a, b);
      total += len;
      if (near(m) <= tol) inside += len;
    }
  }
  return {inside, total};
}

// The umbilics of a height field over [0,1]^2 to rounding, and their index: Newton's
// method on the traceless part (w0, w1) of the shape operator in a tangent frame,
// from a grid of seeds; the index is the sign of its Jacobian over 2.
struct ExactUmbilic {
  std::array<double, 3> position;
  double index;
};
inline void traceless(const HeightField& f, double u, double v, double w[2]) {
  const ExactQuantities q = exact_quantities(f, u, v);
  double e1[3] = {1 - q.n[0] * q.n[0], -q.n[0] * q.n[1], -q.n[0] * q.n[2]};
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= l;
  const double e2[3] = {q.n[1] * e1[2] - q.n[2] * e1[1], q.n[2] * e1[0] - q.n[0] * e1[2], q.n[0] * e1[1] - q.n[1] * e1[0]};
  const double c = q.d1[0] * e1[0] + q.d1[1] * e1[1] + q.d1[2] * e1[2];
  const double s = q.d1[0] * e2[0] + q.d1[1] * e2[1] + q.d1[2] * e2[2];
  const double g = (q.k1 - q.k2) / 2;
  w[0] = g * (c * c - s * s), w[1] = g * 2 * c * s;
}
inline std::vector<ExactUmbilic> height_field_umbilics(const HeightField& f) {
  std::vector<ExactUmbilic> found;
  for (int i = 0; i <= 30; ++i)
    for (int j = 0; j <= 30; ++j) {
      double u = -0.05 + 1.1 * i / 30, v = -0.05 + 1.1 * j / 30, det = 0;
      bool converged = false;
      for (int it = 0; it < 50 && !converged; ++it) {
        double w[2], a[2], b[2], c[2], d[2];
        const double h = 1e-6;
        traceless(f, u, v, w);
        traceless(f, u + h, v, a), traceless(f, u - h, v, b), traceless(f, u, v + h, c), traceless(f, u, v - h, d);
        const double J[4] = {(a[0] - b[0]) / (2 * h), (c[0] - d[0]) / (2 * h), (a[1] - b[1]) / (2 * h), (c[1] - d[1]) / (2 * h)};
        det = J[0] * J[3] - J[1] * J[2];
        if (std::hypot(w[0], w[1]) < 1e-11) {
          converged = true;
          break;
        }
        double du = -(J[3] * w[0] - J[1] * w[1]) / det, dv = -(-J[2] * w[0] + J[0] * w[1]) / det;
        const double step = std::hypot(du, dv);
        if (step > 0.05) du *= 0.05 / step, dv *= 0.05 / step;
        u += du, v += dv;
      }
      if (!converged || u < 0 || u > 1 || v < 0 || v > 1) continue;
      const std::array<double, 3> p = {u, v, f.value(u, v)};
      bool known = false;
      for (const auto& e : found) known = known || dist3(e.position.data(), p.data()) < 1e-6;
      if (!known) found.push_back({p, det > 0 ? 0.5 : -0.5});
    }
  return found;
}

}  // namespace jetridge::testing_detail
