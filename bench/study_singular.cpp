// study_singular: writes the exact polynomials of the study-point systems of a polynomial
// parametric surface (thesis §7.3.2, §7.7.3, Table 7.1) as a Singular-readable file, for
// bench/study_singular.sh (Singular's Gröbner bases against jetridge's subresultant route).
//
//   build/bench/study_singular [SURFACE] [-o FILE]     (default: examples/bezier44_height.surf, stdout)
//
// The file declares no ring; it is read inside `ring r = 0,(u,v),dp;` (or any ordering) with
// `execute(read("FILE"));` and defines
//   poly T = A - D; poly B; poly C;             S_u = <A - D, B, C>   (r.w: Weingarten map, eq. 6.1)
//   poly a; poly b; poly ap; poly bp;           S_p = <a, b, a', b'>  (Thm. 14, eq. 6.5)
//   poly P; poly Pu;                            S_c = <P, P_u>        (P = 0: the ridge curve)
// exactly the polynomials jetridge's study_points() and umbilics() use (ridge_curve() with the exact
// self-check; integer coefficients, positive multiples of the thesis's, same zero sets).
#include <jetridge/polysurf.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace ps = jetridge::polysurf;

namespace {
std::string singular_poly(const ps::ZPoly& p) { return p.is_zero() ? "0" : p.str(); }
}  // namespace

int main(int argc, char** argv) {
  std::string surface_path = std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44_height.surf", out_path = "-";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-o" || a == "--output") && i + 1 < argc) {
      out_path = argv[++i];
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: study_singular [SURFACE] [-o FILE]\n"
                  "Writes poly T (= A-D), B, C, a, b, ap, bp, P, Pu of SURFACE as Singular input.\n");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "study_singular: unknown option %s\n", a.c_str());
      return 2;
    } else {
      surface_path = a;
    }
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const ps::Surface surface = ps::read_surface_file(surface_path);
    const ps::RidgeCurve r = ps::ridge_curve(surface);  // exact self-check
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const struct {
      const char* name;
      ps::ZPoly p;
    } polys[] = {{"T", r.w.A_minus_D()}, {"B", r.w.B}, {"C", r.w.C}, {"a", r.a},     {"b", r.b},
                 {"ap", r.ap},           {"bp", r.bp}, {"P", r.P},   {"Pu", r.P.du()}};
    std::ofstream file;
    if (out_path != "-") {
      file.open(out_path);
      if (!file) throw std::runtime_error("cannot write " + out_path);
    }
    std::ostream& o = out_path == "-" ? std::cout : file;
    o << "// " << surface_path << ": study-point polynomials from jetridge (bench/study_singular.cpp)\n";
    for (const auto& [name, p] : polys) {
      const ps::PolyStats s = ps::stats(p);
      o << "// " << name << ": " << s.terms << " terms, total degree " << s.total_degree << " (u " << s.degree_u
        << ", v " << s.degree_v << "), coefficients up to " << s.max_coeff_digits << " digits\n";
      o << "poly " << name << " = " << singular_poly(p) << ";\n";
    }
    if (!o) throw std::runtime_error("write failed: " + out_path);
    std::fprintf(stderr, "study_singular: %s, ridge_curve %.2f s -> %s\n", surface_path.c_str(), seconds,
                 out_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study_singular: %s\n", e.what());
    return 1;
  }
  return 0;
}
