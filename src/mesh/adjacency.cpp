// CSR vertex adjacency and per-vertex normals of a triangle soup.
#include <jetridge/mesh.hpp>

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <cmath>

namespace jetridge {

Csr vertex_adjacency(std::span<const index_t> triangles, std::size_t num_vertices, int threads) {
  if (threads <= 0) threads = omp_get_max_threads();
  // Counting pass, then fill: two slots per edge per face, duplicates removed
  // per row afterwards (rows are short, so sort + unique is cheap).
  Csr csr;
  csr.offsets.assign(num_vertices + 1, 0);
  const std::size_t nf = triangles.size() / 3;
  for (std::size_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) csr.offsets[triangles[3 * f + c] + 1] += 2;
  for (std::size_t v = 0; v < num_vertices; ++v) csr.offsets[v + 1] += csr.offsets[v];
  std::vector<index_t> fill(csr.offsets.begin(), csr.offsets.end() - 1);
  csr.indices.resize(csr.offsets.back());
  for (std::size_t f = 0; f < nf; ++f) {
    const index_t* t = &triangles[3 * f];
    for (int c = 0; c < 3; ++c) {
      const index_t a = t[c];
      csr.indices[fill[a]++] = t[(c + 1) % 3];
      csr.indices[fill[a]++] = t[(c + 2) % 3];
    }
  }
  // Deduplicate each row where it is with a per-thread mark array (branch-free:
  // write, advance if new), then sort the short result; in parallel, as this
  // is most of the cost. Then compact the rows into the final array.
  std::vector<index_t> kept(num_vertices + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    std::vector<index_t> mark(num_vertices, -1);
#pragma omp for schedule(static, 2048)
    for (std::size_t v = 0; v < num_vertices; ++v) {
      index_t* row = csr.indices.data() + csr.offsets[v];
      const index_t n = csr.offsets[v + 1] - csr.offsets[v];
      const index_t self = static_cast<index_t>(v);
      mark[v] = self;  // no self loops
      index_t w = 0;
      for (index_t i = 0; i < n; ++i) {
        const index_t u = row[i];
        row[w] = u;
        w += mark[u] != self;
        mark[u] = self;
      }
      for (index_t i = 1; i < w; ++i) {  // insertion sort: rows are short
        const index_t x = row[i];
        index_t j = i;
        for (; j > 0 && row[j - 1] > x; --j) row[j] = row[j - 1];
        row[j] = x;
      }
      kept[v + 1] = w;
    }
  }
  for (std::size_t v = 0; v < num_vertices; ++v) kept[v + 1] += kept[v];
  std::vector<index_t> indices(kept[num_vertices]);
#pragma omp parallel for schedule(static, 2048) num_threads(threads)
  for (std::size_t v = 0; v < num_vertices; ++v)
    std::copy_n(csr.indices.data() + csr.offsets[v], kept[v + 1] - kept[v], indices.data() + kept[v]);
  csr.offsets.swap(kept);
  csr.indices.swap(indices);
  return csr;
}

std::vector<double> vertex_normals(const MeshView& mesh, double scale) {
  std::vector<double> normals(3 * mesh.num_vertices(), 0.0);
  const double* p = mesh.positions.data();
  const double s = scale;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const index_t* t = &mesh.triangles[3 * f];
    const double* a = p + 3 * t[0];
    const double* b = p + 3 * t[1];
    const double* c = p + 3 * t[2];
    const double u[3] = {s * (b[0] - a[0]), s * (b[1] - a[1]), s * (b[2] - a[2])};
    const double w[3] = {s * (c[0] - a[0]), s * (c[1] - a[1]), s * (c[2] - a[2])};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    for (int c2 = 0; c2 < 3; ++c2)
      for (int k = 0; k < 3; ++k) normals[3 * t[c2] + k] += n[k];
  }
  return normals;
}

double signed_volume(const MeshView& mesh, double scale) {
  const double* p = mesh.positions.data();
  double vol = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const index_t* t = &mesh.triangles[3 * f];
    const double a[3] = {scale * p[3 * t[0]], scale * p[3 * t[0] + 1], scale * p[3 * t[0] + 2]};
    const double b[3] = {scale * p[3 * t[1]], scale * p[3 * t[1] + 1], scale * p[3 * t[1] + 2]};
    const double c[3] = {scale * p[3 * t[2]], scale * p[3 * t[2] + 1], scale * p[3 * t[2] + 2]};
    vol += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return vol / 6.0;
}

double mean_edge_length(const Csr& adjacency, std::span<const double> positions) {
  double sum = 0;
  std::size_t count = 0;
  const std::size_t nv = adjacency.size();
  for (std::size_t v = 0; v < nv; ++v)
    for (const index_t w : adjacency.row(static_cast<index_t>(v))) {
      if (static_cast<std::size_t>(w) <= v) continue;  // each edge once
      const double* p = &positions[3 * v];
      const double* q = &positions[3 * static_cast<std::size_t>(w)];
      sum += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      ++count;
    }
  return count ? sum / static_cast<double>(count) : 0.0;
}

double mean_edge_length(const MeshView& mesh) {
  const double e = mean_edge_length(vertex_adjacency(mesh.triangles, mesh.num_vertices(), 1), mesh.positions);
  if (!(e > 0)) throw std::invalid_argument("mean_edge_length: the mesh has no edge");
  return e;
}

double unit_scale(std::span<const double> positions) {
  double m = 0;
  for (const double x : positions)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m > 0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
}

double bounding_box_diagonal(std::span<const double> positions) {
  if (positions.size() < 3) return 0.0;
  double lo[3] = {positions[0], positions[1], positions[2]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (std::size_t i = 0; i + 2 < positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], positions[i + k]);
      hi[k] = std::max(hi[k], positions[i + k]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

MeshDiagnostics diagnose(const MeshView& mesh) {
  MeshDiagnostics d;
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  // Edges bucketed by their smaller vertex (a counting sort, O(F)); the copies of
  // an edge in a bucket are counted with a per-vertex counter.
  std::vector<index_t> start(nv + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const index_t* t = &mesh.triangles[3 * f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++d.degenerate_faces;
    for (int c = 0; c < 3; ++c)
      if (t[c] != t[(c + 1) % 3]) ++start[std::min(t[c], t[(c + 1) % 3]) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<index_t> other(start[nv]), fill(start.begin(), start.end() - 1);
  std::vector<unsigned char> used(nv, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const index_t* t = &mesh.triangles[3 * f];
    for (int c = 0; c < 3; ++c) {
      used[t[c]] = 1;
      const index_t a = t[c], b = t[(c + 1) % 3];
      if (a != b) other[fill[std::min(a, b)]++] = std::max(a, b);
    }
  }
  for (unsigned char u : used) d.isolated_vertices += (u == 0);
  std::vector<index_t> copies(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    for (index_t i = start[v]; i < start[v + 1]; ++i) ++copies[other[i]];
    for (index_t i = start[v]; i < start[v + 1]; ++i) {
      const index_t faces = copies[other[i]];
      if (faces == 0) continue;  // counted already
      if (faces == 1) ++d.boundary_edges;
      else if (faces > 2) ++d.non_manifold_edges;
      copies[other[i]] = 0;
    }
  }
  return d;
}

}  // namespace jetridge
