// Private: the one entry point into CGAL's Surface_mesher (blend_mesher.cpp),
// kept apart so that no other file of the library includes CGAL.
#pragma once

#include <jetridge/surfaces.hpp>

#include <vector>

namespace jetridge::detail {

// The facets of CGAL's surface mesh of {F = 0} as a soup: positions as the
// mesher placed them (on the surface to criteria.error_bound), triangles in
// no particular orientation. Throws std::runtime_error when CGAL is missing
// or the mesher fails.
TriMesh surface_mesher_soup(const ImplicitSurface& surface, const double center[3], double radius,
                            const SurfaceMesherCriteria& criteria);

}  // namespace jetridge::detail
