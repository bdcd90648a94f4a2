// jetridge/polysurf_plot.hpp — the certified plot of the ridge curve P(u, v) = 0 (thesis §7.8,
// Def. 19, Fig. 7.3) on the normalized domain [0, 1]^2, coloured by a certified Sign_ridge.
//
// At resolution n, pixel (i, j) is [i/n, (i+1)/n] x [j/n, (j+1)/n] (i along u, j along v).
// For every fibre u = i/n and v = j/n (i, j = 0..n), exactly in integers:
//   1. the restriction of P to the fibre, n^deg P(i/n, v) (Horner on P's coefficients in u,
//      precomputed with the powers of n), and its square-free part (§7.5.3);
//   2. its roots in [0, 1], isolated by Descartes / VCA bisection (§7.5.2, polysurf_roots.hpp);
//   3. each root located exactly relative to the grid points k/n by the exact sign of the
//      restriction at k/n (Fig. 7.3, step 3b): a root inside the side ]k/n, (k+1)/n[ lights the
//      (one or) two pixels sharing that side; a root exactly at a grid point lights the (one, two
//      or) four pixels around that corner.
//   A fibre on which P vanishes identically is a component of P = 0: every pixel along it is lit.
// A pixel is lit iff P = 0 meets its boundary; a component of P = 0 strictly inside one pixel
// (smaller than 1/n, Def. 19's n > n') is not seen, as in the thesis.
//
// Colours (Def. 15). Each root that lights pixels gets a certified Sign_ridge, exactly: a, b, a', b'
// restricted to the fibre are integer polynomials, and the sign of each on the root's isolating
// interval is certified when it is the same, nonzero, at both ends and Descartes' test finds no
// root in between; the interval is bisected (exactly, on the square-free part) up to
// `colour_refinements` times while undecided. Roots at rational points (grid corners, bisection
// midpoints) get the exact Sign_ridge there. On P = 0, ab and a'b' never have strictly opposite
// signs, so one certified negative (positive) product makes the root blue (red). A pixel's colour
// merges the colours of all roots that lit it:
//   blue / red   every root on its boundary is certified blue / red;
//   both         each root is certified, some blue and some red (two branches, or a purple point
//                or umbilic nearby where the colour changes);
//   undecided    at least one root could not be certified (near umbilics and purple points, where
//                ab and a'b' vanish, or exact purple points on the grid).
// The merge is an OR of flags, so the result does not depend on the order of the fibres or on the
// number of threads.
#pragma once

#include <jetridge/polysurf.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace jetridge::polysurf {

enum class PixelColour : std::uint8_t { none, blue, red, both, undecided, uncoloured };
const char* to_string(PixelColour c);

struct PlotOptions {
  int resolution = 256;        // n
  int threads = 0;             // 0: all cores (OpenMP)
  int colour_refinements = 40; // bisections of an undecided root interval before "undecided"
  // Called now and then from one worker thread with the number of fibres done (of 2(n+1)).
  std::function<void(long done, long total)> progress;
};

inline constexpr int max_plot_resolution = 8192;  // flags of 64 MiB, 2(n+1) fibres

// Seconds per stage, summed over threads (CPU-like); `wall` is the elapsed time of the call.
struct PlotTimes {
  double setup = 0;        // normalization and coefficient tables (wall)
  double restriction = 0;  // P restricted to the fibres (Horner in integers)
  double square_free = 0;  // square-free part (a gcd modulo a prime, else over Z), primitive part
  double isolation = 0;    // Descartes / VCA in [0, 1]
  double location = 0;     // roots against the grid points k/n (exact signs)
  double sign_restriction = 0;  // a, b, a', b' restricted to the fibres
  double colouring = 0;         // their signs at the roots
  double wall = 0;
};

struct LitPixel {
  int i, j;
  PixelColour colour;
};

struct CertifiedPlot {
  int resolution = 0;
  int threads = 0;            // the number of threads used (PlotOptions::threads 0: all cores)
  // Per pixel i + n j: bit 0 lit, bit 1 a blue root, bit 2 a red root, bit 3 an undecided root.
  std::vector<std::uint8_t> flags;
  long fibres = 0;            // 2 (n + 1)
  long vanishing_fibres = 0;  // fibres on which P is identically zero
  long roots = 0;             // distinct roots in [0, 1] of the fibre restrictions, summed over fibres
  long grid_roots = 0;        // of which exactly at a grid point k/n (counted on each fibre)
  long descartes_tests = 0;   // nodes of all the bisection trees
  long refined_roots = 0;     // roots whose interval was bisected for the colour
  PlotTimes seconds;

  bool lit(int i, int j) const { return flags[static_cast<std::size_t>(i) + static_cast<std::size_t>(resolution) * j] & 1; }
  PixelColour colour(int i, int j) const;
  // The lit pixels in order j, then i (rows of constant v, u increasing).
  std::vector<LitPixel> lit_pixels() const;
  long count(PixelColour c) const;
};

// The polynomial q(s, t) = p(u0 + (u1 - u0) s, v0 + (v1 - v0) t) divided by its positive content
// (same signs as p on the domain), so that the domain becomes [0, 1]^2. u0 < u1, v0 < v1.
ZPoly normalize_to_unit_square(const ZPoly& p, const Domain& domain);

// The lit pixels of P = 0 on [0, 1]^2 (no colours: lit pixels are `uncoloured`). P != 0.
CertifiedPlot certified_plot(const ZPoly& P, const PlotOptions& options = {});
// The same with colours by Sign_ridge from (a, b, a', b') (any four polynomials on [0, 1]^2).
CertifiedPlot certified_plot(const ZPoly& P, const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp,
                             const PlotOptions& options = {});
// The ridge curve of a surface on its normalized domain, coloured.
CertifiedPlot certified_plot(const RidgeCurve& r, const Domain& domain, const PlotOptions& options = {});

}  // namespace jetridge::polysurf
