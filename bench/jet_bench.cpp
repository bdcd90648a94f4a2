// jet_bench — jetridge against CGAL's Monge_via_jet_fitting, side by side.
//
//   cmake --build build --target jet_bench && build/bench/jet_bench [--json FILE]
//
// Speed: on each mesh, the same neighbourhoods (jetridge's RingCollector) are
// fitted by
//   (a) CGAL::Monge_via_jet_fitting<Simple_cartesian<double>>(begin, end, 4, 4),
//       then comply_wrt_given_normal(vertex normal), one thread;
//   (b) jetridge::JetFitter::fit on the same stored point sets, with the same
//       reference normal, one thread (estimator against estimator);
//   (c) jetridge::estimate_mesh(TriMesh) with threads = 1 and 2: adjacency,
//       vertex normals, rings, fit and Monge form, from the mesh;
//   (d) the same pipeline with CGAL's estimator: vertex_adjacency,
//       vertex_normals, RingCollector, copy into a std::vector<Point_3>,
//       Monge_via_jet_fitting, comply_wrt_given_normal; one thread;
//   (r) that pipeline without any fit (adjacency, normals, rings, gather).
// Each measurement is repeated (--reps, default 5) interleaved a, b, c1, c2, d,
// a, b, ... and the medians are reported; ratios are of medians of one run.
//
// Accuracy: on the 245 x 245 Bezier (4,4) grid, regular and perturbed (0.5),
// degrees 2..4, k1, k2 and the normal of both estimators against
// exact_quantities at the vertices with u, v in [0.05, 0.95].
//
// CGAL is used only here, never by the library.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/version.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace jetridge;
using json = nlohmann::json;

namespace {

using K = CGAL::Simple_cartesian<double>;
using CPoint = K::Point_3;
using CVector = K::Vector_3;
using CgalFit = CGAL::Monge_via_jet_fitting<K>;

double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Wall-clock and process CPU seconds of one call. On a shared machine the CPU
// time of a one-thread run is what it costs; the wall time is what it took.
struct Timing {
  double wall, cpu;
};
template <class F>
Timing timed(F&& f) {
  const double w0 = now(), c0 = cpu_now();
  f();
  return {now() - w0, cpu_now() - c0};
}

double loadavg() {
  std::ifstream in("/proc/loadavg");
  double l = NAN;
  in >> l;
  return l;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string rule_name(const NeighborhoodRule& r) {
  return (r.kind == NeighborhoodRule::Kind::exactly ? "exactly " : "at_least ") + std::to_string(r.count);
}

// Everyone's neighbourhoods, stored once: the points of vertex v are
// [offsets[v], offsets[v+1]) of xyz (3 doubles each) and of pts (CGAL points).
struct Neighborhoods {
  std::vector<std::size_t> offsets;
  std::vector<double> xyz;
  std::vector<CPoint> pts;
  std::vector<index_t> vertices;  // those with enough points for CGAL's precondition
  double mean_points = 0;
  std::size_t min_points = 0, max_points = 0;
};

Neighborhoods collect(const TriMesh& mesh, const Csr& adj, const NeighborhoodRule& rule, int m) {
  Neighborhoods nb;
  const std::size_t nv = mesh.num_vertices();
  RingCollector rings(nv);
  std::vector<index_t> idx;
  nb.offsets.reserve(nv + 1);
  nb.offsets.push_back(0);
  nb.min_points = SIZE_MAX;
  for (std::size_t v = 0; v < nv; ++v) {
    rings.collect(adj, mesh.positions, static_cast<index_t>(v), rule, idx);
    if (idx.size() >= static_cast<std::size_t>(m)) nb.vertices.push_back(static_cast<index_t>(v));
    for (index_t j : idx) {
      const double* p = &mesh.positions[3 * j];
      nb.xyz.insert(nb.xyz.end(), p, p + 3);
      nb.pts.emplace_back(p[0], p[1], p[2]);
    }
    nb.offsets.push_back(nb.pts.size());
    nb.min_points = std::min(nb.min_points, idx.size());
    nb.max_points = std::max(nb.max_points, idx.size());
  }
  nb.mean_points = static_cast<double>(nb.pts.size()) / static_cast<double>(nv);
  return nb;
}

// What the two estimators said at one vertex, CGAL's oriented like jetridge's.
struct Est {
  double k1, k2, n[3];
  double condition = NAN;
};

Est from_cgal(const CgalFit::Monge_form& f) {
  const CVector n = f.normal_direction();
  return {f.principal_curvatures(0), f.principal_curvatures(1), {n.x(), n.y(), n.z()}};
}
Est from_jet(const MongeForm& f) { return {f.k1, f.k2, {f.n[0], f.n[1], f.n[2]}}; }

// ---------------------------------------------------------------- speed ----

struct SpeedRow {
  std::string mesh, rule;
  std::size_t vertices = 0, fitted = 0;
  double mean_points = 0;
  std::size_t min_points = 0, max_points = 0;
  std::vector<double> t_cgal, t_jet, t_est1, t_est2, t_cgal_pipe;  // wall seconds per repetition
  std::vector<double> c_cgal, c_jet, c_est1, c_est2, c_cgal_pipe;  // process CPU seconds
  std::vector<double> t_rings, c_rings;  // (r) the pipeline without the fits
  std::vector<double> load;                                        // 1-minute load average before each repetition
  // Agreement of (a) and (b) on the same point sets.
  double max_dk = 0, max_dn = 0, k_scale = 0;
  std::size_t disagree = 0, jet_flagged = 0;
  index_t worst = -1;  // the vertex of max_dk
  std::string worst_text;
};

void cgal_fit_all(const Neighborhoods& nb, const std::vector<double>& normals, int degree,
                  std::vector<Est>* out) {
  CgalFit fitter;
  double sink = 0;
  for (index_t v : nb.vertices) {
    const CPoint* b = nb.pts.data() + nb.offsets[v];
    const CPoint* e = nb.pts.data() + nb.offsets[v + 1];
    CgalFit::Monge_form f = fitter(b, e, degree, std::min(degree, 4));
    f.comply_wrt_given_normal(CVector(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]));
    sink += f.principal_curvatures(0);
    if (out) (*out)[v] = from_cgal(f), (*out)[v].condition = fitter.condition_number();
  }
  if (sink == 12345.678) std::puts("");  // keep the work observable
}

void jet_fit_all(const Neighborhoods& nb, const std::vector<double>& normals, const JetOptions& jo,
                 std::vector<MongeForm>& out) {
  JetFitter fitter(jo);
  for (index_t v : nb.vertices) {
    const std::span<const double> pts(nb.xyz.data() + 3 * nb.offsets[v], 3 * (nb.offsets[v + 1] - nb.offsets[v]));
    fitter.fit(pts, &normals[3 * v], out[v]);
  }
}

void cgal_pipeline(const TriMesh& mesh, const NeighborhoodRule& rule, int degree, std::vector<Est>* out) {
  const std::size_t nv = mesh.num_vertices();
  const Csr adj = vertex_adjacency(mesh.triangles, nv);
  const std::vector<double> normals = vertex_normals(view(mesh));
  RingCollector rings(nv);
  std::vector<index_t> idx;
  std::vector<CPoint> pts;
  CgalFit fitter;
  const std::size_t m = static_cast<std::size_t>(jet_size(degree));
  double sink = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    rings.collect(adj, mesh.positions, static_cast<index_t>(v), rule, idx);
    if (idx.size() < m) continue;
    pts.clear();
    for (index_t j : idx) pts.emplace_back(mesh.positions[3 * j], mesh.positions[3 * j + 1], mesh.positions[3 * j + 2]);
    CgalFit::Monge_form f = fitter(pts.begin(), pts.end(), degree, std::min(degree, 4));
    f.comply_wrt_given_normal(CVector(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]));
    sink += f.principal_curvatures(0);
    if (out) (*out)[v] = from_cgal(f);
  }
  if (sink == 12345.678) std::puts("");
}

// (r): what estimate_mesh does besides fitting: adjacency, vertex normals,
// rings and the gather of the points into one buffer per vertex.
void rings_only(const TriMesh& mesh, const NeighborhoodRule& rule, std::vector<double>& pts, double& sink) {
  const std::size_t nv = mesh.num_vertices();
  const Csr adj = vertex_adjacency(mesh.triangles, nv);
  const std::vector<double> normals = vertex_normals(view(mesh));
  RingCollector rings(nv);
  std::vector<index_t> idx;
  for (std::size_t v = 0; v < nv; ++v) {
    rings.collect(adj, mesh.positions, static_cast<index_t>(v), rule, idx);
    pts.resize(3 * idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j)
      for (int k = 0; k < 3; ++k) pts[3 * j + k] = mesh.positions[3 * idx[j] + k];
    sink += pts.back() + normals[3 * v];
  }
}

void jet_pipeline(const TriMesh& mesh, const NeighborhoodRule& rule, int threads, std::vector<MongeForm>& out) {
  EstimateOptions eo;
  eo.jet.degree = 4;
  eo.jet.monge_degree = 4;
  eo.neighborhood = rule;
  eo.threads = threads;
  out = estimate_mesh(mesh, eo);
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

SpeedRow speed(const std::string& name, const TriMesh& mesh, const NeighborhoodRule& rule, int reps) {
  constexpr int degree = 4;
  const int m = jet_size(degree);
  SpeedRow row;
  row.mesh = name;
  row.rule = rule_name(rule);
  row.vertices = mesh.num_vertices();
  const Csr adj = vertex_adjacency(mesh.triangles, mesh.num_vertices());
  const Neighborhoods nb = collect(mesh, adj, rule, m);
  row.fitted = nb.vertices.size();
  row.mean_points = nb.mean_points;
  row.min_points = nb.min_points;
  row.max_points = nb.max_points;
  // The reference normals estimate_mesh uses (outward on a closed negative-volume mesh too).
  std::vector<double> normals = vertex_normals(view(mesh));

  JetOptions jo;
  jo.degree = degree;
  jo.monge_degree = 4;
  std::vector<Est> cg(mesh.num_vertices());
  std::vector<MongeForm> jf(mesh.num_vertices()), e1, e2;
  auto record = [](Timing t, std::vector<double>& wall, std::vector<double>& cpu) {
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  };
  for (int r = 0; r < reps; ++r) {
    row.load.push_back(loadavg());
    record(timed([&] { cgal_fit_all(nb, normals, degree, r == 0 ? &cg : nullptr); }), row.t_cgal, row.c_cgal);
    record(timed([&] { jet_fit_all(nb, normals, jo, jf); }), row.t_jet, row.c_jet);
    record(timed([&] { jet_pipeline(mesh, rule, 1, e1); }), row.t_est1, row.c_est1);
    record(timed([&] { jet_pipeline(mesh, rule, 2, e2); }), row.t_est2, row.c_est2);
    record(timed([&] { cgal_pipeline(mesh, rule, degree, nullptr); }), row.t_cgal_pipe, row.c_cgal_pipe);
    std::vector<double> buf;
    double sink = 0;
    record(timed([&] { rings_only(mesh, rule, buf, sink); }), row.t_rings, row.c_rings);
    if (sink == 12345.678) std::puts("");
    std::fprintf(stderr, "  %s %s rep %d/%d: cgal %.3fs jet %.3fs est1 %.3fs est2 %.3fs cgal-pipe %.3fs\n",
                 name.c_str(), row.rule.c_str(), r + 1, reps, row.t_cgal.back(), row.t_jet.back(),
                 row.t_est1.back(), row.t_est2.back(), row.t_cgal_pipe.back());
  }
  // Agreement of the two estimators on identical point sets.
  std::vector<double> ks;
  for (index_t v : nb.vertices) ks.push_back(std::max(std::abs(cg[v].k1), std::abs(cg[v].k2)));
  row.k_scale = ks.empty() ? 0 : median(ks);
  for (index_t v : nb.vertices) {
    const Est c = cg[v], j = from_jet(jf[v]);
    if (jf[v].flags & (monge_flag::degree_lowered | monge_flag::failed)) ++row.jet_flagged;
    const double dk = std::max(std::abs(c.k1 - j.k1), std::abs(c.k2 - j.k2));
    const double dn = 1 - std::abs(dot3(c.n, j.n));
    if (std::isfinite(dk) && dk > row.max_dk) row.max_dk = dk, row.worst = v;
    if (std::isfinite(dn)) row.max_dn = std::max(row.max_dn, dn);
    if (!(dk <= 1e-6 * std::max(row.k_scale, std::max(std::abs(c.k1), std::abs(c.k2))))) ++row.disagree;
  }
  if (row.worst >= 0) {
    const index_t v = row.worst;
    const Est c = cg[v];
    const MongeForm& j = jf[v];
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "vertex %d at (%.4g, %.4g, %.4g), %zu points, %s: CGAL k1 %.6g k2 %.6g cond %.3g | jetridge k1 %.6g "
                  "k2 %.6g degree %d cond %.3g flags 0x%x",
                  v, mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2],
                  nb.offsets[v + 1] - nb.offsets[v], (e1[v].flags & monge_flag::boundary) ? "boundary" : "interior", c.k1,
                  c.k2, c.condition, j.k1, j.k2, j.degree, j.condition, j.flags);
    row.worst_text = buf;
  }
  return row;
}

// ------------------------------------------------------------- accuracy ----

struct ErrStats {
  std::size_t n = 0;
  double sum = 0, max = 0;
  void add(double e) {
    if (!std::isfinite(e)) e = INFINITY;
    ++n, sum += e, max = std::max(max, e);
  }
  double mean() const { return n ? sum / static_cast<double>(n) : NAN; }
};
struct EstimatorErrors {
  ErrStats k1_abs, k2_abs, k1_rel, k2_rel, normal;  // normal: sin of the angle to the exact normal
  std::size_t order_violations = 0;  // k1 < k2
  std::size_t flipped = 0;           // normal against the exact upward normal
  std::size_t lowered = 0;           // jetridge: degree lowered or failed
};
struct AccuracyRow {
  std::string grid;
  int degree = 0;
  std::size_t samples = 0;
  double mean_points = 0;
  EstimatorErrors cgal, jet;
  // Per vertex, jetridge's error minus CGAL's: the largest (k1, k2), and how
  // many vertices have jetridge worse by more than 1e-9 (1 + |k|).
  double worse_k1 = -INFINITY, worse_k2 = -INFINITY;
  std::size_t worse_count = 0;
  std::string worst_text;  // the vertex where jetridge is most behind CGAL
};

// Relative errors |k^ - k| / |k| only where |k| > this (the Bezier's median |k|
// is about 3; where k crosses 0 a relative error says nothing).
constexpr double kRelativeFloor = 0.1;

void add_errors(const Est& e, const ExactQuantities& q, EstimatorErrors& s) {
  if (e.k1 < e.k2) ++s.order_violations;
  if (dot3(e.n, q.n) < 0) ++s.flipped;
  s.k1_abs.add(std::abs(e.k1 - q.k1));
  s.k2_abs.add(std::abs(e.k2 - q.k2));
  if (std::abs(q.k1) > kRelativeFloor) s.k1_rel.add(std::abs(e.k1 - q.k1) / std::abs(q.k1));
  if (std::abs(q.k2) > kRelativeFloor) s.k2_rel.add(std::abs(e.k2 - q.k2) / std::abs(q.k2));
  const double c[3] = {e.n[1] * q.n[2] - e.n[2] * q.n[1], e.n[2] * q.n[0] - e.n[0] * q.n[2],
                       e.n[0] * q.n[1] - e.n[1] * q.n[0]};
  s.normal.add(std::sqrt(dot3(c, c)) / std::sqrt(dot3(e.n, e.n)));
}

AccuracyRow accuracy(const std::string& grid, const TriMesh& mesh, int degree, double margin = 0.05) {
  const HeightField f{HeightField::Kind::bezier44};
  const int m = jet_size(degree);
  const NeighborhoodRule rule{NeighborhoodRule::Kind::at_least, m, 0};
  AccuracyRow row;
  row.grid = grid;
  row.degree = degree;
  const std::size_t nv = mesh.num_vertices();
  const Csr adj = vertex_adjacency(mesh.triangles, nv);
  const Neighborhoods nb = collect(mesh, adj, rule, m);
  // jetridge as a user runs it: estimate_mesh, oriented by its mesh normals.
  EstimateOptions eo;
  eo.jet.degree = degree;
  eo.jet.monge_degree = std::min(degree, 4);
  eo.neighborhood = rule;
  const std::vector<MongeForm> jet = estimate_mesh(mesh, eo);
  CgalFit fitter;
  double pts = 0;
  for (index_t v : nb.vertices) {
    const double u = mesh.positions[3 * v], w = mesh.positions[3 * v + 1];
    if (u < margin || u > 1 - margin || w < margin || w > 1 - margin) continue;
    const ExactQuantities q = exact_quantities(f, u, w);
    CgalFit::Monge_form cf =
        fitter(nb.pts.data() + nb.offsets[v], nb.pts.data() + nb.offsets[v + 1], degree, std::min(degree, 4));
    // CGAL's normal orientation is arbitrary: orient it with the exact normal
    // (comply_wrt_given_normal swaps and negates k1, k2 when it flips n).
    cf.comply_wrt_given_normal(CVector(q.n[0], q.n[1], q.n[2]));
    const Est ec = from_cgal(cf), ej = from_jet(jet[v]);
    add_errors(ec, q, row.cgal);
    add_errors(ej, q, row.jet);
    const double w1 = std::abs(ej.k1 - q.k1) - std::abs(ec.k1 - q.k1);
    const double w2 = std::abs(ej.k2 - q.k2) - std::abs(ec.k2 - q.k2);
    if (std::max(w1, w2) > std::max(row.worse_k1, row.worse_k2) || std::isnan(w1 + w2)) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "vertex %d (u %.4f, v %.4f): exact k1 %.6g k2 %.6g; CGAL err %.3g %.3g cond %.3g; jetridge err "
                    "%.3g %.3g cond %.3g degree %d",
                    v, u, w, q.k1, q.k2, std::abs(ec.k1 - q.k1), std::abs(ec.k2 - q.k2), fitter.condition_number(),
                    std::abs(ej.k1 - q.k1), std::abs(ej.k2 - q.k2), jet[v].condition, jet[v].degree);
      row.worst_text = buf;
    }
    row.worse_k1 = std::max(row.worse_k1, std::isnan(w1) ? INFINITY : w1);
    row.worse_k2 = std::max(row.worse_k2, std::isnan(w2) ? INFINITY : w2);
    if (!(w1 <= 1e-9 * (1 + std::abs(q.k1))) || !(w2 <= 1e-9 * (1 + std::abs(q.k2)))) ++row.worse_count;
    if (jet[v].flags & (monge_flag::degree_lowered | monge_flag::failed)) ++row.jet.lowered;
    pts += static_cast<double>(nb.offsets[v + 1] - nb.offsets[v]);
    ++row.samples;
  }
  row.mean_points = row.samples ? pts / static_cast<double>(row.samples) : 0;
  return row;
}

// ---------------------------------------------------------------- flops ----

// Floating-point operations one vertex must cost, degree n, m = N_n unknowns,
// N points (counting a fused multiply-add as 2).
struct FlopEstimate {
  double frame, system, qr, solve, condition_est, condition_svd, monge;
  double total_min() const { return frame + system + qr + solve + condition_est + monge; }
  double total_svd() const { return frame + system + qr + solve + condition_svd + monge; }
};
FlopEstimate flops(double N, int m) {
  FlopEstimate f;
  f.frame = 21 * N + 200;  // mean and covariance (3 + 18 per point), closed-form 3x3 eigenvectors
  // Local coordinates (3 subtractions + 3 dot products = 18), h (4 + sqrt),
  // monomials by products of the previous degree (m - 3), the two scalings.
  f.system = N * (18 + 4 + (m - 3) + 2);
  // Householder QR of the N x m matrix: 2 N m^2 - 2/3 m^3, and Q^T z: 4 N m - 2 m^2.
  f.qr = 2 * N * m * m - 2.0 / 3 * m * m * m + 4 * N * m - 2.0 * m * m;
  f.solve = m * m + m;  // back substitution and unscaling
  // kappa_2(M') = kappa_2(R): an O(m^2) estimator (LAPACK dtrcon style, 1-norm, ~4 triangular solves)
  // is the least; the exact singular values of the m x m triangle cost ~ 4/3 m^3 (bidiagonalization) + ~ 4 m^2 per sweep.
  f.condition_est = 4 * m * m;
  f.condition_svd = 4.0 / 3 * m * m * m + 10 * 4 * m * m;
  f.monge = 600;  // principal frame, 2x2 eigenproblem, orders 3 and 4 (a few hundred)
  return f;
}

// ----------------------------------------------------------------- main ----

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

json stats_json(const ErrStats& s) { return {{"mean", s.mean()}, {"max", s.max}}; }
json errors_json(const EstimatorErrors& e) {
  return {{"k1_abs", stats_json(e.k1_abs)}, {"k2_abs", stats_json(e.k2_abs)}, {"k1_rel", stats_json(e.k1_rel)},
          {"k2_rel", stats_json(e.k2_rel)}, {"normal_sin", stats_json(e.normal)},
          {"k1_below_k2", e.order_violations}, {"normal_against_exact", e.flipped}, {"degree_lowered", e.lowered}};
}

void usage() {
  std::puts(
      "jet_bench [--json FILE] [--reps R] [--data DIR] [--meshes a,b,...] [--no-speed] [--no-accuracy]\n"
      "          [--no-exactly30] [--bezier-only] [--profile jet|cgal|estimate]\n"
      "  Times CGAL's Monge_via_jet_fitting and jetridge side by side (degree 4) on the\n"
      "  245x245 Bezier grid and CGAL's sample meshes, and compares their accuracy.");
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path, data_dir = JET_BENCH_DATA_DIR;
  std::vector<std::string> mesh_names = split(JET_BENCH_MESHES);
  int reps = 5;
  bool do_speed = true, do_accuracy = true, exactly30 = true;
  std::string profile;  // "jet" or "cgal": only that estimator on the Bezier grid, for a profiler
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "jet_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--json") json_path = next();
    else if (a == "--reps") reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--data") data_dir = next();
    else if (a == "--meshes") mesh_names = split(next());
    else if (a == "--bezier-only") mesh_names.clear();
    else if (a == "--no-speed") do_speed = false;
    else if (a == "--no-accuracy") do_accuracy = false;
    else if (a == "--no-exactly30") exactly30 = false;
    else if (a == "--profile") profile = next();
    else if (a == "-h" || a == "--help") return usage(), 0;
    else {
      std::fprintf(stderr, "jet_bench: unknown argument %s\n", a.c_str());
      usage();
      return 2;
    }
  }

  json J;
  const HeightField bezier{HeightField::Kind::bezier44};
  const TriMesh grid = height_field_grid(bezier, 0, 1, 0, 1, 244, 244);
  if (!profile.empty()) {
    const Csr adj = vertex_adjacency(grid.triangles, grid.num_vertices());
    const Neighborhoods nb = collect(grid, adj, {NeighborhoodRule::Kind::at_least, 15, 0}, 15);
    const std::vector<double> normals = vertex_normals(view(grid));
    std::vector<MongeForm> out(grid.num_vertices());
    JetOptions jo;
    for (int r = 0; r < reps; ++r) {
      const Timing t = timed([&] {
        if (profile == "cgal") cgal_fit_all(nb, normals, 4, nullptr);
        else if (profile == "estimate") jet_pipeline(grid, {NeighborhoodRule::Kind::at_least, 15, 0}, 1, out);
        else jet_fit_all(nb, normals, jo, out);
      });
      std::printf("%s fit: %.3f us/vertex (cpu %.3f)\n", profile.c_str(), 1e6 * t.wall / nb.vertices.size(),
                  1e6 * t.cpu / nb.vertices.size());
    }
    return 0;
  }
  std::string cpu = "unknown";
  {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("model name", 0) == 0) {
        cpu = line.substr(line.find(':') + 2);
        break;
      }
  }
  std::printf("jet_bench: CGAL %s, Eigen %d.%d.%d, GCC %s, %d OpenMP threads available, %d repetitions\n"
              "CPU: %s; flags: %s (+ CGAL's -frounding-math on this file)\n",
              CGAL_VERSION_STR, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, __VERSION__,
              omp_get_max_threads(), reps, cpu.c_str(), JET_BENCH_FLAGS);
  J["cgal_version"] = CGAL_VERSION_STR;
  J["compiler"] = std::string("GCC ") + __VERSION__;
  J["flags"] = JET_BENCH_FLAGS;
  J["cpu"] = cpu;
  J["threads_available"] = omp_get_max_threads();
  J["repetitions"] = reps;

  if (do_speed) {
    std::vector<std::pair<std::string, TriMesh>> meshes;
    meshes.emplace_back("bezier44 245x245", grid);
    for (const std::string& name : mesh_names) {
      const std::string path = data_dir + "/" + name + ".off";
      try {
        meshes.emplace_back(name, read_mesh(path));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "jet_bench: skipping %s: %s\n", name.c_str(), e.what());
      }
    }
    std::vector<NeighborhoodRule> rules{{NeighborhoodRule::Kind::at_least, 15, 0}};
    if (exactly30) rules.push_back({NeighborhoodRule::Kind::exactly, 30, 0});
    std::vector<SpeedRow> rows;
    for (const auto& [name, mesh] : meshes) {
      const MeshDiagnostics d = diagnose(view(mesh));
      std::fprintf(stderr, "%s: %zu vertices, %zu faces, %s\n", name.c_str(), mesh.num_vertices(), mesh.num_faces(),
                   d.closed() ? "closed" : "open");
      J["meshes"][name] = {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}, {"closed", d.closed()},
                           {"boundary_edges", d.boundary_edges}};
      for (const NeighborhoodRule& rule : rules) rows.push_back(speed(name, mesh, rule, reps));
    }

    std::printf("\nSpeed, degree 4 (Monge degree 4), medians of %d interleaved repetitions; us/vertex (vertices/s);\n"
                "load = 1-minute load average before a repetition (median); best = min(c1) / min(c2)\n", reps);
    std::printf("  (a) CGAL Monge_via_jet_fitting on stored neighbourhoods, 1 thread\n"
                "  (b) jetridge JetFitter::fit on the same neighbourhoods, 1 thread\n"
                "  (c1),(c2) jetridge estimate_mesh from the TriMesh (adjacency, normals, rings, fit, Monge), 1 and 2 threads\n"
                "  (d) the same pipeline with CGAL's estimator (vertex_adjacency, vertex_normals, RingCollector,\n"
                "      std::vector<Point_3>, Monge_via_jet_fitting, comply_wrt_given_normal), 1 thread\n\n");
    auto cell = [](double t, double n) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%6.2f (%7.0f)", 1e6 * t / n, n / t);
      return std::string(buf);
    };
    auto table = [&](bool cpu) {
      std::printf("%s\n", cpu ? "Process CPU time (robust to other jobs on a one-thread run; for c2 the sum over both threads;\n"
                                 "cores = CPU / wall of c2: below 2 when another job held a core)"
                               : "Wall-clock time");
      std::printf("%-20s %-11s %6s %5s %5s | %16s %16s %6s | %16s %16s %16s | %6s %6s %5s\n", "mesh", "rule", "V", "N",
                  "load", "(a) CGAL fit", "(b) jet fit", "a/b", "(d) CGAL pipe", "(c1) est 1 thr", "(c2) est 2 thr",
                  "d/c1", cpu ? "c2/c1" : "c1/c2", cpu ? "cores" : "best");
      for (const SpeedRow& r : rows) {
        const double V = static_cast<double>(r.vertices), F = static_cast<double>(r.fitted);
        const double a = median(cpu ? r.c_cgal : r.t_cgal), b = median(cpu ? r.c_jet : r.t_jet),
                     c1 = median(cpu ? r.c_est1 : r.t_est1), c2 = median(cpu ? r.c_est2 : r.t_est2),
                     d = median(cpu ? r.c_cgal_pipe : r.t_cgal_pipe);
        const double best = *std::min_element(r.t_est1.begin(), r.t_est1.end()) /
                            *std::min_element(r.t_est2.begin(), r.t_est2.end());
        std::printf("%-20s %-11s %6zu %5.1f %5.2f | %16s %16s %6.1f | %16s %16s %16s | %6.1f %6.2f %5s\n",
                    r.mesh.c_str(), r.rule.c_str(), r.vertices, r.mean_points, median(r.load), cell(a, F).c_str(),
                    cell(b, F).c_str(), a / b, cell(d, V).c_str(), cell(c1, V).c_str(), cell(c2, V).c_str(), d / c1,
                    cpu ? c2 / c1 : c1 / c2,
                    std::to_string(cpu ? median(r.c_est2) / median(r.t_est2) : best).substr(0, 4).c_str());
      }
      std::printf("\n");
    };
    table(false);
    table(true);
    for (const SpeedRow& r : rows) {
      const double V = static_cast<double>(r.vertices), F = static_cast<double>(r.fitted);
      const double a = median(r.t_cgal), b = median(r.t_jet), c1 = median(r.t_est1), c2 = median(r.t_est2),
                   d = median(r.t_cgal_pipe);
      const FlopEstimate fe = flops(r.mean_points, 15);
      json jr = {{"mesh", r.mesh},
                 {"rule", r.rule},
                 {"vertices", r.vertices},
                 {"fitted", r.fitted},
                 {"points_mean", r.mean_points},
                 {"points_min", r.min_points},
                 {"points_max", r.max_points},
                 {"load_average", r.load},
                 {"wall_seconds",
                  {{"cgal_fit", r.t_cgal},
                   {"jet_fit", r.t_jet},
                   {"estimate_mesh_1", r.t_est1},
                   {"estimate_mesh_2", r.t_est2},
                   {"cgal_pipeline", r.t_cgal_pipe},
                   {"rings_only", r.t_rings}}},
                 {"cpu_seconds",
                  {{"cgal_fit", r.c_cgal},
                   {"jet_fit", r.c_jet},
                   {"estimate_mesh_1", r.c_est1},
                   {"estimate_mesh_2", r.c_est2},
                   {"cgal_pipeline", r.c_cgal_pipe},
                   {"rings_only", r.c_rings}}},
                 {"us_per_vertex_wall",
                  {{"cgal_fit", 1e6 * a / F},
                   {"jet_fit", 1e6 * b / F},
                   {"estimate_mesh_1", 1e6 * c1 / V},
                   {"estimate_mesh_2", 1e6 * c2 / V},
                   {"cgal_pipeline", 1e6 * d / V},
                   {"rings_only", 1e6 * median(r.t_rings) / V}}},
                 {"ratios_wall",
                  {{"cgal_fit/jet_fit", a / b}, {"cgal_pipeline/estimate_1", d / c1}, {"estimate_1/estimate_2", c1 / c2},
                   {"estimate_1/estimate_2_best_of",
                    *std::min_element(r.t_est1.begin(), r.t_est1.end()) / *std::min_element(r.t_est2.begin(), r.t_est2.end())}}},
                 {"ratios_cpu",
                  {{"cgal_fit/jet_fit", median(r.c_cgal) / median(r.c_jet)},
                   {"cgal_pipeline/estimate_1", median(r.c_cgal_pipe) / median(r.c_est1)},
                   {"estimate_2_cpu/estimate_1_cpu", median(r.c_est2) / median(r.c_est1)}}},
                 {"flops_per_vertex_min", fe.total_min()},
                 {"gflops_jet_fit", fe.total_min() * F / b * 1e-9},
                 {"gflops_estimate_1", fe.total_min() * V / c1 * 1e-9},
                 {"gflops_estimate_2", fe.total_min() * V / c2 * 1e-9},
                 {"agreement",
                  {{"max_abs_dk", r.max_dk},
                   {"max_1_minus_dot_n", r.max_dn},
                   {"median_k_scale", r.k_scale},
                   {"vertices_differing_1e-6", r.disagree},
                   {"jet_degree_lowered", r.jet_flagged},
                   {"largest_difference", r.worst_text}}}};
      J["speed"].push_back(jr);
    }
    std::printf("Where estimate_mesh's time goes (1 thread, wall): (r) = adjacency + vertex normals + rings + gather, no fit\n");
    std::printf("%-20s %-11s | %10s %10s %10s | %12s\n", "mesh", "rule", "(b) fit", "(r) rings", "(c1) all", "r / c1");
    for (const SpeedRow& r : rows) {
      const double V = static_cast<double>(r.vertices), F = static_cast<double>(r.fitted);
      std::printf("%-20s %-11s | %10.2f %10.2f %10.2f | %11.0f%%\n", r.mesh.c_str(), r.rule.c_str(),
                  1e6 * median(r.t_jet) / F, 1e6 * median(r.t_rings) / V, 1e6 * median(r.t_est1) / V,
                  100 * median(r.t_rings) / median(r.t_est1));
    }
    std::printf("\n");
    std::printf("Agreement of (a) and (b) on identical point sets (k in the mesh's units)\n");
    std::printf("%-22s %-11s %12s %12s %14s %12s %10s\n", "mesh", "rule", "max|dk|", "median|k|", "max(1-|n.n'|)",
                "dk>1e-6|k|", "jet lowered");
    for (const SpeedRow& r : rows)
      std::printf("%-22s %-11s %12.3e %12.3e %14.3e %12zu %10zu\n    largest difference: %s\n", r.mesh.c_str(),
                  r.rule.c_str(), r.max_dk, r.k_scale, r.max_dn, r.disagree, r.jet_flagged, r.worst_text.c_str());

    std::printf("\nFLOP estimate per vertex, degree 4 (m = 15 unknowns), N = mean points; FMA = 2 flops\n");
    std::printf("%-22s %-11s %6s %8s %8s %8s %8s %10s %10s | %9s %9s %9s\n", "mesh", "rule", "N", "frame", "system",
                "QR", "cond est", "total", "w/ SVD(R)", "GF/s (b)", "GF/s (c1)", "GF/s (c2)");
    for (const SpeedRow& r : rows) {
      const FlopEstimate fe = flops(r.mean_points, 15);
      const double V = static_cast<double>(r.vertices), F = static_cast<double>(r.fitted);
      std::printf("%-22s %-11s %6.1f %8.0f %8.0f %8.0f %8.0f %10.0f %10.0f | %9.2f %9.2f %9.2f\n", r.mesh.c_str(),
                  r.rule.c_str(), r.mean_points, fe.frame, fe.system, fe.qr, fe.condition_est, fe.total_min(),
                  fe.total_svd(), fe.total_min() * F / median(r.t_jet) * 1e-9,
                  fe.total_min() * V / median(r.t_est1) * 1e-9, fe.total_min() * V / median(r.t_est2) * 1e-9);
    }
  }

  if (do_accuracy) {
    std::vector<AccuracyRow> rows;
    const TriMesh perturbed = height_field_grid(bezier, 0, 1, 0, 1, 244, 244, 0.5, 1);
    for (int degree = 2; degree <= 4; ++degree) {
      rows.push_back(accuracy("regular", grid, degree));
      rows.push_back(accuracy("perturbed 0.5", perturbed, degree));
    }
    // Every vertex with u, v in [0, 1], the boundary rows included (one-sided, nearly poised fits).
    rows.push_back(accuracy("regular all", grid, 4, 0.0));
    rows.push_back(accuracy("perturbed all", perturbed, 4, 0.0));
    std::printf("\nAccuracy on the 245x245 Bezier (4,4) grid, vertices with u, v in [0.05, 0.95] (\"all\": in [0, 1]);\n"
                "neighbourhood: whole rings until more than N_d points; Monge degree min(d, 4);\n"
                "CGAL oriented by the exact normal (comply_wrt_given_normal), jetridge by its mesh normals;\n"
                "n = sin(angle to the exact normal); rel = |k^ - k| / |k| where |k| > %.1f\n", kRelativeFloor);
    std::printf("%-13s %1s %5s %4s %-4s | %9s %9s %9s %9s | %9s %9s %9s %9s | %9s %9s | %s\n", "grid", "d", "verts",
                "N", "est", "k1 mean", "k1 max", "k2 mean", "k2 max", "k1 rel mn", "k1 rel mx", "k2 rel mn",
                "k2 rel mx", "n mean", "n max", "k1<k2/n flipped/lowered");
    for (const AccuracyRow& r : rows) {
      for (int which = 0; which < 2; ++which) {
        const EstimatorErrors& e = which ? r.jet : r.cgal;
        std::printf("%-13s %1d %5zu %4.1f %-4s | %9.3e %9.3e %9.3e %9.3e | %9.3e %9.3e %9.3e %9.3e | %9.3e %9.3e | %zu/%zu/%zu\n",
                    r.grid.c_str(), r.degree, r.samples, r.mean_points, which ? "jet" : "CGAL", e.k1_abs.mean(),
                    e.k1_abs.max, e.k2_abs.mean(), e.k2_abs.max, e.k1_rel.mean(), e.k1_rel.max, e.k2_rel.mean(),
                    e.k2_rel.max, e.normal.mean(), e.normal.max, e.order_violations, e.flipped, e.lowered);
      }
    }
    std::printf("\nPer vertex, jetridge's error minus CGAL's (<= 0: jetridge never worse; ~1e-11: rounding)\n");
    std::printf("%-13s %1s %12s %12s %28s\n", "grid", "d", "max dk1", "max dk2", "vertices jet worse >1e-9");
    for (const AccuracyRow& r : rows)
      std::printf("%-13s %1d %12.3e %12.3e %28zu\n    most behind: %s\n", r.grid.c_str(), r.degree, r.worse_k1,
                  r.worse_k2, r.worse_count, r.worst_text.c_str());
    for (const AccuracyRow& r : rows) {
      J["accuracy"].push_back({{"grid", r.grid},
                               {"degree", r.degree},
                               {"samples", r.samples},
                               {"points_mean", r.mean_points},
                               {"cgal", errors_json(r.cgal)},
                               {"jetridge", errors_json(r.jet)},
                               {"jet_minus_cgal_max_k1", r.worse_k1},
                               {"jet_minus_cgal_max_k2", r.worse_k2},
                               {"vertices_jet_worse", r.worse_count},
                               {"most_behind", r.worst_text}});
    }
  }

  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << J.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "jet_bench: cannot write %s\n", json_path.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", json_path.c_str());
  }
  return 0;
}
