// The whole of GenericRidges (Fig. 5.7) with the heuristics of §5.4.
#include "ridges/ridge_detail.hpp"

#include <omp.h>

#include <chrono>

namespace jetridge {

RidgeReport extract_ridges(const MeshView& mesh, std::span<const MongeForm> monge, const RidgeOptions& options) {
  using namespace ridge_detail;
  using clock = std::chrono::steady_clock;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  RidgeReport report;
  report.model_size = bounding_box_diagonal(mesh.positions);
  auto t0 = clock::now();
  auto lap = [&](const char* stage) {
    const auto t1 = clock::now();
    report.timings_s.emplace_back(stage, std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
  };
  const EdgeTopology topo = edge_topology(mesh);
  lap("topology");
  std::vector<index_t> patch_of_face;
  report.umbilics = find_umbilics(mesh, topo, monge, options, patch_of_face);
  lap("umbilics");

  Crossings crossings[2];
  Pieces pieces[2];
  find_crossings(mesh, topo, monge, patch_of_face, threads, crossings);
  lap("crossings");
  for (int c = 0; c < 2; ++c)
    triangle_pieces(mesh, topo, monge, patch_of_face, crossings[c], static_cast<RidgeColor>(c), options.tag, threads,
                    pieces[c], report.odd_triangles);
  umbilic_pieces(mesh, topo, monge, report.umbilics, patch_of_face, crossings, pieces);
  lap("segments");
  for (int c = 0; c < 2; ++c)
    assemble_lines(crossings[c], report.umbilics, pieces[c], static_cast<RidgeColor>(c), report.model_size, options,
                   report.lines, report.turning_points);
  filter_lines(report.lines, options);
  report.purple_points = purple_points(mesh, report.lines, patch_of_face);
  lap("lines");
  return report;
}

}  // namespace jetridge
