// Phi in doubles, for drawing (polysurf_sample.hpp).
#include <jetridge/polysurf_sample.hpp>

#include <flint/fmpq.h>
#include <flint/fmpq_mpoly.h>

namespace jetridge::polysurf {

SurfaceSampler::SurfaceSampler(const Surface& surface) {
  const QPoly* comp[3] = {&surface.x, &surface.y, &surface.z};
  for (int k = 0; k < 3; ++k) {
    const QPoly& p = *comp[k];
    du_[k] = p.is_zero() ? 0 : static_cast<int>(p.degree_u());
    dv_[k] = p.is_zero() ? 0 : static_cast<int>(p.degree_v());
    c_[k].assign(static_cast<std::size_t>(du_[k] + 1) * (dv_[k] + 1), 0.0);
    fmpq_t c;
    fmpq_init(c);
    ulong e[2];
    for (slong t = 0; t < p.terms(); ++t) {
      fmpq_mpoly_get_term_coeff_fmpq(c, p.get(), t, qctx());
      fmpq_mpoly_get_term_exp_ui(e, p.get(), t, qctx());
      c_[k][e[var_u] * (dv_[k] + 1) + e[var_v]] = fmpq_get_d(c);
    }
    fmpq_clear(c);
  }
}

std::array<double, 3> SurfaceSampler::operator()(double u, double v) const {
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const int nv = dv_[k] + 1;
    double x = 0;
    for (int i = du_[k]; i >= 0; --i) {
      double row = 0;
      for (int j = dv_[k]; j >= 0; --j) row = row * v + c_[k][i * nv + j];
      x = x * u + row;
    }
    out[k] = x;
  }
  return out;
}

}  // namespace jetridge::polysurf
