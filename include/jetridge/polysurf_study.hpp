// jetridge/polysurf_study.hpp — the study points of the ridge curve P = 0 (Pouget's thesis
// §7.3.2, §7.7.3, Def. 17, Table 7.1), exactly, each system localized by the earlier ones:
//   S_u  umbilics            {A - D = B = C = 0}                       (polysurf_umbilics.hpp)
//   S_p  purple points       {a = b = a' = b' = 0} minus the umbilics
//   S_c  critical points     {P = P_u = 0} minus the umbilics and the purple points
//        (horizontal tangent: the study fibres are the lines v = const, as in the thesis)
//   S_b  border points       P(u0, v) = 0 and P(u1, v) = 0 (left and right sides)
// Counts are of distinct solutions (complex, real, real in the closed domain), as in
// Table 7.1 (see docs/topology.md).
//
// Method (docs/topology.md): u is eliminated from pairs of the system's polynomials by
// subresultants computed modulo primes with certified degree and size bounds
// (src/polysurf/bivariate_solve.hpp). For a pair (F, G) with coprime leading coefficients in
// u, the roots v0 of the square-free resultant R* where the first subresultant coefficient
// s11 does not vanish carry exactly one common point, u0 = -s10(v0) / s11(v0). The other
// polynomials of the system are imposed, and the earlier systems' points removed, by exact
// gcds of univariate polynomials in v (coincidence of two pairs' parameterizations:
// s10 t11 - t10 s11). Fibres where some pair has several common points (roots of gcd(R*, s11))
// are not handled yet: StudyError says so rather than guess. No genericity is assumed
// without an exact check; every count is exact.
//
// Typical use:
//   Surface s = read_surface_file("examples/bezier44_height.surf");
//   StudyPoints st = study_points(s);   // st.S_p.complex_solutions == 749, ...
#pragma once

#include <jetridge/polysurf.hpp>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge::polysurf {

struct StudyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StudyOptions {
  Rational width{1, 1000000};  // every box at most this wide in u and in v
  bool critical = true;        // compute S_c (the largest system)
  int threads = 1;             // threads for the modular subresultants (0: all cores)
  // Stop cleanly at the first stage boundary after this time: the systems computed so far keep
  // computed = true, the others false, and StudyPoints::stopped says where it stopped.
  // Checked inside every stage's inner loops (subresultants, real roots, fibres, boxes).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  // The memory limit in bytes (0: none): each large step's estimate (degrees x coefficient
  // bits) is checked against it before it starts, and the resident size while it runs; a step
  // that would not fit stops the computation like the deadline (stopped_by_memory).
  double memory_bytes = 0;
  std::function<void(std::string_view step)> progress;
};

struct StudyPoint {
  Box box;       // closed: exactly one solution of the system in it
  int kind = 0;  // S_u: 3 or 1 (ridges; 0 undecided); S_p: sign of delta(P2) (+1 expected;
                 // 0 undecided); S_c: sign of P_v (nonzero expected: 0 would be a singular point
                 // of P neither umbilic nor purple); S_b: 0 for the side u = u0, 1 for u = u1
  // A box of this point at most `width` wide in u and v (Umbilic::refine); empty when not
  // available (S_b, or points given by hand).
  std::function<Box(const Rational& width)> refine = nullptr;
};

struct StudySystem {
  long complex_solutions = 0, real_solutions = 0, in_domain = 0;
  long on_sides = 0;               // real ones exactly on a side u = u0, u1 (border points, in S_b)
  long complex_before_localization = 0;  // S_p, S_c: before the earlier systems' points are removed
  std::vector<StudyPoint> points;  // the in-domain real ones, by increasing v
  std::string method;
  double seconds = 0;
  bool computed = false;
};

struct StudyPoints {
  StudySystem S_u, S_p, S_c, S_b;
  double ridge_seconds = 0;  // computing P, a, b, a', b'
  // Empty when complete; else why and where it stopped ("time limit reached during S_c: ...",
  // "memory limit of 1 GB reached during ..."), the step, and which limit.
  std::string stopped, stopped_stage;
  bool stopped_by_memory = false;
};

// Throws StudyError (a fibre configuration not handled yet, or a non-generic system),
// UmbilicError, SurfaceError.
StudyPoints study_points(const Surface& surface, const StudyOptions& options = {});

}  // namespace jetridge::polysurf
