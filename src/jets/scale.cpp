// The automatic scale (scale.hpp): noise measured from the fit residual on
// sampled vertices, the largest radius whose residual is that of the noise, and
// the spread that noise alone gives the Monge coefficients at that radius.
#include <jetridge/neighborhood.hpp>
#include <jetridge/scale.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace jetridge {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Vertices spread over the numbering (a mesh's numbering follows its surface
// well enough for a median), skipping isolated ones.
std::vector<index_t> sample_vertices(const Csr& adjacency, int samples) {
  const std::size_t nv = adjacency.size();
  std::vector<index_t> out;
  if (nv == 0 || samples <= 0) return out;
  const std::size_t stride = std::max<std::size_t>(1, nv / static_cast<std::size_t>(samples));
  for (std::size_t v = stride / 2; v < nv && out.size() < static_cast<std::size_t>(samples); v += stride)
    if (adjacency.offsets[v + 1] > adjacency.offsets[v]) out.push_back(static_cast<index_t>(v));
  return out;
}

// sqrt(RSS / (N - m)) of the jet at the points (world coordinates).
double residual(const Jet& jet, std::span<const double> points) {
  const std::size_t n = points.size() / 3;
  const int m = jet_size(jet.degree);
  if (n <= static_cast<std::size_t>(m)) return nan;
  const double* E = jet.frame;
  const double* p0 = points.data();
  double rss = 0;
  double pw[max_jet_degree + 1][max_jet_degree + 1];  // x^a, y^b
  for (std::size_t i = 0; i < n; ++i) {
    const double d[3] = {points[3 * i] - p0[0], points[3 * i + 1] - p0[1], points[3 * i + 2] - p0[2]};
    const double x = E[0] * d[0] + E[1] * d[1] + E[2] * d[2];
    const double y = E[3] * d[0] + E[4] * d[1] + E[5] * d[2];
    const double z = E[6] * d[0] + E[7] * d[1] + E[8] * d[2];
    pw[0][0] = pw[1][0] = 1;
    for (int k = 1; k <= jet.degree; ++k) pw[0][k] = pw[0][k - 1] * x, pw[1][k] = pw[1][k - 1] * y;
    double J = 0;
    // Monomials by total degree, then decreasing power of x (eq. 4.8).
    for (int deg = 0, col = 0; deg <= jet.degree; ++deg)
      for (int j = 0; j <= deg; ++j, ++col) J += jet.coefficients[col] * pw[0][deg - j] * pw[1][j];
    rss += (z - J) * (z - J);
  }
  return std::sqrt(rss / static_cast<double>(n - static_cast<std::size_t>(m)));
}

// The noise level read off the samples' residuals at one radius: their lower
// quartile, where smooth parts of the surface are (sharp edges and fine detail
// only raise the upper residuals), divided by what the quartile of
// sqrt(chi^2_d / d) is for pure noise (Wilson–Hilferty), d = N - m the
// median degrees of freedom: an unbiased sigma for homogeneous noise.
double noise_level(std::vector<double> residuals, const std::vector<double>& points, int m) {
  std::vector<double> n = points;
  std::erase_if(residuals, [](double x) { return !std::isfinite(x); });
  std::erase_if(n, [](double x) { return !std::isfinite(x); });
  if (residuals.empty() || n.empty()) return nan;
  const std::size_t k = residuals.size() / 4;
  std::nth_element(residuals.begin(), residuals.begin() + static_cast<std::ptrdiff_t>(k), residuals.end());
  std::nth_element(n.begin(), n.begin() + static_cast<std::ptrdiff_t>(n.size() / 2), n.end());
  const double d = std::max(1.0, n[n.size() / 2] - m);
  const double z = -0.6745, a = 2 / (9 * d);
  const double ratio = std::pow(std::max(1e-3, 1 - a + z * std::sqrt(a)), 1.5);  // sqrt of (chi^2_d quartile / d)
  return residuals[k] / ratio;
}

double median(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return nan;
  const std::size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

void measure_noise_spread(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, double radius,
                          double noise, int samples, int threads, ScaleChoice& choice) {
  const std::vector<index_t> chosen = sample_vertices(adjacency, samples);
  measure_noise_spread(mesh, adjacency, jet, radius, noise, chosen, chosen, threads, choice);
}

void measure_noise_spread(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, double radius,
                          double noise, std::span<const index_t> chosen, std::span<const index_t> labels, int threads,
                          ScaleChoice& choice) {
  const std::size_t ns = chosen.size();
  std::vector<double> gap(ns, nan), b(2 * ns, nan), mean(ns, nan), count(ns, nan);
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  const NeighborhoodRule rule{NeighborhoodRule::Kind::radius, 0, 0, radius};
  JetOptions pure = jet;
  pure.frame = FitFrame::pca;
#pragma omp parallel num_threads(nt)
  {
    RingCollector rings(mesh.num_vertices());
    JetFitter fitter(jet), noise_fitter(pure);
    std::vector<index_t> nb;
    std::vector<double> pts, fake;
    Jet j;
    MongeForm f;
#pragma omp for schedule(dynamic, 16)
    for (std::size_t s = 0; s < ns; ++s) {
      rings.collect(adjacency, mesh.positions, chosen[s], rule, nb);
      pts.resize(3 * nb.size());
      for (std::size_t i = 0; i < nb.size(); ++i)
        for (int k = 0; k < 3; ++k) pts[3 * i + k] = mesh.positions[3 * static_cast<std::size_t>(nb[i]) + k];
      count[s] = static_cast<double>(nb.size());
      if (nb.size() < static_cast<std::size_t>(jet_size(jet.degree))) continue;
      if (!fitter.fit_jet(pts, jet.degree, j)) continue;
      // The same (x, y), heights of pure noise: what the fit makes of noise alone.
      std::mt19937_64 rng(0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(labels[s]));
      std::normal_distribution<double> normal(0.0, noise);
      fake.resize(pts.size());
      const double* E = j.frame;
      for (std::size_t i = 0; i < nb.size(); ++i) {
        const double d[3] = {pts[3 * i] - pts[0], pts[3 * i + 1] - pts[1], pts[3 * i + 2] - pts[2]};
        fake[3 * i] = E[0] * d[0] + E[1] * d[1] + E[2] * d[2];
        fake[3 * i + 1] = E[3] * d[0] + E[4] * d[1] + E[5] * d[2];
        fake[3 * i + 2] = i == 0 ? 0.0 : normal(rng);
      }
      const double up[3] = {0, 0, 1};
      noise_fitter.fit(fake, up, f);
      if (f.flags & monge_flag::failed) continue;
      gap[s] = f.k1 - f.k2;
      mean[s] = std::abs(f.k1 + f.k2) / 2;
      b[2 * s] = std::abs(f.b[0]);
      b[2 * s + 1] = std::abs(f.b[3]);
    }
  }
  choice.gap_noise_median = median(gap);
  // k1 - k2 of pure noise is the norm of a 2D Gaussian (the traceless part of the
  // shape operator): a Rayleigh law, whose 99% point is 2.58 times its median.
  // From the median, so that a few ill-conditioned samples (boundaries) do not rule it.
  choice.gap_noise_q99 = 2.5758 * choice.gap_noise_median;
  choice.b_noise_median = median(b);
  choice.b_noise_q99 = 2.5758 / 0.6745 * choice.b_noise_median;  // |b| of a centred normal: 99% two-sided
  choice.curvature_noise = median(mean);
  double sum = 0;
  int used = 0;
  for (double c : count)
    if (std::isfinite(c)) sum += c, ++used;
  choice.mean_points = used ? sum / used : 0;
}

ScaleChoice choose_scale(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet,
                         const ScaleOptions& options) {
  const std::vector<index_t> chosen = sample_vertices(adjacency, options.samples);
  return choose_scale(mesh, adjacency, jet, options, chosen, chosen, mean_edge_length(adjacency, mesh.positions));
}

std::vector<index_t> scale_samples(const Csr& adjacency, int samples) { return sample_vertices(adjacency, samples); }

ScaleChoice choose_scale(const MeshView& mesh, const Csr& adjacency, const JetOptions& jet, const ScaleOptions& options,
                         std::span<const index_t> chosen, std::span<const index_t> labels, double mean_edge) {
  ScaleChoice c;
  c.mean_edge = mean_edge;
  c.samples = static_cast<int>(chosen.size());
  if (chosen.empty() || !(c.mean_edge > 0)) return c;
  const int degree = std::clamp(jet.degree, 1, max_jet_degree);
  const int m = jet_size(degree);
  const int nt = options.threads > 0 ? options.threads : omp_get_max_threads();

  std::vector<double> radii;
  for (double r = 1.0; r <= options.max_radius * (1 + 1e-9); r *= options.growth) radii.push_back(r * c.mean_edge);
  const std::size_t ns = chosen.size(), nr = radii.size();
  // Radius by radius, all samples at once, stopping at the first radius whose
  // median residual is no longer that of the noise.
  std::vector<double> col(ns), ncol(ns);
  std::size_t first = nr, pick = nr;
  for (std::size_t k = 0; k < nr; ++k) {
    const NeighborhoodRule rule{NeighborhoodRule::Kind::radius, 0, 0, radii[k]};
#pragma omp parallel num_threads(nt)
    {
      RingCollector rings(mesh.num_vertices());
      JetFitter fitter(jet);
      std::vector<index_t> nb;
      std::vector<double> pts;
      Jet j;
#pragma omp for schedule(dynamic, 8)
      for (std::size_t s = 0; s < ns; ++s) {
        col[s] = nan;
        rings.collect(adjacency, mesh.positions, chosen[s], rule, nb);
        ncol[s] = static_cast<double>(nb.size());
        // Enough points for the residual to mean something.
        if (nb.size() < static_cast<std::size_t>(m + m / 2)) continue;
        pts.resize(3 * nb.size());
        for (std::size_t i = 0; i < nb.size(); ++i)
          for (int q = 0; q < 3; ++q) pts[3 * i + q] = mesh.positions[3 * static_cast<std::size_t>(nb[i]) + q];
        if (fitter.fit_jet(pts, degree, j)) col[s] = residual(j, pts);
      }
    }
    std::size_t valid = 0;
    for (std::size_t s = 0; s < ns; ++s) valid += std::isfinite(col[s]);
    c.curve.push_back({radii[k], noise_level(col, ncol, m), median(ncol)});
    if (first == nr) {
      // The noise is read at the first radius where most samples have a residual.
      if (2 * valid > ns) first = pick = k, c.noise = c.curve[k].residual;
      continue;
    }
    if (c.noise < options.negligible * c.mean_edge) break;  // exact data: the default rule
    if (!(c.curve[k].residual <= (1 + options.tolerance) * c.noise)) break;
    pick = k;
  }
  if (first == nr) return c;
  if (c.noise < options.negligible * c.mean_edge) {
    c.negligible = true;
    return c;
  }
  c.at_max = pick + 1 == nr;
  c.radius = c.curve[pick].radius;
  measure_noise_spread(mesh, adjacency, jet, c.radius, c.noise, chosen, labels, nt, c);
  return c;
}

}  // namespace jetridge
