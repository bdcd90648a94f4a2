// jetridge/polysurf_parse.hpp — polynomial parametric surfaces and their text format.
//
// A surface file has one statement per line; '#' starts a comment.
//   domain U0 U1 V0 V1        the study domain [U0,U1] x [V0,V1] (integers, decimals, fractions;
//                             read exactly: 0.15 is 3/20); required except for bezier ([0,1]^2)
//   height <poly>             Phi(u,v) = (u, v, h(u,v))
//   x <poly> / y <poly> / z <poly>   a general parameterization, all three required
//   bezier M N                a Bezier patch of degree M in u and N in v, followed by its
//                             (M+1)(N+1) control points "X Y Z", row by row: row l = 0..N (v index)
//                             holds the points k = 0..M (u index); a line may hold several points,
//                             written bare or as [X, Y, Z]. Phi = sum B_k^M(u) B_l^N(v) P_kl.
// Polynomials: + - * / ^ (also **) and parentheses, integers, decimals, fractions a/b, 1.5e-3,
// variables u and v, unary minus. '/' divides by a nonzero constant only; exponents are
// non-negative integers. Every error names the line and column (ParseError).
// Limits (ParseError beyond them): total degree ParseOptions::max_degree (30) for every component and
// intermediate result, coefficients of 10^4 bits, 200 nested parentheses or signs, number literals of
// 1000 characters with decimal exponents up to 1000.
#pragma once

#include <jetridge/polysurf_poly.hpp>

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge::polysurf {

struct Domain {
  Rational u0{0}, u1{1}, v0{0}, v1{1};
};

enum class SurfaceKind { height, parametric, bezier };

struct Surface {
  SurfaceKind kind = SurfaceKind::height;
  Domain domain;
  // Phi(u, v) = (x, y, z), exact. For a height function x = u, y = v and z = h.
  QPoly x, y, z;
  // Bezier input only (x, y, z are then its power-basis expansion).
  int bezier_m = 0, bezier_n = 0;
  std::vector<std::array<Rational, 3>> control_points;  // row by row, (N+1) rows of M+1 points

  bool is_height() const { return kind == SurfaceKind::height; }
  long total_degree() const;  // the largest total degree of x, y, z
};

// A malformed surface: what() is one line, "SOURCE:LINE:COLUMN: message".
struct ParseError : std::runtime_error {
  ParseError(const std::string& source, int line, int column, const std::string& message);
  std::string source;
  int line, column;
  std::string message;  // without the position
};

struct ParseOptions {
  // Largest total degree accepted for x, y, z (and any intermediate result), and for bezier
  // M + N. The ridge polynomial grows like 15d (height) or 33d (general) in total degree and
  // its computation time like a high power of d; see docs/benchmarks.md.
  int max_degree = 30;
};

Surface parse_surface(std::string_view text, const std::string& source = "<input>", const ParseOptions& options = {});
// Reads and parses a file; an unreadable file throws std::runtime_error naming it.
Surface read_surface_file(const std::string& path, const ParseOptions& options = {});

// Doubts about a parametrization that the parser accepts: points of the closed domain where it
// is singular (Phi_u x Phi_v = 0, no tangent plane: `x u^2` at u = 0). Each warning is certain
// (an exact zero at a rational point, or a sign change of a common factor of the normal's
// components, which then vanishes on a curve through the domain); a singular point that is
// isolated and off the 17 x 17 grid of rational sample points is not seen. Empty when none found,
// and for a parametrization singular everywhere, which the computations refuse (det I = 0).
std::vector<std::string> parametrization_warnings(const Surface& surface);

// Programmatic construction (no degree cap).
Surface height_surface(const QPoly& h, const Domain& domain = {});
Surface parametric_surface(const QPoly& x, const QPoly& y, const QPoly& z, const Domain& domain = {});
Surface bezier_surface(int m, int n, const std::vector<std::array<Rational, 3>>& control_points,
                       const Domain& domain = {});

}  // namespace jetridge::polysurf
