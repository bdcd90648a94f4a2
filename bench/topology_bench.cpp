// topology_bench — the certified topology of a ridge curve (thesis §7.7, issue 5): jetridge's
// study points + graph against CGAL's generic certified curve analysis (Algebraic_kernel_d_2,
// Curve_analysis_2) on the same exact P, side by side.
//
//   topology_bench [SURFACE] [--reps R] [--threads T] [--cgal-time-limit S] [--no-cgal] [--json FILE]
//
// SURFACE defaults to examples/bezier44_height.surf (the (4,4) surface of §7.9.1). Each run is a
// process of its own (this program re-executed with --child), killed at its time limit.
//   jetridge: ridge_curve, study_points (S_u, S_p, S_c, S_b), ridge_topology; the kinds of G's
//             vertices, its edges and components, and the seconds of each stage.
//   CGAL:     Curve_analysis_2 of P with x = v, y = u (CGAL sweeps x, jetridge's fibres are v =
//             const), every status line at an event computed (that is the analysis; CGAL is
//             lazy otherwise); the number of event fibres over the whole plane and in [v0, v1].
// CGAL analyses the whole plane and jetridge only D, so this is the cost of the answer each
// gives, not of the same answer; the JSON says what each computed.
#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_topology.hpp>

#include "cgal_curve.hpp"  // tests/topology_cgal: P as CGAL's polynomial

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ps = jetridge::polysurf;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// ------------------------------------------------------------------ jetridge
json run_jetridge(const std::string& path, int threads) {
  json r;
  const double t0 = now();
  const ps::Surface s = ps::read_surface_file(path);
  const ps::RidgeCurve rc = ps::ridge_curve(s);
  const double t1 = now();
  ps::StudyOptions so;
  so.threads = threads;
  const ps::StudyPoints st = ps::study_points(s, so);
  const double t2 = now();
  const ps::RidgeGraph g = ps::ridge_topology(rc, s.domain, st);
  const double t3 = now();
  const std::vector<int> kinds = ps::count_kinds(g);
  json k = json::object();
  for (int i = 0; i < static_cast<int>(kinds.size()); ++i) k[ps::to_string(static_cast<ps::VertexKind>(i))] = kinds[i];
  auto system = [](const ps::StudySystem& x) {
    return json{{"complex", x.complex_solutions}, {"real", x.real_solutions}, {"in_domain", x.in_domain},
                {"seconds", x.seconds}, {"computed", x.computed}};
  };
  r["systems"] = {{"S_u", system(st.S_u)}, {"S_p", system(st.S_p)}, {"S_c", system(st.S_c)}, {"S_b", system(st.S_b)}};
  r["vertices"] = k;
  r["edges"] = g.edges.size();
  r["components"] = ps::connected_components(g);
  r["degree_violations"] = ps::degree_violations(g).size();
  r["seconds"] = {{"ridge_curve", t1 - t0}, {"study_points", t2 - t1}, {"graph", t3 - t2}, {"total", t3 - t0}};
  return r;
}

// ------------------------------------------------------------------ CGAL
using cgal_curve::AK;
using cgal_curve::Poly2;
using cgal_curve::to_cgal;

json run_cgal(const std::string& path) {
  json r;
  const double t0 = now();
  const ps::Surface s = ps::read_surface_file(path);
  const ps::RidgeCurve rc = ps::ridge_curve(s);
  const Poly2 P = to_cgal(rc.P);
  const double t1 = now();
  AK ak;
  const AK::Curve_analysis_2 c = ak.construct_curve_2_object()(P);
  const int events = c.number_of_status_lines_with_event();
  long points = 0;
  int in_domain = 0;
  const double v0 = s.domain.v0.to_double(), v1 = s.domain.v1.to_double();
  for (int i = 0; i < events; ++i) {
    const auto line = c.status_line_at_event(i);
    points += line.number_of_events();
    const double x = CGAL::to_double(line.x());
    in_domain += x >= v0 && x <= v1;
  }
  const double t2 = now();
  r["event_fibres"] = events;
  r["event_fibres_in_v_range"] = in_domain;
  r["event_points"] = points;
  r["seconds"] = {{"ridge_curve", t1 - t0}, {"curve_analysis", t2 - t1}, {"total", t2 - t0}};
  return r;
}

// ------------------------------------------------------------------ orchestration
std::string self_exe;

// Runs this program with --child KIND in a process of its own, killed after `limit` seconds.
json run_child(const std::string& kind, const std::string& surface, int threads, double limit) {
  const fs::path result = fs::temp_directory_path() / ("topology_bench." + std::to_string(getpid()) + "." + kind);
  fs::remove(result);
  const double t0 = now();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string th = std::to_string(threads);
    execl(self_exe.c_str(), self_exe.c_str(), "--child", kind.c_str(), surface.c_str(), result.c_str(), th.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  bool timed_out = false;
  struct rusage ru {};
  while (true) {
    const pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    if (now() - t0 > limit) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      timed_out = true;
      break;
    }
    usleep(20000);
  }
  json r;
  if (timed_out) {
    r = {{"timed_out", true}, {"limit_s", limit}};
  } else {
    std::ifstream in(result);
    if (in) in >> r;
    else r = {{"error", "the child left no result (exit status " + std::to_string(status) + ")"}};
  }
  r["wall_s"] = now() - t0;
  // CPU time of the whole child (all threads): less disturbed by other jobs than wall time.
  r["cpu_s"] = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  fs::remove(result);
  return r;
}

int child_main(const std::string& kind, const std::string& surface, const std::string& result, int threads) {
  json r;
  try {
    r = kind == "cgal" ? run_cgal(surface) : run_jetridge(surface, threads);
  } catch (const std::exception& e) {
    r = {{"error", e.what()}};
  }
  std::ofstream(result) << r.dump() << "\n";
  return r.contains("error") ? 1 : 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  self_exe = fs::read_symlink("/proc/self/exe").string();
  if (argc == 6 && std::string(argv[1]) == "--child") return child_main(argv[2], argv[3], argv[4], std::atoi(argv[5]));
  std::string surface = std::string(TOPOLOGY_BENCH_SOURCE_DIR) + "/examples/bezier44_height.surf", json_out;
  int reps = 1, threads = 2;
  double cgal_limit = 1800, jet_limit = 1800;
  bool cgal = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "topology_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--reps") reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--threads") threads = std::max(1, std::atoi(next().c_str()));
    else if (a == "--cgal-time-limit") cgal_limit = std::atof(next().c_str());
    else if (a == "--time-limit") jet_limit = std::atof(next().c_str());
    else if (a == "--no-cgal") cgal = false;
    else if (a == "--json") json_out = next();
    else if (a == "-h" || a == "--help") {
      std::printf(
          "usage: topology_bench [SURFACE] [--reps R] [--threads T] [--time-limit S] [--cgal-time-limit S]\n"
          "                      [--no-cgal] [--json FILE]\n"
          "jetridge's certified topology (study points + graph) against CGAL's Curve_analysis_2 of the\n"
          "same P; each run in its own process, killed at its time limit (default 1800 s).\n");
      return 0;
    } else if (!a.empty() && a[0] != '-') surface = a;
    else {
      std::fprintf(stderr, "topology_bench: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  json J;
  J["surface"] = surface;
  J["threads"] = threads;
  std::vector<double> tj, tc;
  for (int k = 0; k < reps; ++k) {
    std::fprintf(stderr, "topology_bench: jetridge, run %d of %d\n", k + 1, reps);
    json j = run_child("jetridge", surface, threads, jet_limit);
    std::printf("jetridge: %s\n", j.dump().c_str());
    if (j.contains("seconds")) tj.push_back(j["seconds"]["total"].get<double>());
    J["jetridge"].push_back(j);
    if (cgal) {
      std::fprintf(stderr, "topology_bench: CGAL, run %d of %d (limit %.0f s)\n", k + 1, reps, cgal_limit);
      json c = run_child("cgal", surface, 1, cgal_limit);
      std::printf("cgal: %s\n", c.dump().c_str());
      if (c.contains("seconds")) tc.push_back(c["seconds"]["total"].get<double>());
      J["cgal"].push_back(c);
    }
  }
  if (!tj.empty()) std::printf("jetridge median %.2f s\n", median(tj));
  if (!tc.empty()) std::printf("CGAL median %.2f s\n", median(tc));
  if (!tj.empty() && !tc.empty()) std::printf("CGAL / jetridge %.1fx\n", median(tc) / median(tj));
  if (!json_out.empty()) std::ofstream(json_out) << J.dump(2) << "\n";
  return 0;
}
