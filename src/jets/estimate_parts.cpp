// Jets part by part (parts.hpp): each part's vertices fitted in the part with its
// halo, the same numbers as on the whole mesh.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/parts.hpp>

#include "jets/parts_detail.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

namespace jetridge {

bool detail::neighbourhoods_inside(const MeshPart& part, const Csr& adjacency, const EstimateOptions& options, int threads) {
  const NeighborhoodRule rule = resolved_neighborhood(options);
  const int m = jet_size(std::clamp(options.jet.degree, 1, max_jet_degree));
  const NeighborhoodRule enough = options.jet.scheme == FitScheme::interpolation
                                      ? NeighborhoodRule{NeighborhoodRule::Kind::exactly, m, 0}
                                      : NeighborhoodRule{NeighborhoodRule::Kind::at_least, m, 0};
  std::atomic<bool> inside{true};
  const long n = static_cast<long>(part.owned.size());
#pragma omp parallel num_threads(threads)
  {
    RingCollector rings(part.mesh.num_vertices());
    std::vector<index_t> nb;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) {
      if (!inside.load(std::memory_order_relaxed)) continue;
      const index_t v = part.owned[static_cast<std::size_t>(i)];
      if (adjacency.offsets[v + 1] == adjacency.offsets[v]) continue;
      rings.collect(adjacency, part.mesh.positions, v, rule, nb);
      if (nb.size() < static_cast<std::size_t>(m)) rings.collect(adjacency, part.mesh.positions, v, enough, nb);
      for (const index_t w : nb)
        if (!part.complete[w]) {
          inside.store(false, std::memory_order_relaxed);
          break;
        }
    }
  }
  return inside.load();
}

int detail::first_depth(const NeighborhoodRule& rule, double mean_edge) {
  if (rule.kind == NeighborhoodRule::Kind::rings) return rule.rings + 1;
  if (rule.kind == NeighborhoodRule::Kind::radius && mean_edge > 0)
    return static_cast<int>(std::min(64.0, std::ceil(rule.radius / mean_edge))) + 2;
  return 3;
}

void estimate_by_parts(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                       std::span<MongeForm> out, PartStats* stats) {
  const std::size_t nv = mesh.num_vertices();
  if (out.size() != nv)
    throw std::invalid_argument("estimate_by_parts: " + std::to_string(out.size()) + " outputs for " +
                                std::to_string(nv) + " vertices");
  if (options.automatic_scale || options.relative_radius > 0)
    throw std::invalid_argument("estimate_by_parts: resolve the scale on the whole mesh first (resolve_scale)");
  const int parts = std::max(1, options.parts);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  EstimateOptions o = options;
  o.parts = 1;
  o.progress = nullptr;
  using O = EstimateOptions::Orientation;
  if (o.orientation == O::from_mesh) o.orientation = reference_normals_flipped(mesh, adjacency) ? O::flipped : O::as_faces;

  const Partition partition = morton_partition(mesh.positions, parts);
  const Csr faces = vertex_faces(mesh.triangles, nv);
  PartBuilder builder(mesh, adjacency, faces, partition);
  // A first depth from the rule: whole rings, or the radius in mean edges; deepened when too small.
  const NeighborhoodRule rule = resolved_neighborhood(o);
  int depth = detail::first_depth(
      rule, rule.kind == NeighborhoodRule::Kind::radius ? mean_edge_length(adjacency, mesh.positions) : 0.0);
  PartStats s;
  s.parts = parts;
  std::vector<MongeForm> local;
  std::size_t done = 0;
  for (int p = 0; p < parts; ++p) {
    MeshPart part;
    Csr local_adjacency;
    for (;;) {
      part = builder.build(p, depth);
      local_adjacency = vertex_adjacency(part.mesh.triangles, part.mesh.num_vertices(), threads);
      if (part.whole || detail::neighbourhoods_inside(part, local_adjacency, o, threads)) break;
      depth = depth < 64 ? depth * 2 : depth + 64;
      ++s.deepened;
    }
    s.max_depth = std::max(s.max_depth, part.depth);
    s.largest_part = std::max(s.largest_part, part.vertices.size());
    s.halo_vertices += part.halo_vertices();
    local.resize(part.owned.size());
    estimate_mesh(view(part.mesh), local_adjacency, part.owned, o, local);
    for (std::size_t i = 0; i < part.owned.size(); ++i) out[part.vertices[part.owned[i]]] = local[i];
    done += part.owned.size();
    if (options.progress) options.progress(done, nv);
  }
  if (stats) *stats = s;
}

}  // namespace jetridge
