// Stage (a) of GenericRidges: ridge crossings on edges (§5.4.3, eq. 5.1).
#include "ridges/ridge_detail.hpp"

#include <cmath>

namespace jetridge::ridge_detail {

namespace {

bool usable(const MongeForm& m, const ColorView& c) {
  return !(m.flags & monge_flag::failed) && std::isfinite(c.b(m)) && std::isfinite(m.k1) && std::isfinite(m.k2);
}

// An edge is processed unless it lies inside one patch (all its faces in it).
bool inside_patch(const EdgeTopology& topo, std::span<const index_t> patch_of_face, index_t e) {
  const index_t f = topo.edge_faces[2 * e], g = topo.edge_faces[2 * e + 1];
  if (patch_of_face.empty() || g < 0 || topo.non_manifold[e]) return false;
  return patch_of_face[f] >= 0 && patch_of_face[f] == patch_of_face[g];
}

}  // namespace

RidgePoint point_on_edge(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                         RidgeColor color, index_t e, double t, index_t face) {
  const ColorView c{color};
  const index_t p = topo.edge_vertices[2 * e], q = topo.edge_vertices[2 * e + 1];
  RidgePoint r;
  for (int k = 0; k < 3; ++k) r.x[k] = (1 - t) * mesh.positions[3 * p + k] + t * mesh.positions[3 * q + k];
  r.face = face;
  r.k1 = (1 - t) * monge[p].k1 + t * monge[q].k1;
  r.k2 = (1 - t) * monge[p].k2 + t * monge[q].k2;
  r.P = (1 - t) * c.P(monge[p]) + t * c.P(monge[q]);
  const double* a = &mesh.positions[3 * p];
  const double* b = &mesh.positions[3 * q];
  const double len = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  r.slope = len > 0 ? (std::abs(c.b(monge[p])) + std::abs(c.b(monge[q]))) / len : 0.0;
  return r;
}

void find_crossings(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                    std::span<const index_t> patch_of_face, int threads, Crossings (&out)[2]) {
  const std::size_t ne = topo.num_edges();
  // Fraction of the crossing on each edge (NaN: none), both colours in one pass
  // over the edges (each reads the same two Monge forms), in parallel; then
  // numbered in edge order.
  std::vector<double> at(2 * ne);
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
  for (std::size_t e = 0; e < ne; ++e) {
    at[2 * e] = at[2 * e + 1] = NAN;
    const index_t p = topo.edge_vertices[2 * e], q = topo.edge_vertices[2 * e + 1];
    const MongeForm &mp = monge[p], &mq = monge[q];
    if (inside_patch(topo, patch_of_face, static_cast<index_t>(e))) continue;
    for (int color = 0; color < 2; ++color) {
      const ColorView c{static_cast<RidgeColor>(color)};
      if (!usable(mp, c) || !usable(mq, c)) continue;
      // Acute rule (Def. 14) orients q's direction like p's; b is odd in it.
      const double s = acute_rule(c.dir(mp), c.dir(mq));
      const double bp = c.b(mp), bq = s * c.b(mq);
      // A zero value counts as +epsilon (simulation of genericity S1, proof of Thm. 13).
      const bool pos_p = bp >= 0, pos_q = bq >= 0;
      if (pos_p == pos_q) continue;
      const double ap = std::abs(bp), aq = std::abs(bq);
      at[2 * e + color] = ap + aq > 0 ? ap / (ap + aq) : 0.5;  // eq. 5.1: r = (|b(q)| p + |b(p)| q) / (|b(p)| + |b(q)|)
    }
  }
  for (int color = 0; color < 2; ++color) {
    Crossings& x = out[color];
    x.of_edge.assign(ne, -1);
    std::size_t count = 0;
    for (std::size_t e = 0; e < ne; ++e) count += !std::isnan(at[2 * e + color]);
    x.edge.clear(), x.point.clear();
    x.edge.reserve(count);
    x.point.reserve(count);
    for (std::size_t e = 0; e < ne; ++e) {
      const double t = at[2 * e + color];
      if (std::isnan(t)) continue;
      x.of_edge[e] = static_cast<index_t>(x.edge.size());
      x.edge.push_back(static_cast<index_t>(e));
      x.point.push_back(point_on_edge(mesh, topo, monge, static_cast<RidgeColor>(color), static_cast<index_t>(e), t,
                                      topo.edge_faces[2 * e]));
    }
  }
}

}  // namespace jetridge::ridge_detail
