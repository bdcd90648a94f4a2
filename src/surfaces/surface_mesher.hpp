// Private: the entry points into CGAL's meshers (blend_mesher.cpp), kept
// apart so that no other file of the library includes CGAL.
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

// CGAL's 2D Delaunay refinement (Delaunay_mesher_2, Ruppert-Chew) of the
// rectangle [u0,u1] x [v0,v1] with edges at most `size_bound` long and the
// default shape bound (smallest angle about 20.7 degrees): positions (u, v, 0),
// triangles counter-clockwise in the plane. Deterministic. Throws
// std::runtime_error when CGAL is missing.
TriMesh delaunay_rectangle(double u0, double u1, double v0, double v1, double size_bound);

}  // namespace jetridge::detail
