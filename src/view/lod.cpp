#include "lod.hpp"

#include <meshoptimizer.h>

#include <algorithm>

namespace jetridge::view_detail {

CoarseMesh coarse_mesh(std::span<const float> positions, std::span<const std::uint32_t> triangles, std::size_t target) {
  CoarseMesh c;
  const std::size_t nv = positions.size() / 3;
  if (target == 0 || triangles.empty()) return c;
  std::vector<std::uint32_t> out(std::min(triangles.size(), 3 * target));
  // The sloppy simplifier clusters vertices on a grid and keeps one per cell: fast (linear) and
  // it keeps the mesh's own vertices, so the coarse copy reuses their values; no error bound
  // (1: the whole model), only the size.
  const std::size_t n = meshopt_simplifySloppy(out.data(), triangles.data(), triangles.size(), positions.data(), nv,
                                               3 * sizeof(float), out.size(), 1.0f, nullptr);
  // Clustering leaves some triangles on a line: no area to draw.
  std::size_t kept = 0;
  for (std::size_t t = 0; t + 2 < n; t += 3) {
    const float* a = positions.data() + 3 * std::size_t(out[t]);
    const float* b = positions.data() + 3 * std::size_t(out[t + 1]);
    const float* d = positions.data() + 3 * std::size_t(out[t + 2]);
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const float x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    if (x == 0 && y == 0 && z == 0) continue;
    for (int k = 0; k < 3; ++k) out[kept++] = out[t + k];
  }
  out.resize(kept);
  // The vertices kept, in mesh order, and the triangles renumbered onto them.
  std::vector<std::uint32_t> renumber(nv, UINT32_MAX);
  for (std::uint32_t v : out) renumber[v] = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (renumber[v] == 0) renumber[v] = static_cast<std::uint32_t>(c.vertices.size()), c.vertices.push_back(static_cast<std::uint32_t>(v));
  c.triangles.reserve(kept);
  for (std::uint32_t v : out) c.triangles.push_back(renumber[v]);
  return c;
}

}  // namespace jetridge::view_detail
