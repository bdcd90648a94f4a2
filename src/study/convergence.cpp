// The convergence study of thesis §4.7.1: jets on perturbed grids of f and g against exact values.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/study.hpp>
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>

namespace jetridge {

int fixed_h_exponent(const std::string& surface) { return surface == "poly" ? 7 : 5; }

const char* scheme_name(FitScheme scheme) { return scheme == FitScheme::interpolation ? "interp" : "approx"; }

namespace {

// Rings the default neighbourhood takes around an interior vertex of the
// triangulated grid, where every vertex has valence 6 and the first k rings
// hold 1 + 3k(k+1) vertices.
int rings_needed(const NeighborhoodRule& rule) {
  if (rule.kind == NeighborhoodRule::Kind::rings) return rule.rings;
  for (int k = 0;; ++k) {
    const int size = 1 + 3 * k * (k + 1);
    if (rule.kind == NeighborhoodRule::Kind::at_least ? size > rule.count : size >= rule.count) return k;
  }
}

// Sample points: vertices whose unperturbed grid position lies in the central
// square [-1/4, 1/4]^2 and whose neighbourhood rings stay inside the grid.
// The fixed central square keeps the averaging region the same for every h
// (errors are compared across h), and away from the boundary every fit sees a
// whole, two-sided neighbourhood, as in the thesis's "selected points".
// A coarse grid has few of them (at h = 2^-2: 9 for one ring, 1 for two), so
// a run draws its spec.samples sample vertices from as many independently
// perturbed grids as needed: with a single grid, the coarse end of each error
// line is one random configuration and the measured orders swing by +-0.5.
// Returns the grid indices j*(cells+1)+i; empty when the grid is too coarse.
std::vector<index_t> central_vertices(int cells, int rings) {
  std::vector<index_t> out;
  const double h = 1.0 / cells;
  for (int j = rings; j <= cells - rings; ++j)
    for (int i = rings; i <= cells - rings; ++i) {
      const double u = -0.5 + i * h, v = -0.5 + j * h;
      if (std::abs(u) <= 0.25 + 1e-12 && std::abs(v) <= 0.25 + 1e-12)
        out.push_back(static_cast<index_t>(j * (cells + 1) + i));
    }
  return out;
}

// A seeded random subset of `count` elements, the same on every platform
// (std::shuffle's algorithm is unspecified).
void random_subset(std::vector<index_t>& v, std::size_t count, std::uint64_t seed) {
  if (count == 0 || count >= v.size()) return;
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) std::swap(v[i], v[i + rng() % (v.size() - i)]);
  v.resize(count);
  std::sort(v.begin(), v.end());
}

// splitmix64 over the words: independent seeds for each grid and subset.
std::uint64_t mix_seed(std::uint64_t seed, std::initializer_list<std::uint64_t> words) {
  std::uint64_t z = seed;
  for (std::uint64_t w : words) {
    z += 0x9E3779B97F4A7C15ull * (w + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
  }
  return z;
}

double sin_angle(const double* a, const double* b) {
  const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / (na * nb);
}

// Mean and maximum of the finite values pushed.
struct Stat {
  double sum = 0, max = kNaN;
  std::size_t n = 0;
  void add(double x) {
    if (!std::isfinite(x)) return;
    sum += x;
    max = n == 0 ? x : std::max(max, x);
    ++n;
  }
  double mean() const { return n ? sum / n : kNaN; }
  double maximum() const { return n ? max : kNaN; }
};

// Independent perturbed grids of one (surface, h), side by side in one mesh so
// that a single estimate_mesh call fits them all in parallel (rings never
// cross from one grid to another).
struct GridStack {
  std::string surface;
  HeightField field;
  int exponent = 0;
  int cells = 0;
  std::size_t grid_vertices = 0;
  int count = 0;  // realizations
  TriMesh mesh;
  Csr adjacency;
};

GridStack make_stack(const std::string& surface, int e, int realizations, const ConvergenceSpec& spec) {
  GridStack g;
  g.surface = surface;
  g.field = HeightField::from_name(surface);
  g.exponent = e;
  g.cells = 1 << e;
  g.grid_vertices = static_cast<std::size_t>(g.cells + 1) * (g.cells + 1);
  g.count = realizations;
  for (int r = 0; r < realizations; ++r) {
    const std::uint64_t seed =
        mix_seed(spec.seed, {static_cast<std::uint64_t>(g.field.kind), static_cast<std::uint64_t>(e),
                             static_cast<std::uint64_t>(r)});
    TriMesh one = height_field_grid(g.field, -0.5, 0.5, -0.5, 0.5, g.cells, g.cells, spec.perturbation, seed);
    const auto offset = static_cast<index_t>(g.mesh.num_vertices());
    g.mesh.positions.insert(g.mesh.positions.end(), one.positions.begin(), one.positions.end());
    for (index_t t : one.triangles) g.mesh.triangles.push_back(t + offset);
  }
  g.adjacency = vertex_adjacency(g.mesh.triangles, g.mesh.num_vertices());
  return g;
}

EstimateOptions study_options(FitScheme scheme, int degree, const ConvergenceSpec& spec) {
  EstimateOptions opt;
  opt.jet.degree = degree;
  opt.jet.scheme = scheme;
  opt.jet.frame = spec.frame;
  opt.jet.monge_degree = std::min(2, degree);
  // Measure the nominal degree: no silent degree lowering on ill-conditioned
  // fits; the conditioning is reported instead (Figs. 4.14–4.17).
  opt.jet.max_condition = std::numeric_limits<double>::infinity();
  opt.threads = spec.threads;
  return opt;
}

// Realizations a run needs: enough grids for `samples` sample vertices
// (one grid when samples == 0, or when the grid has no sample vertex at all).
int realizations_needed(std::size_t per_grid, int samples) {
  if (samples <= 0 || per_grid == 0) return 1;
  return static_cast<int>((static_cast<std::size_t>(samples) + per_grid - 1) / per_grid);
}

ConvergenceRow run_one(const GridStack& g, FitScheme scheme, int degree, const ConvergenceSpec& spec) {
  ConvergenceRow row;
  row.surface = g.surface;
  row.scheme = scheme;
  row.degree = degree;
  row.h_exponent = g.exponent;
  row.h = std::ldexp(1.0, -g.exponent);

  const EstimateOptions opt = study_options(scheme, degree, spec);
  const NeighborhoodRule rule = resolved_neighborhood(opt);
  const std::vector<index_t> central = central_vertices(g.cells, rings_needed(rule));
  if (central.empty()) return row;  // the grid is too coarse for this degree
  const int used = std::min(g.count, realizations_needed(central.size(), spec.samples));
  std::vector<index_t> vertices;
  for (int r = 0; r < used; ++r)
    for (index_t v : central) vertices.push_back(static_cast<index_t>(r * g.grid_vertices) + v);
  random_subset(vertices, static_cast<std::size_t>(std::max(0, spec.samples)),
                mix_seed(spec.seed, {static_cast<std::uint64_t>(g.field.kind), static_cast<std::uint64_t>(g.exponent),
                                     static_cast<std::uint64_t>(scheme), static_cast<std::uint64_t>(degree)}));

  std::vector<MongeForm> out(vertices.size());
  estimate_mesh(view(g.mesh), g.adjacency, vertices, opt, out);

  RingCollector collector(g.mesh.num_vertices());
  std::vector<index_t> nb;
  Stat normal, kmin, kmax, cond, sigma, points;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const MongeForm& m = out[i];
    if ((m.flags & monge_flag::failed) || m.degree != degree) continue;  // not a degree-n measurement
    const double* p = &g.mesh.positions[3 * static_cast<std::size_t>(vertices[i])];
    const ExactQuantities e = exact_quantities(g.field, p[0], p[1]);
    normal.add(sin_angle(m.n, e.n));
    kmin.add(std::abs(m.k2 - e.k2) / std::abs(e.k2));
    kmax.add(std::abs(m.k1 - e.k1) / std::abs(e.k1));
    cond.add(m.condition);
    sigma.add(m.sigma_min);
    collector.collect(g.adjacency, g.mesh.positions, vertices[i], rule, nb);
    points.add(static_cast<double>(nb.size()));
  }
  row.samples = normal.n;
  if (row.samples == 0) return row;
  row.points = points.mean();
  row.err_normal_avg = normal.mean();
  row.err_normal_max = normal.maximum();
  row.err_kmin_avg = kmin.mean();
  row.err_kmin_max = kmin.maximum();
  row.err_kmax_avg = kmax.mean();
  row.err_kmax_max = kmax.maximum();
  row.cond_avg = cond.mean();
  row.sigma_min_avg = sigma.mean();
  return row;
}

}  // namespace

std::vector<ConvergenceRow> run_convergence_study(const ConvergenceSpec& spec) {
  if (spec.degree_min < 1 || spec.degree_max > max_jet_degree || spec.degree_min > spec.degree_max)
    throw std::invalid_argument("degrees must satisfy 1 <= min <= max <= 9");
  if (spec.h_exponent_min < 1 || spec.h_exponent_max > 10 || spec.h_exponent_min > spec.h_exponent_max)
    throw std::invalid_argument("h exponents must satisfy 1 <= min <= max <= 10 (h >= 2^-10)");

  // The h values of each surface: the sweep, plus its fixed-h run.
  std::vector<std::pair<std::string, int>> grids;
  for (const std::string& s : spec.surfaces) {
    HeightField::from_name(s);  // validates the name
    for (int e = spec.h_exponent_min; e <= spec.h_exponent_max; ++e) grids.emplace_back(s, e);
    const int fixed = fixed_h_exponent(s);
    if (spec.fixed_h_runs && (fixed < spec.h_exponent_min || fixed > spec.h_exponent_max)) grids.emplace_back(s, fixed);
  }
  const std::size_t per_grid = spec.schemes.size() * static_cast<std::size_t>(spec.degree_max - spec.degree_min + 1);
  const std::size_t total = grids.size() * per_grid;

  std::vector<ConvergenceRow> rows;
  rows.reserve(total);
  for (const auto& [surface, e] : grids) {
    // As many realizations as the most demanding degree of this h needs.
    int count = 1;
    for (FitScheme scheme : spec.schemes)
      for (int n = spec.degree_min; n <= spec.degree_max; ++n) {
        const auto rule = resolved_neighborhood(study_options(scheme, n, spec));
        count = std::max(count, realizations_needed(central_vertices(1 << e, rings_needed(rule)).size(),
                                                    spec.samples));
      }
    const GridStack g = make_stack(surface, e, count, spec);
    for (FitScheme scheme : spec.schemes)
      for (int n = spec.degree_min; n <= spec.degree_max; ++n) {
        if (spec.progress) {
          char what[96];
          std::snprintf(what, sizeof what, "%s %s n=%d h=2^-%d", surface.c_str(), scheme_name(scheme), n, e);
          spec.progress(what, rows.size(), total);
        }
        rows.push_back(run_one(g, scheme, n, spec));
      }
  }
  if (spec.progress) spec.progress("done", total, total);
  return rows;
}

void write_convergence_csv(std::ostream& out, std::span<const ConvergenceRow> rows) {
  out << "surface,scheme,degree,h,points,err_normal_avg,err_normal_max,err_kmin_avg,err_kmin_max,"
         "err_kmax_avg,err_kmax_max,cond_avg,sigma_min_avg\n";
  auto num = [](double v, const char* fmt) {
    if (!std::isfinite(v)) return std::string("nan");
    char buf[40];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  for (const ConvergenceRow& r : rows) {
    out << r.surface << ',' << scheme_name(r.scheme) << ',' << r.degree << ',' << num(r.h, "%.10g") << ','
        << num(r.points, "%.2f");
    for (double v : {r.err_normal_avg, r.err_normal_max, r.err_kmin_avg, r.err_kmin_max, r.err_kmax_avg,
                     r.err_kmax_max, r.cond_avg, r.sigma_min_avg})
      out << ',' << num(v, "%.6e");
    out << '\n';
  }
}

}  // namespace jetridge
