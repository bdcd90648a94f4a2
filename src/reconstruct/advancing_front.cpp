// CGAL's advancing-front surface reconstruction on the Delaunay triangulation
// of the points: the only translation unit of the reconstruct layer that
// includes CGAL, built with CGAL's flags as its own object library (see
// CMakeLists.txt).
#include "reconstruct/advancing_front.hpp"

#include <stdexcept>
#include <string>

#ifdef JETRIDGE_HAVE_CGAL

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <utility>

namespace jetridge::detail {

std::vector<index_t> advancing_front_faces(std::span<const double> positions, const ReconstructionOptions& options) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Advancing_front_surface_reconstruction_vertex_base_3<Kernel>;
  using Cb = CGAL::Advancing_front_surface_reconstruction_cell_base_3<Kernel>;
  using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<Vb, Cb>>;
  using Reconstruction = CGAL::Advancing_front_surface_reconstruction<Delaunay>;

  const std::size_t n = positions.size() / 3;
  // Each vertex carries its point's index (the vertex base's id): a point
  // repeated exactly keeps the first index, the others are left off.
  std::vector<std::pair<Kernel::Point_3, std::size_t>> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(Kernel::Point_3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]), i);
  Delaunay delaunay(points.begin(), points.end());
  std::vector<std::pair<Kernel::Point_3, std::size_t>>().swap(points);
  if (delaunay.dimension() < 3)
    throw std::invalid_argument("surface reconstruction: the point cloud's " + std::to_string(n) +
                                " points do not span 3D space (all on a plane or a line, or fewer than 4 distinct)");

  Reconstruction surface(delaunay);
  surface.run(options.radius_ratio_bound, options.beta);

  std::vector<index_t> triangles;
  const auto& faces = surface.triangulation_data_structure_2();
  for (auto f = faces.faces_begin(); f != faces.faces_end(); ++f)
    if (f->is_on_surface())
      for (int k = 0; k < 3; ++k) triangles.push_back(static_cast<index_t>(f->vertex(k)->vertex_3()->id()));
  return triangles;
}

}  // namespace jetridge::detail

#else  // built without CGAL

namespace jetridge::detail {

std::vector<index_t> advancing_front_faces(std::span<const double>, const ReconstructionOptions&) {
  throw std::runtime_error("jetridge was built without CGAL: point clouds cannot be given a surface (ridges of point clouds are unavailable)");
}

}  // namespace jetridge::detail

#endif
