// Private: the one entry point into CGAL's advancing-front surface
// reconstruction (advancing_front.cpp), kept apart so that no other file of the
// library includes CGAL.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/reconstruct.hpp>

#include <span>
#include <vector>

namespace jetridge::detail {

// The faces of the advancing-front surface through the points (3 indices into
// the points per face), as CGAL's 2D data structure orders them. Throws
// std::invalid_argument when the Delaunay triangulation of the points is not
// 3-dimensional, std::runtime_error when jetridge was built without CGAL.
std::vector<index_t> advancing_front_faces(std::span<const double> positions, const ReconstructionOptions& options);

}  // namespace jetridge::detail
