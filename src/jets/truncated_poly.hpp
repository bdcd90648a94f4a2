// Bivariate polynomials truncated at total degree 4 — the arithmetic of the
// Monge form (monomials ordered as the jets: 1, X, Y, X^2, XY, Y^2, X^3, ...).
#pragma once

namespace jetridge::detail {

constexpr int poly_max_degree = 4;
constexpr int poly_size = 15;
constexpr int mono(int i, int j) { return (i + j) * (i + j + 1) / 2 + j; }  // index of X^i Y^j

struct Poly4 {
  double c[poly_size] = {};
};

// r = a * b truncated at degree `deg`, where a has no terms below degree va and b none below vb.
inline void mul(const Poly4& a, int va, const Poly4& b, int vb, int deg, Poly4& r) {
  for (double& x : r.c) x = 0;
  for (int da = va; da <= deg - vb; ++da)
    for (int db = vb; db <= deg - da; ++db)
      for (int ja = 0; ja <= da; ++ja) {
        const double ca = a.c[mono(da - ja, ja)];
        if (ca == 0) continue;
        for (int jb = 0; jb <= db; ++jb) r.c[mono(da - ja + db - jb, ja + jb)] += ca * b.c[mono(db - jb, jb)];
      }
}

}  // namespace jetridge::detail
