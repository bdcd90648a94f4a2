// ridge_bench — jetridge's and CGAL's whole ridge pipelines, side by side.
//
//   cmake --build build --target ridge_bench && build/bench/ridge_bench [--json FILE]
//
// Each pipeline goes from an OFF file to a text file of polylines, in five timed stages:
//   read      CGAL: CGAL::IO::read_OFF into a CGAL::Surface_mesh<Point_3> (Simple_cartesian<double>);
//             jetridge: read_mesh.
//   jets      degree 4, Monge degree 4, every vertex. CGAL: unit face normals, then per vertex whole
//             rings collected on the Surface_mesh (halfedge circulators, a visit stamp per vertex) until
//             more than 15 points — jetridge's default rule —, Monge_via_jet_fitting(4, 4),
//             comply_wrt_given_normal(mean of the unit face normals), k1 k2 b0 b3 d1 d2 P1 P2 stored in
//             Surface_mesh property maps. jetridge: estimate_mesh(TriMesh) (adjacency, normals, rings,
//             fits). The two collect the same point sets: a separate check process compares them.
//   ridges    CGAL: Ridge_approximation::compute_max_ridges, compute_min_ridges and compute_crest_ridges,
//             Ridge_order_3. jetridge: extract_ridges(tag 3) without its umbilic stage (edge topology,
//             crossings, segments, lines with strength, sharpness, crest flag, turning and purple points).
//   umbilics  CGAL: compute_umbilics(size 3). jetridge: extract_ridges' umbilic stage (umbilic_patch 3).
//   write     CGAL: every ridge line as "type strength sharpness x y z x y z ..." and every umbilic as
//             "umbilic type x y z", 17 digits; jetridge: write_ridges_obj (OBJ text, 17 digits), or where
//             the library has no ridge writer yet, the same text format as CGAL's.
// CGAL runs on one thread (it has no other); jetridge with --threads (default 1,2).
//
// Every run is a process of its own (this program re-executed with --child), so its peak memory is
// clean: VmHWM at the end minus VmRSS before reading, from /proc/self/status. The runs of a mesh are
// interleaved (cgal, jet t1, jet t2, cgal, ...) --reps times; tables give medians and ratios of medians.
//
// Meshes: the (4,4) Bézier height field on the 245 x 245 grid (written once to an OFF file in full
// precision: both readers read doubles and see the same numbers), CGAL's armadillo, bunny00 and fandisk. Scaling: the Bézier grid at about 15k, 60k, 240k and
// 1M vertices; CGAL only up to --max-cgal-vertices.
//
// CGAL is used only here, never by the library.
#include "../apps/huge_pages.hpp"
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/ridges.hpp>
#if __has_include(<jetridge/ridge_io.hpp>) && !defined(RIDGE_BENCH_TEXT_WRITER)
#include <jetridge/ridge_io.hpp>
#define RIDGE_BENCH_HAVE_RIDGE_IO 1
#endif
#include <jetridge/surfaces.hpp>

#include "cgal_ridges.hpp"

#include <CGAL/version.h>

#include <nlohmann/json.hpp>
#include <omp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

// ------------------------------------------------------------------ utilities
double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double loadavg() {
  std::ifstream in("/proc/loadavg");
  double l = NAN;
  in >> l;
  return l;
}
// A "VmRSS:" or "VmHWM:" line of /proc/self/status, in kB.
long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
  return -1;
}
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

using namespace cgal_ridges;  // CGAL's pipeline and its parameters (kDegree, kMorePoints, kUmbilicPatch)

// Stage timer: wall seconds per named stage, in order.
// Also the process's peak resident memory (VmHWM, kB) at the end of each stage.
// --binary-output (passed to the children in the environment): both pipelines write
// their polylines in binary (jetridge: binary PLY; CGAL: raw doubles) instead of text.
bool binary_output() {
  const char* e = std::getenv("RIDGE_BENCH_BINARY");
  return e && e[0] == '1';
}

struct Stages {
  std::vector<std::pair<std::string, double>> s;
  json hwm = json::object();
  json cpu = json::object();  // process CPU time per lap (all threads); less disturbed by other jobs than wall time
  double t0 = now(), c0 = cpu_now();
  void lap(const char* name) {
    const double t1 = now(), c1 = cpu_now();
    s.emplace_back(name, t1 - t0);
    hwm[name] = status_kb("VmHWM:");
    cpu[name] = c1 - c0;
    t0 = t1, c0 = c1;
  }
  void add(const std::string& name, double seconds) {
    s.emplace_back(name, seconds);
    hwm[name] = status_kb("VmHWM:");
  }
  // Restarts the clocks after add()s, attributing the CPU time since the last lap to `name`.
  void restart(const std::string& name) {
    const double c1 = cpu_now();
    cpu[name] = c1 - c0;
    t0 = now(), c0 = c1;
  }
  json to_json() const {
    json j = json::object();
    for (const auto& [k, v] : s) j[k] = v;
    return j;
  }
};

// ------------------------------------------------------------------ CGAL side
// Types, rings, jets and names: cgal_ridges.hpp (shared with noise_sweep).

json run_cgal(const std::string& input, const std::string& output) {
  Stages st;
  Mesh m;
  {
    std::ifstream in(input);
    if (!in || !CGAL::IO::read_OFF(in, m) || m.is_empty()) throw std::runtime_error("CGAL cannot read " + input);
  }
  st.lap("read");
  CgalQuantities q = cgal_jets(m);
  st.lap("jets");

  std::vector<CgalRidgeLine*> lines;
  double t_ridges = now();
  CGAL::Ridge_approximation<Mesh, FTMap, VectorMap> ridges(m, q.k1, q.k2, q.b0, q.b3, q.d1, q.d2, q.P1, q.P2);
  auto out_lines = std::back_inserter(lines);
  double t = now();
  ridges.compute_max_ridges(out_lines, CGAL::Ridge_order_3);
  const double t_max = now() - t;
  t = now();
  ridges.compute_min_ridges(out_lines, CGAL::Ridge_order_3);
  const double t_min = now() - t;
  t = now();
  ridges.compute_crest_ridges(out_lines, CGAL::Ridge_order_3);
  const double t_crest = now() - t;
  st.add("ridges", now() - t_ridges);
  st.restart("ridges");

  std::vector<CgalUmbilic*> umbilics;
  CGAL::compute_umbilics(m, q.k1, q.k2, q.d1, q.d2, std::back_inserter(umbilics), kUmbilicPatch);
  st.lap("umbilics");

  if (binary_output()) {
    // Per line: int32 type, double strength, sharpness, int32 point count, 3 doubles per point;
    // per umbilic: int32 -1 - type, 3 doubles. Native byte order, built in memory, written at once.
    std::string b;
    auto put = [&](auto v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); };
    for (const CgalRidgeLine* l : lines) {
      put(static_cast<std::int32_t>(l->line_type()));
      put(static_cast<double>(l->strength()));
      put(static_cast<double>(l->sharpness()));
      put(static_cast<std::int32_t>(l->line()->size()));
      for (const auto& [h, w] : *l->line()) {
        const Point x = CGAL::barycenter(m.point(m.source(h)), w, m.point(m.target(h)));
        put(x.x()), put(x.y()), put(x.z());
      }
    }
    for (const CgalUmbilic* u : umbilics) {
      put(static_cast<std::int32_t>(-1 - static_cast<int>(u->umbilic_type())));
      const Point& x = m.point(u->vertex());
      put(x.x()), put(x.y()), put(x.z());
    }
    std::ofstream out(output, std::ios::binary);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
    if (!out) throw std::runtime_error("cannot write " + output);
  } else {
    std::ofstream out(output);
    out.precision(17);
    for (const CgalRidgeLine* l : lines) {
      out << static_cast<int>(l->line_type()) << ' ' << l->strength() << ' ' << l->sharpness();
      for (const auto& [h, w] : *l->line()) {
        // The crossing on halfedge p -> q at barycentric weight w of p.
        const Point& p = m.point(m.source(h));
        const Point& r = m.point(m.target(h));
        out << ' ' << CGAL::barycenter(p, w, r);
      }
      out << '\n';
    }
    for (const CgalUmbilic* u : umbilics)
      out << "umbilic " << static_cast<int>(u->umbilic_type()) << ' ' << m.point(u->vertex()) << '\n';
    if (!out) throw std::runtime_error("cannot write " + output);
  }
  st.lap("write");

  json found;
  std::map<std::string, std::size_t> nlines, nsegments;
  for (const CgalRidgeLine* l : lines) {
    ++nlines[cgal_ridge_name(l->line_type())];
    nsegments[cgal_ridge_name(l->line_type())] += l->line()->size() - 1;
  }
  std::map<std::string, std::size_t> numb;
  json umb = json::array();
  for (const CgalUmbilic* u : umbilics) {
    ++numb[cgal_umbilic_name(u->umbilic_type())];
    const Point& p = m.point(u->vertex());
    umb.push_back({{"position", {p.x(), p.y(), p.z()}}, {"type", cgal_umbilic_name(u->umbilic_type())}});
  }
  found["lines"] = nlines;
  found["segments"] = nsegments;
  found["umbilics"] = umbilics.size();
  found["umbilic_types"] = numb;
  found["umbilic_list"] = umb;
  found["unfitted_vertices"] = q.too_few;
  for (CgalRidgeLine* l : lines) delete l;
  for (CgalUmbilic* u : umbilics) delete u;

  json r;
  r["pipeline"] = "cgal";
  r["threads"] = 1;
  r["vertices"] = m.number_of_vertices();
  r["faces"] = m.number_of_faces();
  r["stages"] = st.to_json();
  r["hwm_kb_after"] = st.hwm;
  r["stages_cpu"] = st.cpu;
  r["ridge_substages"] = {{"max", t_max}, {"min", t_min}, {"crest", t_crest}};
  r["found"] = found;
  return r;
}

// ------------------------------------------------------------------ jetridge side
json run_jetridge(const std::string& input, const std::string& output, int threads) {
  using namespace jetridge;
  omp_set_num_threads(threads);
  Stages st;
  const TriMesh mesh = read_mesh(input);
  st.lap("read");
  EstimateOptions eo;
  eo.jet.degree = kDegree;
  eo.jet.monge_degree = kDegree;
  eo.neighborhood = {NeighborhoodRule::Kind::at_least, kMorePoints, 0};
  eo.threads = threads;
  const std::vector<MongeForm> monge = estimate_mesh(mesh, eo);
  st.lap("jets");
  RidgeOptions ro;
  ro.tag = 3;
  ro.umbilic_patch = kUmbilicPatch;
  ro.threads = threads;
  const RidgeReport report = extract_ridges(view(mesh), monge, ro);
  const double t_extract = now() - st.t0;
  double t_umb = 0;
  json sub = json::object();
  for (const auto& [stage, s] : report.timings_s) {
    sub[stage] = s;
    if (stage == "umbilics") t_umb = s;
  }
  st.add("ridges", t_extract - t_umb);
  st.add("umbilics", t_umb);
  st.restart("ridges+umbilics");
#ifdef RIDGE_BENCH_HAVE_RIDGE_IO
  if (binary_output()) write_ridges_ply(output, report, /*binary=*/true);
  else write_ridges_obj(output, report);
  const char* writer = binary_output() ? "write_ridges_ply (binary)" : "write_ridges_obj";
#else
  {
    std::ofstream out(output);
    out.precision(17);
    for (const RidgeLine& l : report.lines) {
      out << to_string(l.color) << ' ' << to_string(l.type) << ' ' << l.strength << ' ' << l.sharpness;
      for (double x : l.points) out << ' ' << x;
      out << '\n';
    }
    for (const Umbilic& u : report.umbilics)
      out << "umbilic " << to_string(u.kind) << ' ' << u.position[0] << ' ' << u.position[1] << ' ' << u.position[2]
          << '\n';
    if (!out) throw std::runtime_error("cannot write " + output);
  }
  const char* writer = "text (as CGAL's)";
#endif
  st.lap("write");

  json found;
  std::map<std::string, std::size_t> nlines, nsegments, ntypes;
  std::size_t crest = 0;
  for (const RidgeLine& l : report.lines) {
    ++nlines[std::string(to_string(l.color)) + "_" + to_string(l.type)];
    crest += l.crest;
    // Segments per colour class (blue/red, elliptic/hyperbolic): one type per segment.
    const std::string c = to_string(l.color);
    if (!l.segment_types.empty()) {
      for (RidgeType t : l.segment_types) ++nsegments[c + "_" + to_string(t)];
    } else if (l.num_points() > 1) {
      nsegments[c + "_" + to_string(l.type)] += l.num_points() - 1;
    }
  }
  json umb = json::array();
  for (const Umbilic& u : report.umbilics) {
    ++ntypes[to_string(u.kind)];
    umb.push_back({{"position", u.position}, {"type", to_string(u.kind)}, {"index", u.index}, {"ridges", u.ridges}});
  }
  found["lines"] = nlines;
  found["segments"] = nsegments;
  found["crest_lines"] = crest;
  found["umbilics"] = report.umbilics.size();
  found["umbilic_types"] = ntypes;
  found["umbilic_list"] = umb;
  found["purple_points"] = report.purple_points.size();
  found["turning_points"] = report.turning_points.size();
  found["odd_triangles"] = report.odd_triangles;
  std::size_t lowered = 0;
  for (const MongeForm& f : monge) lowered += (f.flags & (monge_flag::degree_lowered | monge_flag::failed)) != 0;
  found["jets_lowered_or_failed"] = lowered;

  json r;
  r["pipeline"] = "jetridge";
  r["threads"] = threads;
  r["vertices"] = mesh.num_vertices();
  r["faces"] = mesh.num_faces();
  r["stages"] = st.to_json();
  r["hwm_kb_after"] = st.hwm;
  r["stages_cpu"] = st.cpu;
  r["ridge_substages"] = sub;
  r["found"] = found;
  r["writer"] = writer;
  return r;
}

// Do CGAL's ring walk and jetridge's RingCollector collect the same point sets?
json run_check(const std::string& input) {
  using namespace jetridge;
  const TriMesh tm = read_mesh(input);
  Mesh m;
  std::ifstream in(input);
  if (!CGAL::IO::read_OFF(in, m)) throw std::runtime_error("CGAL cannot read " + input);
  if (m.number_of_vertices() != tm.num_vertices()) throw std::runtime_error("vertex counts differ");
  const Csr adj = vertex_adjacency(tm.triangles, tm.num_vertices(), 1);
  RingCollector rc(tm.num_vertices());
  CgalRings cr(m);
  std::vector<index_t> a;
  std::vector<vertex_descriptor> b;
  std::vector<index_t> bi;
  std::size_t differ = 0, total = 0;
  for (vertex_descriptor v : m.vertices()) {
    rc.collect(adj, tm.positions, static_cast<index_t>(v.idx()), {NeighborhoodRule::Kind::at_least, kMorePoints, 0}, a);
    cr.collect(v, kMorePoints, b);
    bi.clear();
    for (vertex_descriptor w : b) bi.push_back(static_cast<index_t>(w.idx()));
    std::sort(a.begin(), a.end());
    std::sort(bi.begin(), bi.end());
    differ += a != bi;
    total += a.size();
  }
  return {{"vertices", tm.num_vertices()}, {"neighbourhoods_differing", differ},
          {"mean_points", static_cast<double>(total) / static_cast<double>(tm.num_vertices())}};
}

int child_main(const std::string& kind, const std::string& input, const std::string& output,
               const std::string& result, int threads) {
  // The same start for both pipelines, as the jetridge CLI makes it for itself: with the
  // huge-page tunables, the heap aligned to a huge page (before the clock starts).
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb=1")) align_heap_to_huge_page();
  const long rss0 = status_kb("VmRSS:");
  const double w0 = now(), c0 = cpu_now();
  json r;
  try {
    if (kind == "cgal") r = run_cgal(input, output);
    else if (kind == "jetridge") r = run_jetridge(input, output, threads);
    else r = run_check(input);
  } catch (const std::exception& e) {
    r = {{"error", e.what()}};
  }
  r["total_wall"] = now() - w0;
  r["total_cpu"] = cpu_now() - c0;
  r["rss_start_kb"] = rss0;
  r["hwm_kb"] = status_kb("VmHWM:");
  std::error_code ec;
  r["output_bytes"] = output.empty() ? 0 : static_cast<std::uintmax_t>(fs::file_size(output, ec));
  std::ofstream(result) << r.dump() << "\n";
  return r.contains("error") ? 1 : 0;
}

// ------------------------------------------------------------------ the orchestrator
std::string self_exe;

// Runs this program with --child in a process of its own; returns its result.
json spawn(const std::string& kind, const std::string& input, const std::string& output, const std::string& result,
           int threads) {
  std::vector<std::string> args{self_exe,  "--child", kind,      "--input", input, "--output", output,
                                "--result", result,   "--threads", std::to_string(threads)};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  fs::remove(result);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execv(self_exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  json r;
  std::ifstream in(result);
  if (in) {
    try {
      in >> r;
    } catch (...) {
      r = {{"error", "unreadable result"}};
    }
  } else {
    r = {{"error", "no result (exit status " + std::to_string(status) + ")"}};
  }
  r["child_user_s"] = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec;
  r["child_sys_s"] = ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  r["child_maxrss_kb"] = ru.ru_maxrss;
  return r;
}

struct Row {
  Row(std::string n, std::string p) : name(std::move(n)), path(std::move(p)) {}
  std::string name, path;
  std::size_t vertices = 0, faces = 0;
  bool cgal = true;
  json check;
  // Per pipeline key ("cgal", "jet1", "jet2", ...): one result per repetition.
  std::map<std::string, std::vector<json>> runs;
  std::vector<double> load;
};

std::vector<std::string> stage_names{"read", "jets", "ridges", "umbilics", "write"};

double stage_of(const json& r, const std::string& stage) {
  if (!r.contains("stages") || !r["stages"].contains(stage)) return NAN;
  return r["stages"][stage].get<double>();
}
double sum_stages(const json& r) {
  double s = 0;
  for (const std::string& n : stage_names) s += stage_of(r, n);
  return s;
}
std::vector<double> values(const std::vector<json>& runs, const std::function<double(const json&)>& f) {
  std::vector<double> v;
  for (const json& r : runs)
    if (!r.contains("error")) v.push_back(f(r));
  return v;
}
double med_stage(const Row& row, const std::string& key, const std::string& stage) {
  auto it = row.runs.find(key);
  if (it == row.runs.end()) return NAN;
  return median(values(it->second, [&](const json& r) { return stage == "total" ? sum_stages(r) : stage_of(r, stage); }));
}
double med_cpu(const Row& row, const std::string& key) {
  auto it = row.runs.find(key);
  if (it == row.runs.end()) return NAN;
  // The pipeline's own CPU time (all threads), measured inside the child: without the
  // process's start and exit (about 13 ms here), which rusage would add.
  return median(values(it->second, [](const json& r) { return r["total_cpu"].get<double>(); }));
}
// Peak memory of the pipeline: VmHWM - VmRSS before reading, MiB; median over repetitions.
double med_peak_mib(const Row& row, const std::string& key) {
  auto it = row.runs.find(key);
  if (it == row.runs.end()) return NAN;
  return median(values(it->second, [](const json& r) {
    return (r["hwm_kb"].get<double>() - r["rss_start_kb"].get<double>()) / 1024.0;
  }));
}
const json* first_ok(const Row& row, const std::string& key) {
  auto it = row.runs.find(key);
  if (it == row.runs.end()) return nullptr;
  for (const json& r : it->second)
    if (!r.contains("error")) return &r;
  return nullptr;
}

void run_row(Row& row, const std::vector<int>& threads, int reps, const fs::path& work) {
  const std::string stem = (work / row.name).string();
  row.check = spawn("check", row.path, "", stem + ".check.json", 1);
  std::fprintf(stderr, "%s: neighbourhoods %s\n", row.name.c_str(), row.check.dump().c_str());
  for (int r = 0; r < reps; ++r) {
    row.load.push_back(loadavg());
    std::string line;
    char buf[128];
    if (row.cgal) {
      json res = spawn("cgal", row.path, stem + (binary_output() ? ".cgal.bin" : ".cgal.txt"), stem + ".result.json", 1);
      std::snprintf(buf, sizeof buf, " cgal %.3fs", res.contains("error") ? NAN : sum_stages(res));
      line += buf;
      if (res.contains("error")) line += " (" + res["error"].get<std::string>() + ")";
      row.runs["cgal"].push_back(std::move(res));
    }
    for (int t : threads) {
      json res = spawn("jetridge", row.path, stem + (binary_output() ? ".jet.ply" : ".jet.obj"), stem + ".result.json", t);
      std::snprintf(buf, sizeof buf, " jet%d %.3fs", t, res.contains("error") ? NAN : sum_stages(res));
      line += buf;
      if (res.contains("error")) line += " (" + res["error"].get<std::string>() + ")";
      row.runs["jet" + std::to_string(t)].push_back(std::move(res));
    }
    std::fprintf(stderr, "  %s rep %d/%d (load %.2f):%s\n", row.name.c_str(), r + 1, reps, row.load.back(), line.c_str());
  }
  if (const json* j = first_ok(row, "jet" + std::to_string(threads.front()))) {
    row.vertices = (*j)["vertices"].get<std::size_t>();
    row.faces = (*j)["faces"].get<std::size_t>();
  } else if (const json* c = first_ok(row, "cgal")) {
    row.vertices = (*c)["vertices"].get<std::size_t>();
    row.faces = (*c)["faces"].get<std::size_t>();
  }
}

// The Bézier grid with (n+1)^2 vertices, written once (shortest round-trip decimals: exact doubles).
std::string bezier_file(int n, const fs::path& work) {
  const fs::path p = work / ("bezier44_" + std::to_string(n + 1) + ".off");
  if (fs::exists(p)) return p.string();
  jetridge::TriMesh g = jetridge::height_field_grid(jetridge::HeightField{jetridge::HeightField::Kind::bezier44}, 0, 1,
                                                    0, 1, n, n);
  jetridge::write_off(p.string(), view(g));
  return p.string();
}

void usage() {
  std::fprintf(stderr,
               "usage: ridge_bench [--reps R] [--threads 1,2] [--meshes armadillo,bunny00,fandisk] [--data DIR]\n"
               "                   [--no-meshes] [--no-scaling] [--scaling 123,245,490,1000] [--scaling-reps R]\n"
               "                   [--max-cgal-vertices N] [--workdir DIR] [--json FILE] [--no-huge-pages]\n"
               "                   [--binary-output]\n");
}

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5, scaling_reps = 3;
  std::vector<int> threads{1, 2};
  std::vector<std::string> mesh_names = split(RIDGE_BENCH_MESHES);
  std::string data_dir = RIDGE_BENCH_DATA_DIR, json_path, workdir;
  std::vector<int> scaling{123, 245, 490, 1000};  // grid points per side: 15k, 60k, 240k, 1M vertices
  bool do_meshes = true, do_scaling = true, huge_pages = true;
  std::size_t max_cgal = 300000;
  std::string child, input, output, result;
  int child_threads = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "ridge_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    auto ints = [&](const std::string& s) {
      std::vector<int> v;
      for (const std::string& x : split(s)) v.push_back(std::atoi(x.c_str()));
      return v;
    };
    if (a == "--reps") reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--scaling-reps") scaling_reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--threads") threads = ints(next());
    else if (a == "--meshes") mesh_names = split(next());
    else if (a == "--data") data_dir = next();
    else if (a == "--no-meshes") do_meshes = false;
    else if (a == "--no-scaling") do_scaling = false;
    else if (a == "--no-huge-pages") huge_pages = false;
    else if (a == "--binary-output") setenv("RIDGE_BENCH_BINARY", "1", 1);
    else if (a == "--scaling") scaling = ints(next());
    else if (a == "--max-cgal-vertices") max_cgal = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--workdir") workdir = next();
    else if (a == "--json") json_path = next();
    else if (a == "--child") child = next();
    else if (a == "--input") input = next();
    else if (a == "--output") output = next();
    else if (a == "--result") result = next();
    else if (a == "--threads-child") child_threads = std::atoi(next().c_str());
    else if (a == "-h" || a == "--help") return usage(), 0;
    else {
      std::fprintf(stderr, "ridge_bench: unknown argument %s\n", a.c_str());
      usage();
      return 2;
    }
  }
  if (!child.empty()) return child_main(child, input, output, result, threads.empty() ? child_threads : threads.front());
  if (threads.empty()) threads = {1};

  self_exe = fs::read_symlink("/proc/self/exe").string();
  // Both pipelines run in the same malloc environment: the tunables the jetridge
  // CLI sets for itself (huge pages, a retaining heap), unless --no-huge-pages.
  if (huge_pages) setenv("GLIBC_TUNABLES", kMallocTunables, 1);
  else unsetenv("GLIBC_TUNABLES");
  const fs::path work = workdir.empty() ? fs::temp_directory_path() / ("ridge_bench." + std::to_string(getpid()))
                                        : fs::path(workdir);
  fs::create_directories(work);

  std::string cpu = "unknown";
  {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("model name", 0) == 0) {
        cpu = line.substr(line.find(':') + 2);
        break;
      }
  }
  std::printf("ridge_bench: CGAL %s, GCC %s, %ld cores online, %d repetitions (%d for scaling)\n"
              "CPU: %s; flags: %s (+ CGAL's -frounding-math on this file); work dir %s\n",
              CGAL_VERSION_STR, __VERSION__, sysconf(_SC_NPROCESSORS_ONLN), reps, scaling_reps, cpu.c_str(),
              RIDGE_BENCH_FLAGS, work.c_str());
  json J;
  J["cgal_version"] = CGAL_VERSION_STR;
  J["compiler"] = std::string("GCC ") + __VERSION__;
  J["huge_pages"] = huge_pages;
  J["output"] = binary_output() ? "binary" : "text";
  J["flags"] = RIDGE_BENCH_FLAGS;
  J["cpu"] = cpu;
  J["repetitions"] = reps;
  J["scaling_repetitions"] = scaling_reps;
  J["threads"] = threads;

  std::vector<std::string> keys{"cgal"};
  for (int t : threads) keys.push_back("jet" + std::to_string(t));
  const std::string j1 = "jet" + std::to_string(threads.front());

  std::vector<Row> rows, srows;
  if (do_meshes) {
    rows.emplace_back("bezier44_245", bezier_file(244, work));
    for (const std::string& n : mesh_names) {
      const std::string p = data_dir + "/" + n + ".off";
      if (!fs::exists(p)) {
        std::fprintf(stderr, "ridge_bench: skipping %s: %s not found\n", n.c_str(), p.c_str());
        continue;
      }
      rows.emplace_back(n, p);
    }
    for (Row& r : rows) run_row(r, threads, reps, work);
  }
  if (do_scaling) {
    for (int n : scaling) {
      Row r("bezier44_" + std::to_string(n), bezier_file(n - 1, work));
      r.cgal = static_cast<std::size_t>(n) * n <= max_cgal;
      run_row(r, threads, scaling_reps, work);
      srows.push_back(std::move(r));
    }
  }

  auto row_json = [&](const Row& r) {
    json j = {{"mesh", r.name}, {"path", r.path}, {"vertices", r.vertices}, {"faces", r.faces},
              {"load_average", r.load}, {"neighbourhood_check", r.check}};
    for (const auto& [k, v] : r.runs) j["runs"][k] = v;
    for (const std::string& k : keys) {
      if (!r.runs.count(k)) continue;
      json m;
      for (const std::string& s : stage_names) m[s] = med_stage(r, k, s);
      m["total"] = med_stage(r, k, "total");
      m["cpu"] = med_cpu(r, k);
      m["peak_mib"] = med_peak_mib(r, k);
      j["medians"][k] = m;
    }
    return j;
  };

  // ---- tables
  const double us = 1e6;
  if (!rows.empty()) {
    std::printf("\nWhole pipelines, medians of %d interleaved repetitions, wall time; load = 1-minute load average\n"
                "(median before a repetition); ms and (us/vertex)\n", reps);
    for (const Row& r : rows) {
      const double V = static_cast<double>(r.vertices);
      std::printf("\n%s: %zu vertices, %zu faces, load %.2f, neighbourhoods: %s\n", r.name.c_str(), r.vertices, r.faces,
                  median(r.load), r.check.dump().c_str());
      std::printf("  %-9s", "stage");
      for (const std::string& k : keys) std::printf(" %20s", k.c_str());
      for (std::size_t i = 1; i < keys.size(); ++i) std::printf(" %10s", ("cgal/" + keys[i]).c_str());
      std::printf("\n");
      std::vector<std::string> all = stage_names;
      all.push_back("total");
      for (const std::string& s : all) {
        std::printf("  %-9s", s.c_str());
        for (const std::string& k : keys) {
          const double t = med_stage(r, k, s);
          std::printf(" %20s", (fmt("%9.1f", 1e3 * t) + fmt(" (%7.3f)", us * t / V)).c_str());
        }
        for (std::size_t i = 1; i < keys.size(); ++i)
          std::printf(" %9.1fx", med_stage(r, "cgal", s) / med_stage(r, keys[i], s));
        std::printf("\n");
      }
      std::printf("  %-9s", "cpu s");
      for (const std::string& k : keys) std::printf(" %20.3f", med_cpu(r, k));
      for (std::size_t i = 1; i < keys.size(); ++i) std::printf(" %9.1fx", med_cpu(r, "cgal") / med_cpu(r, keys[i]));
      std::printf("\n  %-9s", "cores");
      for (const std::string& k : keys) {
        auto it = r.runs.find(k);
        std::printf(" %20.2f", it == r.runs.end() ? NAN : median(values(it->second, [](const json& x) {
          return x["total_cpu"].get<double>() / x["total_wall"].get<double>();
        })));
      }
      std::printf("\n  %-9s", "peak MiB");
      for (const std::string& k : keys) std::printf(" %20s", (fmt("%9.1f", med_peak_mib(r, k)) +
                                                             fmt(" (%5.0f B/v)", med_peak_mib(r, k) * 1048576 / V)).c_str());
      std::printf("\n");
      if (const json* c = first_ok(r, "cgal")) std::printf("  CGAL finds:     %s\n", (*c)["found"].dump().c_str());
      if (const json* j = first_ok(r, j1)) {
        json f = (*j)["found"];
        std::printf("  jetridge finds: %s\n", f.dump().c_str());
        std::printf("  jetridge sub-stages (s): %s\n", (*j)["ridge_substages"].dump().c_str());
      }
      if (const json* c = first_ok(r, "cgal"))
        std::printf("  CGAL ridge sub-stages (s): %s\n", (*c)["ridge_substages"].dump().c_str());
    }
  }
  if (!srows.empty()) {
    std::printf("\nScaling on the Bezier grid, medians of %d repetitions, wall time: ms, (us/vertex), peak MiB (B/vertex)\n",
                scaling_reps);
    std::printf("%-16s %9s %5s", "grid", "V", "load");
    for (const std::string& k : keys) std::printf(" | %-9s %10s %8s %6s", k.c_str(), "ms", "us/v", "B/v");
    std::printf("\n");
    for (const Row& r : srows) {
      const double V = static_cast<double>(r.vertices);
      std::printf("%-16s %9zu %5.2f", r.name.c_str(), r.vertices, median(r.load));
      for (const std::string& k : keys) {
        const double t = med_stage(r, k, "total"), m = med_peak_mib(r, k);
        std::printf(" | %-9s %10.1f %8.3f %6.0f", "", 1e3 * t, us * t / V, m * 1048576 / V);
      }
      std::printf(" | cgal/%s %6.1fx\n", j1.c_str(), med_stage(r, "cgal", "total") / med_stage(r, j1, "total"));
    }
    for (const std::string& k : keys) {
      std::printf("\nScaling per stage, us/vertex (%s):\n%-16s", k.c_str(), "grid");
      for (const std::string& s : stage_names) std::printf(" %9s", s.c_str());
      std::printf("\n");
      for (const Row& r : srows) {
        if (!r.runs.count(k)) continue;
        std::printf("%-16s", r.name.c_str());
        for (const std::string& s : stage_names) std::printf(" %9.3f", us * med_stage(r, k, s) / static_cast<double>(r.vertices));
        std::printf("\n");
      }
    }
  }
  for (const Row& r : rows) J["meshes"].push_back(row_json(r));
  for (const Row& r : srows) J["scaling"].push_back(row_json(r));
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << J.dump(1) << "\n";
    if (!out) {
      std::fprintf(stderr, "ridge_bench: cannot write %s\n", json_path.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", json_path.c_str());
  }
  return 0;
}
