// Homogeneous bivariate polynomials of degree <= 4 — the arithmetic of the
// Monge form. A degree-d form holds d+1 coefficients of X^d, X^(d-1) Y, ..., Y^d
// (the jets' order within a degree).
#pragma once

namespace jetridge::detail {

struct Form {
  double c[5] = {};
};

// r = a * b for forms of degrees da, db (da + db <= 4).
inline Form mul(const Form& a, int da, const Form& b, int db) {
  Form r;
  for (int i = 0; i <= da; ++i)
    for (int j = 0; j <= db; ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}
inline void axpy(double s, const Form& a, int d, Form& r) {
  for (int i = 0; i <= d; ++i) r.c[i] += s * a.c[i];
}

// The monomials x^i y^j (i + j <= deg) of two linear forms x = lx(X, Y), y = ly(X, Y),
// as forms in X, Y: pow[i][j] has degree i + j.
struct LinearPowers {
  Form p[5][5];
  LinearPowers(const Form& lx, const Form& ly, int deg) {
    p[0][0].c[0] = 1;
    for (int d = 1; d <= deg; ++d)
      for (int j = 0; j <= d; ++j) {
        const int i = d - j;
        p[i][j] = i > 0 ? mul(p[i - 1][j], d - 1, lx, 1) : mul(p[i][j - 1], d - 1, ly, 1);
      }
  }
};

// The form sum_j a[j] x^(d-j) y^j of degree d composed with the linear forms.
inline Form compose(const double* a, int d, const LinearPowers& pw) {
  Form r;
  for (int j = 0; j <= d; ++j) axpy(a[j], pw.p[d - j][j], d, r);
  return r;
}

}  // namespace jetridge::detail
