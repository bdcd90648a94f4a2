// Edges and triangle adjacency of a triangle mesh in O(F): face sides bucketed
// by their smaller vertex, then grouped by the larger one inside each bucket.
#include <jetridge/mesh.hpp>

#include <omp.h>

#include <algorithm>

namespace jetridge {

EdgeTopology edge_topology(const MeshView& mesh) {
  const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices(), ns = 3 * nf;
  const index_t* tri = mesh.triangles.data();
  // Counting sort of the sides by their smaller vertex (stable: side order kept),
  // each stored with its larger vertex.
  std::vector<index_t> start(nv + 1, 0), sides(ns), side_hi(ns);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) ++start[std::min(tri[3 * f + i], tri[3 * f + (i + 1) % 3]) + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<index_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (int i = 0; i < 3; ++i) {
        const index_t a = tri[3 * f + i], b = tri[3 * f + (i + 1) % 3];
        const index_t slot = fill[std::min(a, b)]++;
        sides[slot] = static_cast<index_t>(3 * f + i);
        side_hi[slot] = std::max(a, b);
      }
  }
  // Per bucket: order by the larger vertex (stable insertion sort, buckets are
  // short), count the distinct edges; then number them in (min, max) order.
  std::vector<index_t> edges_in(nv + 1, 0);
#pragma omp parallel for schedule(static, 2048)
  for (std::size_t v = 0; v < nv; ++v) {
    index_t* b = sides.data() + start[v];
    index_t* h = side_hi.data() + start[v];
    const index_t n = start[v + 1] - start[v];
    for (index_t i = 1; i < n; ++i) {
      const index_t x = b[i], hx = h[i];
      index_t j = i;
      for (; j > 0 && h[j - 1] > hx; --j) b[j] = b[j - 1], h[j] = h[j - 1];
      b[j] = x, h[j] = hx;
    }
    index_t distinct = 0;
    for (index_t i = 0; i < n; ++i) distinct += i == 0 || h[i] != h[i - 1];
    edges_in[v + 1] = distinct;
  }
  for (std::size_t v = 0; v < nv; ++v) edges_in[v + 1] += edges_in[v];
  const std::size_t ne = edges_in[nv];
  EdgeTopology t;
  t.edge_vertices.resize(2 * ne);
  t.edge_faces.resize(2 * ne);
  t.non_manifold.assign(ne, 0);
  t.face_edges.resize(ns);
#pragma omp parallel for schedule(static, 2048)
  for (std::size_t v = 0; v < nv; ++v) {
    const index_t* b = sides.data() + start[v];
    const index_t* h = side_hi.data() + start[v];
    const index_t n = start[v + 1] - start[v];
    index_t e = edges_in[v] - 1;
    for (index_t i = 0; i < n; ++i) {
      const index_t s = b[i];
      if (i == 0 || h[i] != h[i - 1]) {  // a new edge: first side found
        ++e;
        t.edge_vertices[2 * e] = static_cast<index_t>(v);
        t.edge_vertices[2 * e + 1] = h[i];
        t.edge_faces[2 * e] = s / 3;
        t.edge_faces[2 * e + 1] = -1;
      } else if (t.edge_faces[2 * e + 1] < 0) {
        t.edge_faces[2 * e + 1] = s / 3;
      } else {
        t.non_manifold[e] = 1;
      }
      t.face_edges[s] = e;
    }
  }
  // The face across each side, so that walking from face to face is one load.
  t.face_across.resize(ns);
#pragma omp parallel for schedule(static, 4096)
  for (std::size_t s = 0; s < ns; ++s) {
    const index_t e = t.face_edges[s], f = static_cast<index_t>(s / 3);
    t.face_across[s] = t.non_manifold[e] ? -1 : (t.edge_faces[2 * e] == f ? t.edge_faces[2 * e + 1] : t.edge_faces[2 * e]);
  }
  return t;
}

}  // namespace jetridge
