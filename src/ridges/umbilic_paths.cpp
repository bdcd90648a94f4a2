// Stage (c) of GenericRidges: inside each umbilic patch, its boundary
// crossings joined to the umbilic by paths on the mesh (§5.3.2).
#include "ridges/ridge_detail.hpp"

#include <cmath>
#include <queue>
#include <unordered_map>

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
                    const Crossings& crossings, RidgeColor color, std::vector<Piece>& pieces) {
  const index_t n = static_cast<index_t>(crossings.edge.size());
  for (std::size_t u = 0; u < umbilics.size(); ++u) {
    const Umbilic& um = umbilics[u];
    if (um.patch.empty()) continue;
    const index_t id = static_cast<index_t>(u);
    // Shortest paths from the centre over the patch's dual graph (centroid distances):
    // paths of a shortest-path tree only merge, so they never cross.
    std::unordered_map<index_t, std::pair<double, index_t>> best;  // face -> (distance, parent side)
    best.reserve(2 * um.patch.size());
    using Item = std::pair<double, index_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    best[um.triangle] = {0.0, -1};
    queue.push({0.0, um.triangle});
    while (!queue.empty()) {
      const auto [d, f] = queue.top();
      queue.pop();
      if (d > best[f].first) continue;
      double cf[3];
      centroid(mesh, f, cf);
      for (int i = 0; i < 3; ++i) {
        const index_t g = topo.opposite_face(f, i);
        if (g < 0 || patch_of_face[g] != id) continue;
        double cg[3];
        centroid(mesh, g, cg);
        const double dg = d + std::sqrt((cf[0] - cg[0]) * (cf[0] - cg[0]) + (cf[1] - cg[1]) * (cf[1] - cg[1]) +
                                        (cf[2] - cg[2]) * (cf[2] - cg[2]));
        auto it = best.find(g);
        if (it == best.end() || dg < it->second.first) {
          index_t back = -1;  // g's side towards its parent f
          for (int j = 0; j < 3; ++j)
            if (topo.face_edges[3 * g + j] == topo.face_edges[3 * f + i]) back = j;
          best[g] = {dg, back};
          queue.push({dg, g});
        }
      }
    }
    // Every crossing on the boundary of the patch starts a path.
    for (index_t f : um.patch) {
      if (patch_of_face[f] != id || !best.count(f)) continue;
      for (int i = 0; i < 3; ++i) {
        const index_t e = topo.face_edges[3 * f + i];
        const index_t x = crossings.of_edge[e];
        if (x < 0) continue;
        const index_t g = topo.opposite_face(f, i);
        if (g >= 0 && patch_of_face[g] == id) continue;  // inner edge
        Piece piece;
        piece.from = x;
        piece.to = n + id;
        index_t at = f;
        piece.faces.push_back(f);
        while (at != um.triangle) {
          const int side = best[at].second;
          const index_t e2 = topo.face_edges[3 * at + side];
          piece.inner.push_back(point_on_edge(mesh, topo, monge, color, e2, 0.5, at));
          at = topo.opposite_face(at, side);
          piece.faces.push_back(at);
        }
        piece.types.assign(piece.inner.size() + 1, RidgeType::hyperbolic);  // Observation 4
        pieces.push_back(std::move(piece));
      }
    }
  }
}

}  // namespace jetridge::ridge_detail
