// Micro-benchmark of one jet fit (JetFitter::fit): instruction counts under
// callgrind and wall time per fit, on sampled neighbourhoods of a smooth patch.
// Not a CMake target (bench/CMakeLists.txt builds jet_bench); build it against
// a library configured with -DJETRIDGE_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v3
// (valgrind does not run AVX-512), e.g.
//   g++ -std=c++20 -O3 -fno-math-errno -march=x86-64-v3 -Iinclude -I/usr/include/eigen3
//       bench/fit_microbench.cpp build-v3/libjetridge.a -fopenmp -o fit_microbench
//   fit_microbench N degree [fits]          wall time per fit (min over repeats)
//   valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no
//       fit_microbench N degree 64 count    instructions of exactly `fits` fits (totals / fits)
#include <jetridge/jet_fitting.hpp>

#include <valgrind/callgrind.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

using namespace jetridge;

namespace {

double height(double x, double y) {  // a smooth patch with all orders present
  return 0.45 * x * x - 0.2 * y * y + 0.3 * x * x * y - 0.1 * y * y * y + 0.05 * x * y +
         0.2 * std::sin(2 * x + y) * x * y + 0.1 * std::exp(x) * y * y * x;
}

// Neighbourhoods of `n` points (p first), in a disk of radius r, rotated arbitrarily.
std::vector<std::vector<double>> neighbourhoods(int n, int count, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<std::vector<double>> sets;
  for (int s = 0; s < count; ++s) {
    const double a = U(g) * 3, b = U(g) * 3, c = U(g) * 3;
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
                 sc = std::sin(c);
    const double R[9] = {cb * cc, -cb * sc, sb, sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb,
                         -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb};
    const double r = 0.05 + 0.1 * (U(g) + 1);
    const double t[3] = {U(g), U(g), U(g)};
    std::vector<double> pts;
    for (int i = 0; i < n; ++i) {
      double x = 0, y = 0;
      if (i > 0) do {
          x = U(g), y = U(g);
        } while (x * x + y * y > 1);
      x *= r, y *= r;
      const double q[3] = {x, y, height(x, y)};
      for (int k = 0; k < 3; ++k) pts.push_back(R[3 * k] * q[0] + R[3 * k + 1] * q[1] + R[3 * k + 2] * q[2] + t[k]);
    }
    sets.push_back(std::move(pts));
  }
  return sets;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 19;
  const int degree = argc > 2 ? std::atoi(argv[2]) : 4;
  const int fits = argc > 3 ? std::atoi(argv[3]) : 64;
  const bool count = argc > 4 && std::strcmp(argv[4], "count") == 0;
  JetOptions o;
  o.degree = degree;
  o.monge_degree = std::min(degree, 4);
  JetFitter fitter(o);
  const auto sets = neighbourhoods(n, fits, 11);
  MongeForm out{};
  double sink = 0;
  for (const auto& s : sets) fitter.fit(s, nullptr, out), sink += out.k1;  // warm: scratch sized
  if (count) {
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_TOGGLE_COLLECT;
    for (const auto& s : sets) fitter.fit(s, nullptr, out), sink += out.k1;
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("N=%d degree=%d fits=%d sink=%g degree_used=%d cond=%g\n", n, degree, fits, sink, out.degree,
                out.condition);
    return 0;
  }
  double best = 1e300;
  for (int rep = 0; rep < 30; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 20; ++k)
      for (const auto& s : sets) fitter.fit(s, nullptr, out), sink += out.k1;
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, dt / (20.0 * fits));
  }
  std::printf("N=%d degree=%d  %.3f us/fit  (cond of last %.3g, degree used %d, sink %g)\n", n, degree, best * 1e6,
              out.condition, out.degree, sink);
}
