// Parts of a mesh with halos (parts.hpp): the Morton cut and the halo of a part.
#include <jetridge/parts.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace jetridge {

namespace {

// The bits of x spread to every third position (21 bits -> 63).
std::uint64_t spread3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

Partition morton_partition(std::span<const double> positions, int parts) {
  if (parts < 1) throw std::invalid_argument("morton_partition: the number of parts must be at least 1");
  const std::size_t nv = positions.size() / 3;
  Partition p;
  p.parts = parts;
  p.part_of_vertex.assign(nv, 0);
  if (parts == 1 || nv == 0) return p;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(positions[3 * v + k])) lo[k] = std::min(lo[k], positions[3 * v + k]), hi[k] = std::max(hi[k], positions[3 * v + k]);
  std::vector<std::pair<std::uint64_t, index_t>> code(nv);
  constexpr double cells = 2097151;  // 2^21 - 1
  for (std::size_t v = 0; v < nv; ++v) {
    std::uint64_t c = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = positions[3 * v + k], w = hi[k] - lo[k];
      const double t = std::isfinite(x) && w > 0 ? (x - lo[k]) / w : 0.0;
      c |= spread3(static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * cells)) << k;
    }
    code[v] = {c, static_cast<index_t>(v)};
  }
  std::sort(code.begin(), code.end());
  for (std::size_t i = 0; i < nv; ++i)
    p.part_of_vertex[code[i].second] = static_cast<std::int32_t>(i * static_cast<std::size_t>(parts) / nv);
  return p;
}

Csr vertex_faces(std::span<const index_t> triangles, std::size_t num_vertices) {
  Csr c;
  c.offsets.assign(num_vertices + 1, 0);
  const std::size_t nf = triangles.size() / 3;
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const index_t v = triangles[3 * f + i];
      // A face with a repeated corner is listed once at that vertex.
      if (i > 0 && triangles[3 * f] == v) continue;
      if (i > 1 && triangles[3 * f + 1] == v) continue;
      ++c.offsets[v + 1];
    }
  for (std::size_t v = 0; v < num_vertices; ++v) c.offsets[v + 1] += c.offsets[v];
  c.indices.resize(c.offsets.back());
  std::vector<index_t> fill(c.offsets.begin(), c.offsets.end() - 1);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const index_t v = triangles[3 * f + i];
      if (i > 0 && triangles[3 * f] == v) continue;
      if (i > 1 && triangles[3 * f + 1] == v) continue;
      c.indices[fill[v]++] = static_cast<index_t>(f);
    }
  return c;
}

PartBuilder::PartBuilder(const MeshView& mesh, const Csr& adjacency, const Csr& faces_of_vertex,
                         const Partition& partition)
    : mesh_(mesh), adjacency_(&adjacency), faces_of_vertex_(&faces_of_vertex), partition_(&partition) {
  const std::size_t nv = mesh.num_vertices();
  if (partition.part_of_vertex.size() != nv || adjacency.size() != nv || faces_of_vertex.size() != nv)
    throw std::invalid_argument("PartBuilder: partition, adjacency and faces of another mesh");
  members_.resize(static_cast<std::size_t>(partition.parts));
  for (std::size_t v = 0; v < nv; ++v) members_[partition.part_of_vertex[v]].push_back(static_cast<index_t>(v));
  ring_.assign(nv, -1);
  local_.assign(nv, -1);
  face_mark_.assign(mesh.num_faces(), 0);
}

MeshPart PartBuilder::build(int part, int depth) {
  if (part < 0 || part >= partition_->parts) throw std::invalid_argument("PartBuilder: no part " + std::to_string(part));
  depth = std::max(depth, 1);
  MeshPart p;
  p.part = part, p.depth = depth;
  // Rings from the part's vertices, breadth first.
  std::vector<index_t>& found = p.vertices;
  found = members_[static_cast<std::size_t>(part)];
  for (const index_t v : found) ring_[v] = 0;
  std::size_t begin = 0;
  for (int r = 1; r <= depth; ++r) {
    const std::size_t end = found.size();
    for (std::size_t i = begin; i < end; ++i)
      for (const index_t w : adjacency_->row(found[i]))
        if (ring_[w] < 0) ring_[w] = r, found.push_back(w);
    begin = end;
    if (found.size() == end) break;
  }
  p.whole = begin == found.size();  // the last ring added nothing
  // Faces around the vertices of rings < depth: all their corners are found.
  for (const index_t v : found) {
    if (ring_[v] >= depth) continue;
    for (const index_t f : faces_of_vertex_->row(v))
      if (!face_mark_[f]) face_mark_[f] = 1, p.faces.push_back(f);
  }
  std::sort(p.faces.begin(), p.faces.end());
  std::sort(found.begin(), found.end());
  const std::size_t nl = found.size();
  p.mesh.positions.resize(3 * nl);
  p.complete.resize(nl);
  for (std::size_t i = 0; i < nl; ++i) {
    const index_t v = found[i];
    local_[v] = static_cast<index_t>(i);
    for (int k = 0; k < 3; ++k) p.mesh.positions[3 * i + k] = mesh_.positions[3 * static_cast<std::size_t>(v) + k];
    p.complete[i] = ring_[v] < depth;
    if (ring_[v] == 0) p.owned.push_back(static_cast<index_t>(i));
  }
  p.mesh.triangles.resize(3 * p.faces.size());
  for (std::size_t i = 0; i < p.faces.size(); ++i) {
    face_mark_[p.faces[i]] = 0;
    for (int c = 0; c < 3; ++c) p.mesh.triangles[3 * i + c] = local_[mesh_.triangles[3 * static_cast<std::size_t>(p.faces[i]) + c]];
  }
  for (const index_t v : found) ring_[v] = -1, local_[v] = -1;
  return p;
}

}  // namespace jetridge
