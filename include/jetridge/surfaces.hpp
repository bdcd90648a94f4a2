// jetridge/surfaces.hpp — analytic test surfaces and their exact differential quantities.
//
// The thesis's test height fields (§4.7.1, eq. 3.15–3.16) with derivatives in
// closed form, and triangulated (possibly randomly perturbed) grids of them.
#pragma once

#include <jetridge/mesh.hpp>

#include <cstdint>
#include <string>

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

// The parameters (u, v) of each vertex of the last height_field_grid are its x, y.

}  // namespace jetridge
