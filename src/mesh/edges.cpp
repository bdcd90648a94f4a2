// Edges and triangle adjacency of a triangle mesh, by one sort of half-edges.
#include <jetridge/mesh.hpp>

#include <algorithm>

namespace jetridge {

EdgeTopology edge_topology(const MeshView& mesh) {
  const std::size_t nf = mesh.num_faces();
  // Key (min, max) << 32 | (face side): sorting groups the sides of an edge.
  std::vector<std::uint64_t> pair(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      std::uint64_t a = static_cast<std::uint32_t>(mesh.triangles[3 * f + i]);
      std::uint64_t b = static_cast<std::uint32_t>(mesh.triangles[3 * f + (i + 1) % 3]);
      if (a > b) std::swap(a, b);
      pair[3 * f + i] = (a << 32) | b;
    }
  std::vector<std::uint32_t> side(3 * nf);
  for (std::size_t s = 0; s < side.size(); ++s) side[s] = static_cast<std::uint32_t>(s);
  std::sort(side.begin(), side.end(), [&](std::uint32_t x, std::uint32_t y) {
    return pair[x] != pair[y] ? pair[x] < pair[y] : x < y;
  });
  EdgeTopology t;
  t.face_edges.assign(3 * nf, -1);
  for (std::size_t i = 0; i < side.size();) {
    std::size_t j = i;
    while (j < side.size() && pair[side[j]] == pair[side[i]]) ++j;
    const index_t e = static_cast<index_t>(t.num_edges());
    const std::uint64_t key = pair[side[i]];
    t.edge_vertices.push_back(static_cast<index_t>(key >> 32));
    t.edge_vertices.push_back(static_cast<index_t>(key & 0xffffffffu));
    t.edge_faces.push_back(static_cast<index_t>(side[i] / 3));
    t.edge_faces.push_back(j - i >= 2 ? static_cast<index_t>(side[i + 1] / 3) : -1);
    t.non_manifold.push_back(j - i > 2);
    for (std::size_t k = i; k < j; ++k) t.face_edges[side[k]] = e;
    i = j;
  }
  return t;
}

}  // namespace jetridge
