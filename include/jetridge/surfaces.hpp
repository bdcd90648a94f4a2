// jetridge/surfaces.hpp — analytic test surfaces and their exact differential quantities.
//
// The thesis's test height fields (§4.7.1, eq. 3.15–3.16) with derivatives in
// closed form, and triangulated (possibly randomly perturbed) grids of them;
// the closed test surfaces of §3.4.7 (ellipsoid, blend of two ellipsoids of
// eq. 3.13–3.14) and a torus, as implicit surfaces with exact derivatives, with
// their meshes.
#pragma once

#include <jetridge/mesh.hpp>

#include <array>
#include <functional>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jetridge {

// A height field z = h(u, v) with exact derivatives up to order 2.
struct HeightField {
  enum class Kind {
    exponential,  // f(u,v) = 0.1 exp(2u + v - v^2)        (§4.7.1)
    quadratic,    // g(u,v) = 4u^2 + 2v^2                  (§4.7.1)
    bezier44,     // the (4,4) Bézier height of eq. 3.15–3.16 over [0,1]^2
  };
  Kind kind;
  double value(double u, double v) const;
  // d = {h, h_u, h_v, h_uu, h_uv, h_vv}
  void derivatives(double u, double v, double d[6]) const;
  static HeightField from_name(const std::string& name);  // "exp", "poly", "bezier"
};

// Exact quantities of the graph (u, v, h(u, v)) with upward normal (-h_u, -h_v, 1)/|.|.
struct ExactQuantities {
  double n[3];
  double k1, k2;  // k1 >= k2
  double d1[3], d2[3];
};
ExactQuantities exact_quantities(const HeightField& f, double u, double v);

// A triangulated grid of (nu+1) x (nv+1) points over [u0,u1] x [v0,v1] lifted by f.
// Each grid point (u, v) is moved to (u + delta h, v + delta' h) with delta,
// delta' uniform in [0, perturbation] (the thesis uses 0.9), h the grid step;
// perturbation 0 gives the regular grid. Triangles are counter-clockwise seen
// from +z, so normals point up.
TriMesh height_field_grid(const HeightField& f, double u0, double u1, double v0, double v1, int nu, int nv,
                          double perturbation = 0.0, std::uint64_t seed = 1);
// The same grid handed over vertex by vertex, then face by face, without holding
// it (writing meshes larger than memory).
void height_field_grid_stream(const HeightField& f, double u0, double u1, double v0, double v1, int nu, int nv,
                              double perturbation, std::uint64_t seed,
                              const std::function<void(const double* xyz)>& vertex,
                              const std::function<void(const index_t* abc)>& face);

// The parameters (u, v) of each vertex of the last height_field_grid are its x, y.

// ---------------------------------------------------------------------------
// Closed surfaces {F = 0}, F < 0 inside, with exact derivatives up to order 2.

struct ImplicitDerivatives {
  double f;
  double grad[3];
  double hess[6];  // xx, xy, xz, yy, yz, zz
};

class ImplicitSurface {
 public:
  virtual ~ImplicitSurface() = default;
  virtual ImplicitDerivatives derivatives(const double p[3]) const = 0;
  virtual double value(const double p[3]) const { return derivatives(p).f; }
  // |F| / |grad F|: the distance to the surface to first order.
  double distance_estimate(const double p[3]) const;
  // Newton steps p -= F grad F / |grad F|^2 until |F|/|grad F| <= tolerance: a
  // point of the surface next to p (the foot along the gradient, not exactly
  // the nearest point). False when it does not converge in max_steps.
  bool project(double p[3], double tolerance = 1e-14, int max_steps = 50) const;
  // Exact outward normal grad F / |grad F|, principal curvatures and directions
  // at p (a point of the surface), with the signs of docs/conventions.md: a
  // sphere of radius R has k1 = k2 = -1/R; (d1, d2, n) direct, largest
  // component of d1 positive. At an umbilic d1, d2 are any tangent frame.
  ExactQuantities exact_quantities(const double p[3]) const;
};

// x^2/a^2 + y^2/b^2 + z^2/c^2 - 1, semi-axes a, b, c > 0 along x, y, z; the
// thesis's ellipsoid with three distinct axes (Figs. 3.14-3.15) by default.
class Ellipsoid final : public ImplicitSurface {
 public:
  explicit Ellipsoid(double a = 1, double b = 0.8, double c = 0.6);
  ImplicitDerivatives derivatives(const double p[3]) const override;
  double value(const double p[3]) const override;
  // The umbilics, in closed form: with A > B > C the longest, middle and
  // shortest semi-axes, the four points of the plane of the longest and
  // shortest axes at (+-A sqrt((A^2-B^2)/(A^2-C^2)), +-C sqrt((B^2-C^2)/(A^2-C^2))),
  // all of index +1/2 (for a > b > c: the xz-plane). A spheroid has its two
  // poles. Throws std::invalid_argument for a sphere (every point is umbilic).
  std::vector<std::array<double, 3>> umbilics() const;
  double a, b, c;
};

// The torus of axis z, centre circle of radius R in the plane z = 0, tube of
// radius r, 0 < r < R; F = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2). No umbilics
// (Euler characteristic 0): k1 = -cos t / (R + r cos t) along the parallels,
// k2 = -1/r along the meridians, t the angle around the tube (t = 0 outside).
class Torus final : public ImplicitSurface {
 public:
  explicit Torus(double R = 1, double r = 0.4);
  ImplicitDerivatives derivatives(const double p[3]) const override;
  // The point of parameters phi (around the z axis) and t (around the tube).
  std::array<double, 3> point(double phi, double t) const;
  // Closed-form quantities at the point of parameters (phi, t), for checking
  // the implicit ones: n = (cos t cos phi, cos t sin phi, sin t).
  ExactQuantities exact_quantities_at(double phi, double t) const;
  double R, r;
};

// The implicit blend of two ellipsoids of eq. 3.13-3.14 (Fig. 3.16):
// F = 1 - exp(-alpha (q1 - 1)) - exp(-alpha (q2 - 1)), q_k = sum_i ((x_i - o_ki) / s_ki)^2,
// with alpha = 0.7, ellipsoid 1 centred at 0 with semi-axes (0.15, 0.25, 0.35)
// and ellipsoid 2 centred at (0.25, 0.1, 0.1) with semi-axes (0.1, 0.2, 0.3).
// The thesis reports six umbilics of index +1/2 and two of index -1/2, which
// find_umbilics confirms (tests/surfaces/test_implicit_surfaces.cpp).
class EllipsoidBlend final : public ImplicitSurface {
 public:
  EllipsoidBlend();
  ImplicitDerivatives derivatives(const double p[3]) const override;
  double value(const double p[3]) const override;
  // A ball containing the surface, centred at a point inside (F < 0 there):
  // on the surface some exp term is >= 1/2, so q_k <= 1 + ln 2 / alpha.
  void bounding_ball(double center[3], double& radius) const;
  double alpha;
  double center[2][3];
  double axes[2][3];
};

// A good triangulation of the ellipsoid: the geodesic icosahedron of frequency
// n (each edge of the icosahedron cut in n, V = 10 n^2 + 2, F = 20 n^2) mapped
// to the ellipsoid by scaling the axes, then relaxed on the surface by
// `relax_steps` steps (-1: 8 n, where it has converged) of springs of equal
// rest length, each followed by a projection onto the ellipsoid, so the
// stretched triangles become near-equilateral and of near-equal size (axes 1,
// 0.8, 0.6: smallest angle 36 -> 47 degrees, longest/shortest edge 2.3 -> 1.55).
// Every vertex is on the ellipsoid to rounding; faces are counter-clockwise
// seen from outside; the mesh has the ellipsoid's three mirror symmetries.
TriMesh ellipsoid_mesh(const Ellipsoid& e, int frequency, int relax_steps = -1);
// The frequency whose 10 n^2 + 2 vertices are nearest to `vertices` (at least 1).
int ellipsoid_frequency(std::size_t vertices);

// The torus sampled on a regular grid of its parameters: `tube` rings of
// constant t (even, >= 4) of `around` points in phi (>= 3), every other ring
// shifted by half a step so the triangles are isosceles; V = around * tube,
// F = 2 V. Outward faces, vertices on the torus to rounding.
TriMesh torus_mesh(const Torus& torus, int around, int tube);
// (around, tube) with about `vertices` vertices and near-equilateral triangles
// at the middle of the tube: tube r / (2 pi tube) = sqrt(3)/2 * 2 pi R / around.
std::array<int, 2> torus_resolution(const Torus& torus, std::size_t vertices);

// Criteria of CGAL's Surface_mesher (Boissonnat-Oudot), CGAL's names:
// Surface_mesh_default_criteria_3(angle, radius, distance). Radius and
// distance are lengths in the surface's units: blend_criteria gives the
// blend's.
struct SurfaceMesherCriteria {
  double angle = 30;        // lower bound on the angles of the facets, degrees (<= 30 to terminate)
  double radius = 0.01;     // upper bound on the radii of the surface Delaunay balls
  double distance = 0.001;  // upper bound on the distance between a facet's circumcentre and its ball's centre
  double error_bound = 1e-7;  // precision of the surface intersections, relative to the bounding radius
  std::uint64_t seed = 1;     // CGAL's random initial points, for a reproducible mesh
};

// Meshes {F = 0} inside the ball (center, radius) with CGAL's Surface_mesher
// (make_surface_mesh with Manifold_tag). The centre must be inside (F < 0).
// Then every vertex is moved onto the surface by Newton steps, and the faces
// are oriented consistently and outward (positive signed volume per
// component). Throws std::runtime_error when the result is not a closed
// 2-manifold. The only code of the library that uses CGAL
// (src/surfaces/blend_mesher.cpp).
TriMesh mesh_implicit_surface(const ImplicitSurface& surface, const double center[3], double radius,
                              const SurfaceMesherCriteria& criteria);

// Criteria giving about `vertices` vertices on the blend of two ellipsoids
// (radius bound 0.0045 sqrt(40000 / vertices), from a measured density;
// distance bound radius / 10; angle 30): 40000 gives 39708 vertices.
SurfaceMesherCriteria blend_criteria(std::size_t vertices = 40000);
TriMesh blend_mesh(const EllipsoidBlend& blend, const SurfaceMesherCriteria& criteria);

// ---------------------------------------------------------------------------
// Imperfect meshes: irregular vertices and noise, as scans have them.


// Exact unit normals at the vertices of a mesh of the surface, 3 per vertex:
// for a height field at the vertex's (x, y) (upward, as exact_quantities);
// for an implicit surface at the foot of the vertex on the surface (Newton
// steps along the gradient from a copy of it; outward). Throws
// std::runtime_error when a vertex cannot be projected.
std::vector<double> exact_normals(const HeightField& f, const MeshView& mesh);
std::vector<double> exact_normals(const ImplicitSurface& surface, const MeshView& mesh);

// Gaussian noise along given normals, as a scanner's depth noise: every vertex p
// becomes p + s n, s of mean 0 and standard deviation sigma_relative times the
// mean edge length of the mesh before the move, independent per vertex. The
// draws are a function of `seed` alone (Box-Muller on a 64-bit Mersenne
// twister, the same numbers on every platform). `normals` holds 3 per vertex,
// unit length. Returns the offsets s, one per vertex, in model units.
// sigma_relative 0 leaves the mesh as it is. Throws std::invalid_argument on a
// negative or non-finite sigma or a normals array of the wrong size.
std::vector<double> perturb_along_normals(TriMesh& mesh, std::span<const double> normals, double sigma_relative,
                                          std::uint64_t seed = 1);

// An irregular mesh of {F = 0} by Delaunay refinement: CGAL's Surface_mesher
// (Boissonnat-Oudot, angle bound 30 degrees, distance bound radius / 10) with
// the radius bound set for about `vertices` vertices (within 4 % after a
// coarse run and up to three corrections of the bound), and CGAL's default
// error bound 1e-3 (relative to the bounding ball's radius) for the surface
// intersections. The vertices stay where the mesher put them, off the surface
// by a few % of an edge, as in a scan (mesh_implicit_surface moves them onto
// it). Closed 2-manifold, faces oriented outward. The ball (center, radius)
// contains the surface, its centre inside (F < 0). Same seed, same mesh.
TriMesh irregular_implicit_mesh(const ImplicitSurface& surface, const double center[3], double radius,
                                std::size_t vertices, std::uint64_t seed = 1, double error_bound = 1e-3);
// The same for the ellipsoid (ball of radius 1.05 max(a, b, c) at the origin)
// and for the blend (its bounding_ball).
TriMesh irregular_ellipsoid_mesh(const Ellipsoid& e, std::size_t vertices, std::uint64_t seed = 1);
TriMesh irregular_blend_mesh(const EllipsoidBlend& blend, std::size_t vertices, std::uint64_t seed = 1);

// An irregular mesh of a height field: CGAL's 2D Delaunay refinement
// (Delaunay_mesher_2, smallest angle about 20.7 degrees) of [u0,u1] x [v0,v1]
// with the edge bound set for about `vertices` vertices, lifted onto the
// graph (x, y, f(x, y)); vertices on the surface to rounding, triangles
// counter-clockwise seen from +z (normals up), as height_field_grid's.
TriMesh irregular_height_field_mesh(const HeightField& f, double u0, double u1, double v0, double v1,
                                    std::size_t vertices);

// An umbilic of an implicit surface: position, index of the principal
// foliation (+1/2 or -1/2; a lemon or monstar is +1/2, a star -1/2) and the
// common curvature k1 = k2.
struct ImplicitUmbilic {
  std::array<double, 3> position;
  double index;
  double k;
};

// The generic umbilics of an implicit surface, found to rounding (|k1 - k2| <
// 1e-11 |k|) by Newton's method on the traceless part of the shape operator,
// started at each vertex of `mesh` (a mesh of the surface) where the exact
// k1 - k2 is a local minimum over the 1-ring; duplicates (closer than half a
// mean edge) merged. The index is the sign of that map's Jacobian over 2. An
// umbilic closer to another than about an edge may be missed: use a fine
// enough mesh. Sorted by position.
std::vector<ImplicitUmbilic> find_umbilics(const ImplicitSurface& surface, const TriMesh& mesh);

// Consistent outward orientation of a closed triangle mesh in place: faces of
// each connected component flipped to agree with one face across every edge,
// then the component reversed if its signed volume is negative. Throws
// std::runtime_error on an edge not shared by exactly two faces, or on a
// non-orientable component.
void orient_outward(TriMesh& mesh);

// ---------------------------------------------------------------------------
// Random samples of the test surfaces, without a mesh: point clouds whose
// points are independent and area-uniform, from a seeded generator (the same
// seed gives the same cloud). With `normals`, each point carries its exact
// unit normal (outward; upward for a height field), otherwise none.

// On the ellipsoid: a uniform point of the unit sphere scaled by the axes,
// kept with probability proportional to the ellipsoid's area element there.
PointCloud sample_ellipsoid(const Ellipsoid& e, std::size_t points, std::uint64_t seed = 1, bool normals = false);
// On the graph of f over [u0,u1] x [v0,v1]: (u, v) uniform, kept with
// probability proportional to sqrt(1 + h_u^2 + h_v^2).
PointCloud sample_height_field(const HeightField& f, double u0, double u1, double v0, double v1, std::size_t points,
                               std::uint64_t seed = 1, bool normals = false);
// On an implicit surface through a mesh of it: area-uniform on the triangles,
// then each point moved onto the surface by `project` (uniform up to the
// mesh's distance to the surface, second order in its edge length).
PointCloud sample_implicit(const ImplicitSurface& surface, const TriMesh& mesh, std::size_t points,
                           std::uint64_t seed = 1, bool normals = false);

}  // namespace jetridge
