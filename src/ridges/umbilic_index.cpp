// The index of the maximal principal direction field along a patch contour
// (§5.4.2 step 3, §3.3.1): the acute rule propagates an orientation of d1
// around the contour, and the turning of its projection on the tangent plane
// of the centre, over 2 pi, is the index (+-1/2 at a generic umbilic).
#include "ridges/umbilic_detail.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace jetridge::detail {
namespace {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A unit vector orthogonal to the unit vector n, and e2 = n x e1.
void tangent_basis(const double n[3], double e1[3], double e2[3]) {
  const double ax = std::abs(n[0]), ay = std::abs(n[1]), az = std::abs(n[2]);
  const double a[3] = {ax <= ay && ax <= az ? 1.0 : 0.0, ay < ax && ay <= az ? 1.0 : 0.0, az < ax && az < ay ? 1.0 : 0.0};
  const double d = dot3(a, n);
  double l = 0;
  for (int k = 0; k < 3; ++k) e1[k] = a[k] - d * n[k], l += e1[k] * e1[k];
  l = std::sqrt(l);
  for (int k = 0; k < 3; ++k) e1[k] /= l;
  e2[0] = n[1] * e1[2] - n[2] * e1[1];
  e2[1] = n[2] * e1[0] - n[0] * e1[2];
  e2[2] = n[0] * e1[1] - n[1] * e1[0];
}

}  // namespace

double contour_index(std::span<const double> positions, std::span<const MongeForm> monge,
                     std::span<const index_t> cycle, const double n[3]) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = cycle.size();
  if (m < 3) return nan;
  for (const index_t v : cycle)
    if (!usable_monge(monge[v])) return nan;
  double e1[3], e2[3];
  tangent_basis(n, e1, e2);

  // Sense of the cycle around n: sign of the area of its projection.
  const double* p0 = &positions[3 * static_cast<std::size_t>(cycle[0])];
  double area = 0, px = 0, py = 0;  // the previous point, relative to p0
  for (std::size_t i = 1; i < m; ++i) {
    const double* p = &positions[3 * static_cast<std::size_t>(cycle[i])];
    const double r[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
    const double x = dot3(r, e1), y = dot3(r, e2);
    area += px * y - py * x;
    px = x, py = y;
  }

  // Orient d1 along the contour by the acute rule, sum the signed deviations
  // of the projections, closing the loop on the first vertex.
  double prev[3] = {monge[cycle[0]].d1[0], monge[cycle[0]].d1[1], monge[cycle[0]].d1[2]};
  double total = 0;
  for (std::size_t i = 1; i <= m; ++i) {
    const double* d = monge[cycle[i % m]].d1;
    const double s = acute_rule(prev, d);
    const double cur[3] = {s * d[0], s * d[1], s * d[2]};
    const double ax = dot3(prev, e1), ay = dot3(prev, e2), bx = dot3(cur, e1), by = dot3(cur, e2);
    total += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    for (int k = 0; k < 3; ++k) prev[k] = cur[k];
  }
  if (area < 0) total = -total;
  return total / (2 * std::numbers::pi);
}

}  // namespace jetridge::detail
