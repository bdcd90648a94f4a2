// CGAL's Surface_mesher (the Boissonnat-Oudot algorithm the thesis used for the
// blend of two ellipsoids, §3.4.7) and its 2D Delaunay refinement (irregular
// meshes of height fields): the only translation unit of the library that
// includes CGAL. Built with CGAL's flags (-frounding-math) as its own
// object library, see CMakeLists.txt.
#include "surfaces/surface_mesher.hpp"

#include <stdexcept>

#ifdef JETRIDGE_HAVE_CGAL

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Random.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/make_surface_mesh.h>

#include <cstddef>
#include <unordered_map>

namespace jetridge::detail {
namespace {

// CGAL::Surface_mesh_default_triangulation_3, except that vertices and cells
// carry insertion time stamps: CGAL then orders handles by them instead of by
// address (the mesher keeps std::sets of handles), so the mesh does not depend
// on where the allocator put things, and a second call in the same process
// gives the same mesh as the first.
template <class Base>
class Stamped : public Base {
 public:
  using Base::Base;
  template <class Tds>
  struct Rebind_TDS {
    using Other = Stamped<typename Base::template Rebind_TDS<Tds>::Other>;
  };
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return stamp_; }
  void set_time_stamp(const std::size_t& stamp) { stamp_ = stamp; }

 private:
  std::size_t stamp_ = static_cast<std::size_t>(-1);
};

using Kernel = CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel>;
using Vertex = Stamped<CGAL::Surface_mesh_vertex_base_3<Kernel>>;
using Cell = Stamped<CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<Kernel, CGAL::Surface_mesh_cell_base_3<Kernel>>>;
using Triangulation = CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<Vertex, Cell>>;

}  // namespace

TriMesh surface_mesher_soup(const ImplicitSurface& surface, const double center[3], double radius,
                            const SurfaceMesherCriteria& criteria) {
  using Tr = Triangulation;
  using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
  using GT = Tr::Geom_traits;
  using Point = GT::Point_3;
  using Surface = CGAL::Implicit_surface_3<GT>;

  if (!(radius > 0)) throw std::invalid_argument("surface mesher: the bounding radius must be positive");
  if (!(criteria.angle > 0 && criteria.angle <= 30))
    throw std::invalid_argument("surface mesher: the angle bound must be in (0, 30] degrees");
  if (!(criteria.radius > 0 && criteria.distance > 0 && criteria.error_bound > 0))
    throw std::invalid_argument("surface mesher: the radius, distance and error bounds must be positive");
  if (!(surface.value(center) < 0)) throw std::invalid_argument("surface mesher: the centre of the ball is not inside");

  // The initial points are drawn with CGAL's default generator, seeded from
  // the clock unless we seed it.
  CGAL::get_default_random() = CGAL::Random(static_cast<unsigned int>(criteria.seed));

  Tr triangulation;
  C2t3 complex(triangulation);
  const Surface implicit(
      [&surface](Point p) {
        const double q[3] = {p.x(), p.y(), p.z()};
        return surface.value(q);
      },
      GT::Sphere_3(Point(center[0], center[1], center[2]), radius * radius), criteria.error_bound);
  const CGAL::Surface_mesh_default_criteria_3<Tr> bounds(criteria.angle, criteria.radius, criteria.distance);
  CGAL::make_surface_mesh(complex, implicit, bounds, CGAL::Manifold_tag());

  TriMesh soup;
  std::unordered_map<Tr::Vertex_handle, index_t> ids;
  const auto id = [&](Tr::Vertex_handle v) {
    auto [it, inserted] = ids.try_emplace(v, static_cast<index_t>(soup.num_vertices()));
    if (inserted) soup.positions.insert(soup.positions.end(), {v->point().x(), v->point().y(), v->point().z()});
    return it->second;
  };
  soup.triangles.reserve(3 * complex.number_of_facets());
  for (auto f = complex.facets_begin(); f != complex.facets_end(); ++f) {
    const Tr::Cell_handle cell = f->first;
    const int opposite = f->second;
    for (int k = 0; k < 4; ++k)
      if (k != opposite) soup.triangles.push_back(id(cell->vertex(k)));
  }
  if (soup.triangles.empty()) throw std::runtime_error("surface mesher: no facet was produced");
  return soup;
}

TriMesh delaunay_rectangle(double u0, double u1, double v0, double v1, double size_bound) {
  using K2 = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Delaunay_mesh_vertex_base_2<K2>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K2>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K2, CGAL::Triangulation_data_structure_2<Vb, Fb>>;
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
  if (!(u1 > u0 && v1 > v0)) throw std::invalid_argument("delaunay_rectangle: empty rectangle");
  if (!(size_bound > 0)) throw std::invalid_argument("delaunay_rectangle: the size bound must be positive");
  Cdt cdt;
  const Cdt::Vertex_handle c[4] = {cdt.insert(Cdt::Point(u0, v0)), cdt.insert(Cdt::Point(u1, v0)),
                                   cdt.insert(Cdt::Point(u1, v1)), cdt.insert(Cdt::Point(u0, v1))};
  for (int k = 0; k < 4; ++k) cdt.insert_constraint(c[k], c[(k + 1) % 4]);
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, size_bound));
  TriMesh mesh;
  std::unordered_map<Cdt::Vertex_handle, index_t> ids;
  const auto id = [&](Cdt::Vertex_handle v) {
    auto [it, inserted] = ids.try_emplace(v, static_cast<index_t>(mesh.num_vertices()));
    if (inserted) mesh.positions.insert(mesh.positions.end(), {v->point().x(), v->point().y(), 0.0});
    return it->second;
  };
  // Vertices numbered in the order the faces meet them: the same on every run.
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    for (int k = 0; k < 3; ++k) mesh.triangles.push_back(id(f->vertex(k)));  // CGAL's faces are counter-clockwise
  }
  if (mesh.triangles.empty()) throw std::runtime_error("delaunay_rectangle: no triangle was produced");
  return mesh;
}

}  // namespace jetridge::detail

#else  // built without CGAL

namespace jetridge::detail {

TriMesh surface_mesher_soup(const ImplicitSurface&, const double[3], double, const SurfaceMesherCriteria&) {
  throw std::runtime_error("jetridge was built without CGAL: the surface mesher (blend of ellipsoids) is unavailable");
}

TriMesh delaunay_rectangle(double, double, double, double, double) {
  throw std::runtime_error("jetridge was built without CGAL: the Delaunay refinement (irregular meshes) is unavailable");
}

}  // namespace jetridge::detail

#endif
