// noise_sweep — ridges and umbilics of noisy and irregular meshes against the exact ones: jetridge's
// CLI in each configuration given, and CGAL's Ridges_3 + Umbilics side by side.
//
//   cmake --build build --target noise_sweep jetridge_cli && build/bench/noise_sweep --json sweep.json
//
// For each surface (the ellipsoid with semi-axes 1, 0.8, 0.6; the thesis's (4,4) Bézier height patch on
// [0,1]^2; the blend of two ellipsoids of eq. 3.13-3.14) and each meshing:
//   regular    the project's generators: the relaxed geodesic ellipsoid, the Bézier grid, the blend by
//              CGAL's Surface_mesher with its vertices moved onto the surface;
//   irregular  Delaunay refinement: CGAL's Surface_mesher with its default error bound (vertices left
//              off the surface, as in a scan) for the closed surfaces, CGAL's 2D Delaunay refinement of
//              [0,1]^2 lifted onto the Bézier height;
// all with about --vertices vertices, every vertex is moved along the exact normal by Gaussian noise of
// sigma = each --noise level times the mean edge length (the same seeded draws at every level, scaled),
// the mesh is written as OFF in full precision, and
//   jetridge   build/bin/jetridge ridges MESH --report R.json CONFIG, and curvature MESH -o C.csv CONFIG
//              for k1, k2 (CONFIG: each --config; one the CLI refuses is reported as refused);
//   cgal       Monge_via_jet_fitting + Ridges_3 (max and min ridges, Ridge_order_3) + Umbilics in this
//              process, with the thesis's parameters (degree 4, rings until more than 15 points, patch 3).
// Measured against the exact surface: umbilic count, index sum, how many reported umbilics lie within
// --umbilic-tolerance mean edges of an exact one (one to one; and of those, with the exact index); the
// number of ridge lines, the fraction of their length within --tolerance mean edges of the exact ridges
// ("near") and the fraction of the exact ridges within that distance of a reported line ("covered"); the
// median relative errors of k1 and k2 (|k^ - k| / |k| over the vertices where |k| is above a tenth of
// its median, the exact k taken at the vertex's point of the surface before the noise).
// Exact references: the ellipsoid's 4 umbilics in closed form and its three principal sections (its
// ridges); the Bézier patch's 8 certified umbilics (polysurf, index by the turning of the exact d1
// around them) and the certified plot of its ridge curve P = 0 at --plot-resolution (pixel centres
// lifted onto the surface); the blend's 8 umbilics by find_umbilics (exact curvatures, to rounding)
// and, for lack of an exact ridge curve, the ridges jetridge reports with its defaults on a noise-free
// regular mesh of --reference-vertices.
//
// CGAL is used only in the benchmarks, never by the library.
#include "cgal_ridges.hpp"

#include <jetridge/io.hpp>
#include <jetridge/mesh.hpp>
#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/surfaces.hpp>

#include <CGAL/version.h>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

using json = nlohmann::json;
namespace fs = std::filesystem;
using jetridge::TriMesh;

namespace {

// ------------------------------------------------------------------ utilities
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double dist(const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }
std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// Points in a uniform grid of cells of the query radius: "is a point within r of p?"
class PointGrid {
 public:
  PointGrid(const std::vector<double>& pts, double r) : pts_(pts), r_(r) {
    for (std::size_t i = 0; i < pts.size() / 3; ++i) cells_[key(cell(&pts[3 * i]))].push_back(i);
  }
  bool any_within(const double* p) const {
    const std::array<long, 3> c = cell(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::size_t i : it->second)
            if (dist(p, &pts_[3 * i]) <= r_) return true;
        }
    return false;
  }

 private:
  std::array<long, 3> cell(const double* p) const {
    return {static_cast<long>(std::floor(p[0] / r_)), static_cast<long>(std::floor(p[1] / r_)),
            static_cast<long>(std::floor(p[2] / r_))};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    return (static_cast<std::uint64_t>(c[0] & 0x1fffff) << 42) | (static_cast<std::uint64_t>(c[1] & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(c[2] & 0x1fffff);
  }
  const std::vector<double>& pts_;
  double r_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// ------------------------------------------------------------------ what a run reports
struct Umb {
  std::array<double, 3> p;
  double index;
};
struct Found {
  std::string status = "ok";  // "ok", or why there is no result
  std::vector<Umb> umbilics;
  std::vector<std::vector<double>> lines;  // polylines, 3 per point
  std::vector<double> k1, k2;              // per vertex (NaN where not estimated); empty: not measured
  std::string curvature_status = "ok";
  json extra = json::object();  // what else the report says (scale, warnings...)
  double seconds = 0;
};

// ------------------------------------------------------------------ the surfaces
struct Exact {
  std::vector<Umb> umbilics;
  std::vector<double> ridge_points;  // dense samples of the exact ridges, 3 per point
  std::string ridge_reference;
};

enum class Kind { ellipsoid, bezier, blend };
Kind kind_of(const std::string& s) {
  if (s == "ellipsoid") return Kind::ellipsoid;
  if (s == "bezier") return Kind::bezier;
  if (s == "blend") return Kind::blend;
  throw std::invalid_argument("unknown surface " + s + " (ellipsoid, bezier, blend)");
}

const jetridge::Ellipsoid kEllipsoid(1, 0.8, 0.6);
const jetridge::EllipsoidBlend kBlend;
const jetridge::HeightField kBezier{jetridge::HeightField::Kind::bezier44};

const jetridge::ImplicitSurface* implicit(Kind k) {
  return k == Kind::ellipsoid ? static_cast<const jetridge::ImplicitSurface*>(&kEllipsoid)
                              : k == Kind::blend ? &kBlend : nullptr;
}

TriMesh make_mesh(Kind k, bool irregular, std::size_t vertices, std::uint64_t seed) {
  switch (k) {
    case Kind::ellipsoid:
      return irregular ? jetridge::irregular_ellipsoid_mesh(kEllipsoid, vertices, seed)
                       : jetridge::ellipsoid_mesh(kEllipsoid, jetridge::ellipsoid_frequency(vertices));
    case Kind::bezier: {
      if (irregular) return jetridge::irregular_height_field_mesh(kBezier, 0, 1, 0, 1, vertices);
      const int n = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(vertices)))) - 1);
      return jetridge::height_field_grid(kBezier, 0, 1, 0, 1, n, n);
    }
    case Kind::blend: {
      if (irregular) return jetridge::irregular_blend_mesh(kBlend, vertices, seed);
      jetridge::SurfaceMesherCriteria c = jetridge::blend_criteria(vertices);
      c.seed = seed;
      return jetridge::blend_mesh(kBlend, c);
    }
  }
  throw std::logic_error("make_mesh");
}

// The exact quantities at the surface's point of each vertex (its foot on an implicit surface).
std::vector<jetridge::ExactQuantities> exact_at_vertices(Kind k, const TriMesh& m) {
  std::vector<jetridge::ExactQuantities> q(m.num_vertices());
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    double p[3] = {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
    if (const jetridge::ImplicitSurface* s = implicit(k)) {
      if (!s->project(p)) throw std::runtime_error("a vertex could not be projected onto the surface");
      q[v] = s->exact_quantities(p);
    } else {
      q[v] = jetridge::exact_quantities(kBezier, p[0], p[1]);
    }
  }
  return q;
}

std::vector<double> normals_of(Kind k, const TriMesh& m) {
  if (const jetridge::ImplicitSurface* s = implicit(k)) return jetridge::exact_normals(*s, jetridge::view(m));
  return jetridge::exact_normals(kBezier, jetridge::view(m));
}

// The index of the Bézier patch's principal foliation at (u, v): the turning of the exact d1,
// projected to the parameter plane (a chart), along a small circle, as a line field.
double bezier_index(double u, double v, double radius = 2e-4, int steps = 256) {
  double total = 0, prev = NAN;
  for (int i = 0; i <= steps; ++i) {
    const double t = 2 * std::numbers::pi * i / steps;
    const jetridge::ExactQuantities q = jetridge::exact_quantities(kBezier, u + radius * std::cos(t), v + radius * std::sin(t));
    const double a = std::atan2(q.d1[1], q.d1[0]);
    if (i > 0) {
      double d = a - prev;
      while (d > std::numbers::pi / 2) d -= std::numbers::pi;
      while (d <= -std::numbers::pi / 2) d += std::numbers::pi;
      total += d;
    }
    prev = a;
  }
  return std::round(total / std::numbers::pi) / 2;  // multiples of 1/2
}

// Dense samples (spacing at most `step`) of the polylines.
std::vector<double> densify(const std::vector<std::vector<double>>& lines, double step) {
  std::vector<double> out;
  for (const std::vector<double>& l : lines) {
    const std::size_t n = l.size() / 3;
    for (std::size_t i = 0; i < n; ++i) {
      out.insert(out.end(), {l[3 * i], l[3 * i + 1], l[3 * i + 2]});
      if (i + 1 == n) break;
      const double len = dist(&l[3 * i], &l[3 * i + 3]);
      const int pieces = static_cast<int>(std::ceil(len / step));
      for (int k = 1; k < pieces; ++k) {
        const double t = static_cast<double>(k) / pieces;
        for (int c = 0; c < 3; ++c) out.push_back(l[3 * i + c] + t * (l[3 * i + 3 + c] - l[3 * i + c]));
      }
    }
  }
  return out;
}

// ------------------------------------------------------------------ running jetridge's CLI
// Runs argv, stdout and stderr to files; returns the exit status (-1: could not run).
int run_process(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  std::vector<char*> argv;
  std::vector<std::string> a = args;
  for (std::string& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (!freopen(out.c_str(), "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Why a CLI run gave no result: killed by a signal, or refused (its one-line message).
std::string failure(int rc, const std::string& err) {
  if (rc >= 128) return "crashed (signal " + std::to_string(rc - 128) + ")";
  std::ifstream in(err);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) break;
  return "refused (exit " + std::to_string(rc) + "): " + (line.empty() ? "(no message)" : line);
}

// k1, k2 of the CSV written by `jetridge curvature` (columns x,y,z,nx,ny,nz,k1,k2,...).
void read_curvature_csv(const std::string& path, std::size_t V, std::vector<double>& k1, std::vector<double>& k2) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty " + path);
  k1.assign(V, NAN), k2.assign(V, NAN);
  for (std::size_t v = 0; v < V && std::getline(in, line); ++v) {
    const std::vector<std::string> f = split(line);
    if (f.size() < 8) throw std::runtime_error("short row in " + path);
    k1[v] = std::strtod(f[6].c_str(), nullptr);
    k2[v] = std::strtod(f[7].c_str(), nullptr);
  }
}

Found run_jetridge(const std::string& cli, const std::string& mesh, std::size_t V, const std::string& config, int threads,
                   const std::string& stem, bool curvatures) {
  Found f;
  const std::string report = stem + ".report.json", csv = stem + ".curvature.csv";
  std::vector<std::string> opts = words(config);
  const double t0 = now();
  std::vector<std::string> args{cli, "ridges", mesh, "--report", report, "--threads", std::to_string(threads)};
  args.insert(args.end(), opts.begin(), opts.end());
  const int rc = run_process(args, stem + ".ridges.out", stem + ".ridges.err");
  f.seconds = now() - t0;
  if (rc != 0) {
    f.status = failure(rc, stem + ".ridges.err");
    return f;
  }
  // A report this program cannot read (another version's format) is a status, not the end of the sweep.
  try {
    json r;
    {
      std::ifstream in(report);
      in >> r;
    }
    for (const json& u : r.at("umbilics")) {
      Umb x;
      for (int k = 0; k < 3; ++k) x.p[k] = u.at("position").at(k).get<double>();
      x.index = u.at("index").get<double>();
      f.umbilics.push_back(x);
    }
    for (const json& l : r.at("ridge_lines")) {
      std::vector<double> pts;
      for (const json& p : l.at("points"))
        for (int k = 0; k < 3; ++k) pts.push_back(p.at(k).get<double>());
      f.lines.push_back(std::move(pts));
    }
    for (auto it = r.begin(); it != r.end(); ++it)
      if (it.key() != "umbilics" && it.key() != "ridge_lines" && it.key() != "purple_points" &&
          it.key() != "turning_points" && it.key() != "input")
        f.extra[it.key()] = it.value();
  } catch (const std::exception& e) {
    f.status = std::string("unreadable report: ") + e.what();
    return f;
  }
  if (!curvatures) {
    f.curvature_status = "not measured";
    return f;
  }
  std::vector<std::string> cargs{cli, "curvature", mesh, "-o", csv, "-q", "--threads", std::to_string(threads)};
  cargs.insert(cargs.end(), opts.begin(), opts.end());
  const int crc = run_process(cargs, stem + ".curvature.out", stem + ".curvature.err");
  if (crc != 0) {
    f.curvature_status = failure(crc, stem + ".curvature.err");
    return f;
  }
  try {
    read_curvature_csv(csv, V, f.k1, f.k2);
  } catch (const std::exception& e) {
    f.k1.clear(), f.k2.clear();
    f.curvature_status = std::string("unreadable: ") + e.what();
  }
  fs::remove(csv);  // 40k rows of 27 columns: the numbers that matter are in the JSON
  return f;
}

Found run_cgal(const TriMesh& mesh) {
  Found f;
  const double t0 = now();
  try {
    cgal_ridges::Mesh m = cgal_ridges::to_surface_mesh(mesh);
    const cgal_ridges::CgalQuantities q = cgal_ridges::cgal_jets(m);
    const cgal_ridges::CgalRidgeResult r = cgal_ridges::cgal_ridges_and_umbilics(m, q);
    for (const auto& u : r.umbilics) f.umbilics.push_back({{u.position[0], u.position[1], u.position[2]}, u.index()});
    for (const auto& l : r.lines) f.lines.push_back(l.points);
    f.k1.resize(mesh.num_vertices()), f.k2.resize(mesh.num_vertices());
    for (cgal_ridges::vertex_descriptor v : m.vertices()) f.k1[v.idx()] = q.k1[v], f.k2[v.idx()] = q.k2[v];
    f.extra["unfitted_vertices"] = q.too_few;
  } catch (const std::exception& e) {
    f.status = std::string("failed: ") + e.what();
  }
  f.seconds = now() - t0;
  return f;
}

// ------------------------------------------------------------------ measures
struct Measure {
  std::size_t umbilics = 0, plus = 0, minus = 0, matched = 0, matched_index = 0, lines = 0;
  double index_sum = 0, length = 0, near = NAN, covered = NAN, k1_err = NAN, k2_err = NAN;
};

Measure measure(const Found& f, const Exact& ex, const std::vector<jetridge::ExactQuantities>& q, double edge,
                double tolerance, double umbilic_tolerance) {
  Measure m;
  m.umbilics = f.umbilics.size();
  for (const Umb& u : f.umbilics) {
    m.index_sum += u.index;
    (u.index > 0 ? m.plus : m.minus)++;
  }
  // One to one: the closest pairs first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < f.umbilics.size(); ++i)
    for (std::size_t j = 0; j < ex.umbilics.size(); ++j) {
      const double d = dist(f.umbilics[i].p.data(), ex.umbilics[j].p.data());
      if (d <= umbilic_tolerance * edge) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used_f(f.umbilics.size(), 0), used_e(ex.umbilics.size(), 0);
  for (const auto& [d, i, j] : pairs) {
    if (used_f[i] || used_e[j]) continue;
    used_f[i] = used_e[j] = 1;
    ++m.matched;
    m.matched_index += f.umbilics[i].index == ex.umbilics[j].index;
  }
  // Ridge length within the tolerance of the exact ridges, in pieces of at most a quarter of it.
  const double r = tolerance * edge;
  m.lines = f.lines.size();
  if (!ex.ridge_points.empty()) {
    const PointGrid exact(ex.ridge_points, r);
    double near = 0;
    for (const std::vector<double>& l : f.lines)
      for (std::size_t i = 0; i + 1 < l.size() / 3; ++i) {
        const double* a = &l[3 * i];
        const double* b = &l[3 * i + 3];
        const double len = dist(a, b);
        m.length += len;
        const int pieces = std::max(1, static_cast<int>(std::ceil(len / (r / 4))));
        for (int k = 0; k < pieces; ++k) {
          const double t = (k + 0.5) / pieces;
          const double p[3] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
          if (exact.any_within(p)) near += len / pieces;
        }
      }
    m.near = m.length > 0 ? near / m.length : NAN;
    const std::vector<double> reported = densify(f.lines, r / 4);
    const PointGrid rep(reported, r);
    std::size_t covered = 0;
    const std::size_t n = ex.ridge_points.size() / 3;
    for (std::size_t i = 0; i < n; ++i) covered += rep.any_within(&ex.ridge_points[3 * i]);
    m.covered = static_cast<double>(covered) / static_cast<double>(n);
  }
  // Median relative curvature errors where |k| is above a tenth of its median (where k crosses 0
  // a relative error says nothing).
  if (f.k1.size() == q.size()) {
    for (int c = 0; c < 2; ++c) {
      std::vector<double> mag;
      for (const auto& e : q) mag.push_back(std::abs(c == 0 ? e.k1 : e.k2));
      const double floor = 0.1 * median(mag);
      std::vector<double> err;
      for (std::size_t v = 0; v < q.size(); ++v) {
        const double k = c == 0 ? q[v].k1 : q[v].k2, est = c == 0 ? f.k1[v] : f.k2[v];
        if (std::abs(k) > floor && std::isfinite(est)) err.push_back(std::abs(est - k) / std::abs(k));
      }
      (c == 0 ? m.k1_err : m.k2_err) = median(err);
    }
  }
  return m;
}

json measure_json(const Measure& m) {
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  return {{"umbilics", m.umbilics},         {"index_plus_half", m.plus},   {"index_minus_half", m.minus},
          {"index_sum", m.index_sum},       {"umbilics_matched", m.matched}, {"umbilics_matched_same_index", m.matched_index},
          {"ridge_lines", m.lines},         {"ridge_length", m.length},    {"ridge_length_near_exact", num(m.near)},
          {"exact_ridges_covered", num(m.covered)}, {"k1_median_relative_error", num(m.k1_err)},
          {"k2_median_relative_error", num(m.k2_err)}};
}

// ------------------------------------------------------------------ exact references
Exact exact_ellipsoid(double step) {
  Exact ex;
  for (const auto& p : kEllipsoid.umbilics()) ex.umbilics.push_back({p, 0.5});
  // The three principal sections, each an ellipse sampled by about `step` of arc.
  const double axes[3] = {kEllipsoid.a, kEllipsoid.b, kEllipsoid.c};
  for (int plane = 0; plane < 3; ++plane) {
    const int i = (plane + 1) % 3, j = (plane + 2) % 3;
    const double perimeter = 2 * std::numbers::pi * std::max(axes[i], axes[j]);
    const int n = static_cast<int>(std::ceil(perimeter / step));
    for (int s = 0; s < n; ++s) {
      const double t = 2 * std::numbers::pi * s / n;
      double p[3] = {0, 0, 0};
      p[i] = axes[i] * std::cos(t);
      p[j] = axes[j] * std::sin(t);
      ex.ridge_points.insert(ex.ridge_points.end(), p, p + 3);
    }
  }
  ex.ridge_reference = "the three principal sections x = 0, y = 0, z = 0 (exact)";
  return ex;
}

Exact exact_bezier(const std::string& surf_file, int resolution) {
  namespace ps = jetridge::polysurf;
  Exact ex;
  const ps::Surface s = ps::read_surface_file(surf_file);
  for (const ps::Umbilic& u : ps::umbilics(s).umbilics) {
    const double uu = ((u.box.u0 + u.box.u1) / ps::Rational(2)).to_double();
    const double vv = ((u.box.v0 + u.box.v1) / ps::Rational(2)).to_double();
    ex.umbilics.push_back({{uu, vv, kBezier.value(uu, vv)}, bezier_index(uu, vv)});
  }
  ps::PlotOptions po;
  po.resolution = resolution;
  const ps::CertifiedPlot plot = ps::certified_plot(ps::ridge_curve(s), s.domain, po);
  const double u0 = s.domain.u0.to_double(), u1 = s.domain.u1.to_double();
  const double v0 = s.domain.v0.to_double(), v1 = s.domain.v1.to_double();
  for (const ps::LitPixel& p : plot.lit_pixels()) {
    const double u = u0 + (u1 - u0) * (p.i + 0.5) / resolution, v = v0 + (v1 - v0) * (p.j + 0.5) / resolution;
    ex.ridge_points.insert(ex.ridge_points.end(), {u, v, kBezier.value(u, v)});
  }
  ex.ridge_reference = "P = 0, certified plot at " + std::to_string(resolution) + "^2 (pixel centres on the surface)";
  return ex;
}

Exact exact_blend(const std::string& cli, std::size_t reference_vertices, std::uint64_t seed, double step,
                  const fs::path& work, int threads) {
  Exact ex;
  jetridge::SurfaceMesherCriteria c = jetridge::blend_criteria(reference_vertices);
  c.seed = seed;
  const TriMesh fine = jetridge::blend_mesh(kBlend, c);
  for (const jetridge::ImplicitUmbilic& u : jetridge::find_umbilics(kBlend, fine)) ex.umbilics.push_back({u.position, u.index});
  const std::string path = (work / "blend-reference.off").string();
  jetridge::write_off(path, jetridge::view(fine));
  const Found f = run_jetridge(cli, path, fine.num_vertices(), "", threads, (work / "blend-reference").string(), false);
  if (f.status != "ok") throw std::runtime_error("blend reference: " + f.status);
  ex.ridge_points = densify(f.lines, step);
  ex.ridge_reference = "jetridge's defaults on a noise-free regular mesh of " + std::to_string(fine.num_vertices()) +
                       " vertices (" + std::to_string(f.lines.size()) + " lines)";
  return ex;
}

void usage() {
  std::fprintf(stderr,
               "usage: noise_sweep [--surfaces ellipsoid,bezier,blend] [--meshings regular,irregular]\n"
               "                   [--noise 0,0.005,0.01,0.02,0.05] [--config OPTIONS]... [--no-cgal]\n"
               "                   [--vertices 40000] [--seed 1] [--threads 1] [--tolerance 2]\n"
               "                   [--umbilic-tolerance 3] [--plot-resolution 2048] [--reference-vertices N]\n"
               "                   [--jetridge PATH] [--workdir DIR] [--json FILE] [--quick]\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> surfaces{"ellipsoid", "bezier", "blend"}, meshings{"regular", "irregular"};
  std::vector<double> noise{0, 0.005, 0.01, 0.02, 0.05};
  std::vector<std::string> configs;
  bool configs_given = false, cgal = true, quick = false;
  std::size_t vertices = 40000, reference_vertices = 0;
  std::uint64_t seed = 1;
  int threads = 1, plot_resolution = 2048;
  double tolerance = 2, umbilic_tolerance = 3;
  std::string cli = NOISE_SWEEP_CLI, json_path, workdir;
  bool vertices_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "noise_sweep: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--surfaces") surfaces = split(next());
    else if (a == "--meshings") meshings = split(next());
    else if (a == "--noise") {
      noise.clear();
      for (const std::string& x : split(next())) noise.push_back(std::strtod(x.c_str(), nullptr));
    } else if (a == "--config") {
      if (!configs_given) configs.clear();
      configs_given = true;
      configs.push_back(next());
    } else if (a == "--no-cgal") cgal = false;
    else if (a == "--vertices") vertices = std::strtoull(next().c_str(), nullptr, 10), vertices_given = true;
    else if (a == "--reference-vertices") reference_vertices = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--seed") seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--threads") threads = std::max(1, std::atoi(next().c_str()));
    else if (a == "--tolerance") tolerance = std::strtod(next().c_str(), nullptr);
    else if (a == "--umbilic-tolerance") umbilic_tolerance = std::strtod(next().c_str(), nullptr);
    else if (a == "--plot-resolution") plot_resolution = std::atoi(next().c_str());
    else if (a == "--jetridge") cli = next();
    else if (a == "--workdir") workdir = next();
    else if (a == "--json") json_path = next();
    else if (a == "--quick") quick = true;
    else if (a == "-h" || a == "--help") return usage(), 0;
    else {
      std::fprintf(stderr, "noise_sweep: unknown argument %s\n", a.c_str());
      usage();
      return 2;
    }
  }
  if (!configs_given) configs = {"", "--radius auto"};
  if (quick) {
    if (!vertices_given) vertices = 6000;
    plot_resolution = std::min(plot_resolution, 1024);
  }
  if (reference_vertices == 0) reference_vertices = 4 * vertices;
  if (!(tolerance > 0 && umbilic_tolerance > 0) || vertices < 500 || plot_resolution < 64) {
    std::fprintf(stderr, "noise_sweep: tolerances must be positive, --vertices >= 500, --plot-resolution >= 64\n");
    return 2;
  }
  for (const std::string& s : surfaces) kind_of(s);
  for (const std::string& m : meshings)
    if (m != "regular" && m != "irregular") {
      std::fprintf(stderr, "noise_sweep: unknown meshing %s (regular, irregular)\n", m.c_str());
      return 2;
    }
  if (!fs::exists(cli)) {
    std::fprintf(stderr, "noise_sweep: no jetridge CLI at %s (build jetridge_cli, or --jetridge PATH)\n", cli.c_str());
    return 2;
  }
  const fs::path work = workdir.empty() ? fs::temp_directory_path() / ("noise_sweep." + std::to_string(getpid()))
                                        : fs::path(workdir);
  fs::create_directories(work);

  std::printf("noise_sweep: CGAL %s, about %zu vertices, seed %llu, %d jetridge thread(s), tolerance %g mean edges "
              "(umbilics %g), work dir %s\n",
              CGAL_VERSION_STR, vertices, static_cast<unsigned long long>(seed), threads, tolerance, umbilic_tolerance,
              work.c_str());
  json J;
  J["cgal_version"] = CGAL_VERSION_STR;
  J["vertices"] = vertices;
  J["seed"] = seed;
  J["threads"] = threads;
  J["tolerance_mean_edges"] = tolerance;
  J["umbilic_tolerance_mean_edges"] = umbilic_tolerance;
  J["noise"] = noise;
  J["configs"] = configs;
  J["runs"] = json::array();

  struct Row {
    std::string surface, meshing, method, status;
    std::size_t V;
    double sigma;
    Measure m;
    std::size_t exact_umbilics;
    double exact_index_sum;
  };
  std::vector<Row> rows;
  std::map<std::string, std::string> references;
  struct MeshRow {
    std::string surface, meshing;
    std::size_t V;
    double edge, off, chance;
  };
  std::vector<MeshRow> mesh_rows;

  for (const std::string& sname : surfaces) {
    const Kind kind = kind_of(sname);
    for (const std::string& meshing : meshings) {
      const double t0 = now();
      const TriMesh clean = make_mesh(kind, meshing == "irregular", vertices, seed);
      const double edge = jetridge::mean_edge_length(jetridge::view(clean));
      const std::vector<jetridge::ExactQuantities> q = exact_at_vertices(kind, clean);
      const std::vector<double> normals = normals_of(kind, clean);
      double off = 0;  // RMS distance of the clean vertices to the surface, per mean edge
      if (const jetridge::ImplicitSurface* s = implicit(kind)) {
        for (std::size_t v = 0; v < clean.num_vertices(); ++v) {
          const double d = s->distance_estimate(&clean.positions[3 * v]);
          off += d * d;
        }
        off = std::sqrt(off / static_cast<double>(clean.num_vertices())) / edge;
      }
      std::fprintf(stderr, "%s %s: %zu vertices, mean edge %.5g, vertices off the surface by %.3g %% of an edge (RMS), %.1f s\n",
                   sname.c_str(), meshing.c_str(), clean.num_vertices(), edge, 100 * off, now() - t0);
      // The exact references, once per surface (the blend's from a fine mesh; sampled finely
      // against the tolerance of this meshing's edge).
      static std::map<std::string, Exact> exacts;
      if (!exacts.count(sname)) {
        const double step = tolerance * edge / 10;
        const double te = now();
        if (kind == Kind::ellipsoid) exacts[sname] = exact_ellipsoid(step);
        else if (kind == Kind::bezier)
          exacts[sname] = exact_bezier(std::string(NOISE_SWEEP_SOURCE_DIR) + "/examples/bezier44_height.surf", plot_resolution);
        else exacts[sname] = exact_blend(cli, reference_vertices, seed, step, work, threads);
        references[sname] = exacts[sname].ridge_reference;
        double isum = 0;
        for (const Umb& u : exacts[sname].umbilics) isum += u.index;
        std::fprintf(stderr, "%s: exact %zu umbilics (index sum %+g), ridges: %s, %zu samples (%.1f s)\n", sname.c_str(),
                     exacts[sname].umbilics.size(), isum, exacts[sname].ridge_reference.c_str(),
                     exacts[sname].ridge_points.size() / 3, now() - te);
        json eu = json::array();
        for (const Umb& u : exacts[sname].umbilics) eu.push_back({{"position", u.p}, {"index", u.index}});
        J["exact"][sname] = {{"umbilics", eu}, {"ridge_reference", exacts[sname].ridge_reference},
                             {"ridge_samples", exacts[sname].ridge_points.size() / 3}};
      }
      const Exact& ex = exacts[sname];
      // The "near" of lines drawn anywhere: the share of the vertices within the tolerance of the exact ridges.
      double chance = NAN;
      if (!ex.ridge_points.empty()) {
        const PointGrid g(ex.ridge_points, tolerance * edge);
        std::size_t in = 0;
        for (std::size_t v = 0; v < clean.num_vertices(); ++v) in += g.any_within(&clean.positions[3 * v]);
        chance = static_cast<double>(in) / static_cast<double>(clean.num_vertices());
      }
      mesh_rows.push_back({sname, meshing, clean.num_vertices(), edge, off, chance});
      J["meshes"].push_back({{"surface", sname}, {"meshing", meshing}, {"vertices", clean.num_vertices()},
                             {"mean_edge", edge}, {"vertices_off_surface_rms_per_edge", off},
                             {"vertices_near_exact_ridges", chance}});
      double exact_sum = 0;
      for (const Umb& u : ex.umbilics) exact_sum += u.index;

      for (std::size_t level = 0; level < noise.size(); ++level) {
        const double sigma = noise[level];
        TriMesh noisy = clean;
        jetridge::perturb_along_normals(noisy, normals, sigma, seed);
        const std::string name = sname + "-" + meshing + "-" + fmt("%g", 100 * sigma) + "pc";
        const std::string mesh_path = (work / (name + ".off")).string();
        jetridge::write_off(mesh_path, jetridge::view(noisy));
        auto record = [&](const std::string& method, const std::string& config, const Found& f) {
          Row row{sname, meshing, method, f.status, noisy.num_vertices(), sigma, {}, ex.umbilics.size(), exact_sum};
          json j = {{"surface", sname},  {"meshing", meshing}, {"vertices", noisy.num_vertices()},
                    {"mean_edge", edge}, {"noise", sigma},     {"method", method},
                    {"status", f.status}, {"mesh", mesh_path}, {"seconds", f.seconds},
                    {"clean_vertices_off_surface_rms_per_edge", off}};
          if (!config.empty() || method != "cgal") j["config"] = config;
          if (f.status == "ok") {
            row.m = measure(f, ex, q, edge, tolerance, umbilic_tolerance);
            j["measures"] = measure_json(row.m);
            j["curvature_status"] = f.curvature_status;
            j["report"] = f.extra;
          }
          std::fprintf(stderr, "  %s %-22s %s: %zu umbilics (sum %+g, %zu matched), %zu lines, near %.3f, k1 %.3g, %.1f s\n",
                       name.c_str(), method.c_str(), f.status.c_str(), row.m.umbilics, row.m.index_sum, row.m.matched,
                       row.m.lines, row.m.near, row.m.k1_err, f.seconds);
          rows.push_back(row);
          J["runs"].push_back(j);
        };
        for (std::size_t c = 0; c < configs.size(); ++c) {
          const std::string stem = (work / (name + ".c" + std::to_string(c))).string();
          const Found f = run_jetridge(cli, mesh_path, noisy.num_vertices(), configs[c], threads, stem, true);
          record("jetridge " + (configs[c].empty() ? std::string("(defaults)") : configs[c]), configs[c], f);
        }
        if (cgal) record("cgal", "", run_cgal(noisy));
      }
    }
  }

  // ---- the table (markdown)
  std::printf("\nExact references: ");
  for (const auto& [s, r] : references) std::printf("%s: %s; ", s.c_str(), r.c_str());
  std::printf("\nTolerances: ridges %g, umbilics %g mean edge lengths. near = share of the reported ridge length "
              "within the tolerance of the exact ridges; covered = share of the exact ridges within it of a reported "
              "line; k1, k2: median relative errors.\n\n",
              tolerance, umbilic_tolerance);
  std::printf("| surface | mesh | V | σ | method | umbilics (exact) | index sum (exact) | matched | lines | near | covered "
              "| k1 err | k2 err |\n|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  auto pct = [](double x) { return std::isfinite(x) ? fmt("%.1f %%", 100 * x) : std::string("–"); };
  for (const Row& r : rows) {
    std::printf("| %s | %s | %zu | %s %% | %s | ", r.surface.c_str(), r.meshing.c_str(), r.V, fmt("%g", 100 * r.sigma).c_str(),
                r.method.c_str());
    if (r.status != "ok") {
      std::printf("%s | | | | | | | |\n", r.status.c_str());
      continue;
    }
    std::printf("%zu (%zu) | %+g (%+g) | %zu/%zu | %zu | %s | %s | %s | %s |\n", r.m.umbilics, r.exact_umbilics,
                r.m.index_sum, r.exact_index_sum, r.m.matched, r.exact_umbilics, r.m.lines, pct(r.m.near).c_str(),
                pct(r.m.covered).c_str(), pct(r.m.k1_err).c_str(), pct(r.m.k2_err).c_str());
  }
  std::printf("\n| surface | mesh | V | mean edge | vertices off the surface (RMS, noise-free) | vertices within the "
              "tolerance of the exact ridges |\n|---|---|---:|---:|---:|---:|\n");
  for (const MeshRow& r : mesh_rows)
    std::printf("| %s | %s | %zu | %.4g | %s of an edge | %s |\n", r.surface.c_str(), r.meshing.c_str(), r.V, r.edge,
                (r.off > 1e-9 ? fmt("%.2f %%", 100 * r.off) : std::string("0 (rounding)")).c_str(), pct(r.chance).c_str());
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << J.dump(1) << "\n";
    if (!out) {
      std::fprintf(stderr, "noise_sweep: cannot write %s\n", json_path.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", json_path.c_str());
  }
  return 0;
}
