// jetridge/polysurf_sample.hpp — a polynomial surface evaluated in doubles, for drawing only
// (the viewer's mesh of Phi over the domain and the certified graph lifted onto it). Nothing
// certified is computed from these values.
#pragma once

#include <jetridge/polysurf_parse.hpp>

#include <array>
#include <vector>

namespace jetridge::polysurf {

class SurfaceSampler {
 public:
  // Phi's coefficients rounded to the nearest doubles once.
  explicit SurfaceSampler(const Surface& surface);
  // Phi(u, v) by Horner in u then v.
  std::array<double, 3> operator()(double u, double v) const;

 private:
  // Per component, the coefficients of u^i v^j at i * (dv + 1) + j.
  std::array<std::vector<double>, 3> c_;
  std::array<int, 3> du_{}, dv_{};
};

}  // namespace jetridge::polysurf
