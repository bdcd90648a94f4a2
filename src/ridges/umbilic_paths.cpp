// Stage (c) of GenericRidges: inside each umbilic patch, its boundary
// crossings joined to the umbilic by paths on the mesh (§5.3.2).
#include "ridges/ridge_detail.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace jetridge::ridge_detail {

namespace {

void centroid(const MeshView& mesh, index_t f, double* c) {
  for (int k = 0; k < 3; ++k)
    c[k] = (mesh.positions[3 * mesh.triangles[3 * f] + k] + mesh.positions[3 * mesh.triangles[3 * f + 1] + k] +
            mesh.positions[3 * mesh.triangles[3 * f + 2] + k]) / 3;
}

}  // namespace

void umbilic_pieces(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                    std::span<const Umbilic> umbilics, std::span<const index_t> patch_of_face,
                    const Crossings (&crossings)[2], Pieces (&pieces)[2]) {
  // Per face of the current patch: distance from the centre and the side towards
  // the parent. Patches are disjoint, so one array serves them all.
  std::vector<double> dist;
  std::vector<signed char> parent_side;
  using Item = std::pair<double, index_t>;
  std::vector<Item> heap;
  for (std::size_t u = 0; u < umbilics.size(); ++u) {
    const Umbilic& um = umbilics[u];
    if (um.patch.empty()) continue;
    if (dist.empty()) dist.assign(mesh.num_faces(), 0), parent_side.assign(mesh.num_faces(), -1);
    const index_t id = static_cast<index_t>(u);
    for (index_t f : um.patch) dist[f] = INFINITY, parent_side[f] = -1;
    // Shortest paths from the centre over the patch's dual graph (centroid distances):
    // paths of a shortest-path tree only merge, so they never cross.
    heap.clear();
    auto push = [&](double d, index_t f) {
      heap.push_back({d, f});
      std::push_heap(heap.begin(), heap.end(), std::greater<Item>());
    };
    dist[um.triangle] = 0;
    push(0.0, um.triangle);
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<Item>());
      const auto [d, f] = heap.back();
      heap.pop_back();
      if (d > dist[f]) continue;
      double cf[3];
      centroid(mesh, f, cf);
      for (int i = 0; i < 3; ++i) {
        const index_t g = topo.opposite_face(f, i);
        if (g < 0 || patch_of_face[g] != id) continue;
        double cg[3];
        centroid(mesh, g, cg);
        const double dg = d + std::sqrt((cf[0] - cg[0]) * (cf[0] - cg[0]) + (cf[1] - cg[1]) * (cf[1] - cg[1]) +
                                        (cf[2] - cg[2]) * (cf[2] - cg[2]));
        if (dg < dist[g]) {
          signed char back = -1;  // g's side towards its parent f
          for (int j = 0; j < 3; ++j)
            if (topo.face_edges[3 * g + j] == topo.face_edges[3 * f + i]) back = static_cast<signed char>(j);
          dist[g] = dg;
          parent_side[g] = back;
          push(dg, g);
        }
      }
    }
    // Every crossing on the boundary of the patch starts a path (the tree serves
    // both colours); its segments are hyperbolic (Observation 4).
    for (int c = 0; c < 2; ++c) {
      const RidgeColor color = static_cast<RidgeColor>(c);
      const index_t n = static_cast<index_t>(crossings[c].edge.size());
      for (index_t f : um.patch) {
        if (patch_of_face[f] != id || !std::isfinite(dist[f])) continue;
        for (int i = 0; i < 3; ++i) {
          const index_t e = topo.face_edges[3 * f + i];
          const index_t x = crossings[c].of_edge[e];
          if (x < 0) continue;
          const index_t g = topo.opposite_face(f, i);
          if (g >= 0 && patch_of_face[g] == id) continue;  // inner edge
          pieces[c].start(x, n + id, RidgeType::hyperbolic, f);
          for (index_t at = f; at != um.triangle;) {
            const int side = parent_side[at];
            const index_t e2 = topo.face_edges[3 * at + side];
            const RidgePoint p = point_on_edge(mesh, topo, monge, color, e2, 0.5, at);
            at = topo.opposite_face(at, side);
            pieces[c].extend(p, RidgeType::hyperbolic, at);
          }
          pieces[c].finish();
        }
      }
    }
  }
}

}  // namespace jetridge::ridge_detail
