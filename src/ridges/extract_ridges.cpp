// The whole of GenericRidges (Fig. 5.7) with the heuristics of §5.4.
#include "ridges/ridge_detail.hpp"
#include "ridges/umbilic_detail.hpp"

#include <jetridge/warnings.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include <omp.h>

namespace jetridge {

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

void ridge_detail::count_topology(const MeshView& mesh, const EdgeTopology& topo, std::span<const index_t> edges,
                                  MeshCounts& counts) {
  auto count = [&](std::size_t e) {
    counts.boundary_edges += topo.edge_faces[2 * e + 1] < 0;
    counts.non_manifold_edges += topo.non_manifold[e] != 0;
  };
  if (edges.empty()) {
    for (std::size_t e = 0; e < topo.num_edges(); ++e) count(e);
    counts.edges += topo.num_edges();
  } else {
    for (const index_t e : edges) count(static_cast<std::size_t>(e));
    counts.edges += edges.size();
  }
}

void ridge_detail::count_monge(std::span<const MongeForm> monge, const RidgeOptions& options, double model_size,
                               MeshCounts& counts) {
  // Umbilical almost everywhere: k1 - k2 small against the curvature itself.
  for (const MongeForm& m : monge) {
    if (!detail::usable_monge(m)) continue;
    ++counts.usable;
    const double k = std::max(std::abs(m.k1), std::abs(m.k2));
    const double floor = std::max(options.gap_noise, 0.02 * k);
    counts.flat_gap += m.k1 - m.k2 <= floor || k * model_size < 1e-6;
  }
}

std::size_t ridge_detail::used_vertices(const MeshView& mesh) {
  std::vector<unsigned char> used(mesh.num_vertices(), 0);
  std::size_t nv = 0;
  for (const index_t v : mesh.triangles) nv += used[v] == 0, used[v] = 1;
  return nv;
}

// Poincaré–Hopf on closed meshes, and a surface whose principal directions
// are nowhere or hardly anywhere determined (a sphere, a plane).
void ridge_detail::consistency_warnings(const MeshCounts& counts, const RidgeOptions& options,
                                        const detail::UmbilicRegionStats& regions, RidgeReport& report) {
  report.closed = counts.boundary_edges == 0 && counts.non_manifold_edges == 0 && counts.faces > 0;
  report.euler_characteristic =
      static_cast<long>(counts.used_vertices) - static_cast<long>(counts.edges) + static_cast<long>(counts.faces);
  const std::size_t usable = counts.usable, flat_gap = counts.flat_gap;
  if (usable > 0 && flat_gap > usable / 2)
    report.warnings.push_back(warning("umbilic-everywhere", format(
        "the surface is umbilic almost everywhere (k1 - k2 within 2%% of the curvature or the noise at %.0f%% of "
        "the vertices, like a sphere or a plane): principal directions, umbilics and ridges there are not "
        "determined by the data",
        100.0 * static_cast<double>(flat_gap) / static_cast<double>(usable))));
  if (regions.largest_region_share > 0.25)
    report.warnings.push_back(warning("umbilic-region", format("k1 - k2 is within the noise over a connected %.0f%% of the triangles: the "
                                     "umbilics there are one region, not points",
                                     100 * regions.largest_region_share)));
  // A compliant triangle has 0 or 2 crossings of each colour (§5.3.2); a few odd ones are normal
  // (near umbilics, where a ridge crosses a triangle twice), many mean the mesh is too coarse.
  const double odd_share = counts.faces ? static_cast<double>(report.odd_triangles) / static_cast<double>(counts.faces) : 0.0;
  if (odd_share > 0.005)
    report.warnings.push_back(warning(
        "odd-crossings", format("%.0f triangles (%.2g%% of the mesh) have 1 or 3 crossings of one ridge colour: the "
                                "mesh is not compliant there (Sec. 5.3), no segment is drawn in them and ridge "
                                "lines break; a finer mesh, or a larger neighbourhood on noisy data, helps",
                                static_cast<double>(report.odd_triangles), 100 * odd_share)));
  if (!report.closed) return;
  double sum = 0;
  for (const Umbilic& u : report.umbilics) sum += u.index;
  if (std::abs(sum - static_cast<double>(report.euler_characteristic)) < 0.25) return;
  std::string why;
  if (options.umbilics == UmbilicMethod::thesis)
    why = "the patch method (§5.4.2) keeps each umbilic alone, and noise makes spurious pairs of opposite index; "
          "--umbilic-method regions (with --radius auto on noisy data) keeps only what the data resolve";
  else if (regions.unresolved > 0)
    why = format("%.0f triangles have a vertex whose fit failed or is unusable, so their index is unknown",
                 static_cast<double>(regions.unresolved));
  else
    why = "rounding in the triangle indices";
  report.warnings.push_back(warning("poincare-hopf", format("the umbilics' indices sum to %+g, not to the Euler characteristic %.0f of this closed "
                                   "mesh (Poincare-Hopf): ",
                                   sum, static_cast<double>(report.euler_characteristic)) +
                                                     why));
}


RidgeOptions noise_aware(const RidgeOptions& base, const ScaleChoice& scale, const EstimateOptions& used) {
  RidgeOptions o = base;
  const bool automatic = scale.samples > 0 && !scale.negligible && scale.radius > 0 &&
                         used.neighborhood.kind == NeighborhoodRule::Kind::radius &&
                         std::abs(used.neighborhood.radius - scale.radius) <= 1e-12 * scale.radius;
  if (!automatic) return o;
  o.umbilics = UmbilicMethod::regions;
  o.resolution = std::max(2 * scale.mean_edge, scale.radius);
  o.gap_noise = scale.gap_noise_q99;
  o.b_noise = scale.b_noise_median / 0.6745;  // the median of |b| for a centred normal is 0.6745 sigma
  o.fit_radius = scale.radius;
  return o;
}

void ridge_detail::lines_and_points(const Crossings (&crossings)[2], const Pieces (&pieces)[2],
                                    const RidgeOptions& options, RidgeReport& report) {
  for (int c = 0; c < 2; ++c)
    assemble_lines(crossings[c], report.umbilics, pieces[c], static_cast<RidgeColor>(c), report.model_size, options,
                   report.lines, report.turning_points);
  const std::size_t before = report.lines.size();
  filter_lines(report.lines, options);
  if (report.lines.size() != before && !options.crest) {
    // The turning points of the lines kept only.
    report.turning_points.clear();
    for (const RidgeLine& l : report.lines) {
      const std::size_t ns = l.segment_types.size();
      for (std::size_t i = 1; i < ns; ++i)
        if (l.segment_types[i] != l.segment_types[i - 1])
          report.turning_points.push_back({l.points[3 * i], l.points[3 * i + 1], l.points[3 * i + 2]});
      if (l.closed && ns > 1 && l.segment_types.front() != l.segment_types.back())
        report.turning_points.push_back({l.points[0], l.points[1], l.points[2]});
    }
  }
}

RidgeReport extract_ridges(const MeshView& mesh, std::span<const MongeForm> monge, const RidgeOptions& options) {
  using namespace ridge_detail;
  if (options.parts > 1) return ridges_by_parts(mesh, monge, options);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  RidgeReport report;
  report.threads = threads;
  report.model_size = bounding_box_diagonal(mesh.positions);
  StageTimer timer(report);
  const EdgeTopology topo = edge_topology(mesh);
  timer.lap("topology");
  std::vector<index_t> patch_of_face;
  detail::UmbilicRegionStats regions;
  if (options.umbilics == UmbilicMethod::regions)
    report.umbilics = detail::find_umbilic_regions(mesh, topo, monge, options, patch_of_face, regions);
  else
    report.umbilics = find_umbilics(mesh, topo, monge, options, patch_of_face);
  report.singular_triangles = regions.singular_triangles;
  report.cancelled_groups = regions.cancelled_groups;
  timer.lap("umbilics");

  Crossings crossings[2];
  Pieces pieces[2];
  find_crossings(mesh, topo, monge, patch_of_face, threads, crossings);
  timer.lap("crossings");
  for (int c = 0; c < 2; ++c)
    triangle_pieces(mesh, topo, monge, patch_of_face, crossings[c], static_cast<RidgeColor>(c), options.tag, threads,
                    pieces[c], report.odd_triangles);
  umbilic_pieces(mesh, topo, monge, report.umbilics, patch_of_face, crossings, pieces);
  timer.lap("segments");
  lines_and_points(crossings, pieces, options, report);
  report.purple_points = purple_points(mesh, report.lines, patch_of_face);
  timer.lap("lines");
  MeshCounts counts;
  count_topology(mesh, topo, {}, counts);
  count_monge(monge, options, report.model_size, counts);
  counts.used_vertices = used_vertices(mesh);
  counts.faces = mesh.num_faces();
  consistency_warnings(counts, options, regions, report);
  return report;
}

}  // namespace jetridge
