// cloud_bench: the point-cloud pipeline (jets on the points, advancing-front
// surface, ch. 5 on it) against the mesh pipeline on the same surface, stage by
// stage: a random area-uniform sample of the thesis's (4,4) Bézier surface
// against the regular grid with as many vertices. Not a test.
//   cmake --build build --target cloud_bench && build/bench/cloud_bench [--points N] [--threads T] [--json F]
// --sweep SURFACE (ellipsoid, bezier, blend) --seeds S: instead, the umbilics of S random samples of
// N points (seeds 1..S) against the exact ones: how often all are found, one to one within a tolerance.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/reconstruct.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <nlohmann/json.hpp>

#include "reconstruct/cloud_helpers.hpp"  // exact umbilics of a height field, matching

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

using namespace jetridge;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Run {
  std::string name;
  std::size_t vertices = 0, faces = 0, umbilics = 0, lines = 0;
  std::vector<std::pair<std::string, double>> stages;
  double total() const {
    double s = 0;
    for (const auto& [n, t] : stages) s += t;
    return s;
  }
};

void add_ridge_stages(Run& run, const RidgeReport& r, double seconds) {
  run.stages.emplace_back("ridges", seconds);
  run.umbilics = r.umbilics.size();
  run.lines = r.lines.size();
}

double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : -1;
}

// Umbilics of `seeds` samples of `points` points of the surface, matched to the exact ones.
int sweep(const std::string& surface, std::size_t points, int seeds, int threads) {
  using namespace jetridge::testing_detail;
  std::vector<std::array<double, 3>> exact;
  std::vector<double> index;
  const EllipsoidBlend blend;
  TriMesh blend_surface;
  double tol = 0;
  if (surface == "ellipsoid") {
    for (const auto& p : Ellipsoid(1, 0.8, 0.6).umbilics()) exact.push_back(p), index.push_back(0.5);
    tol = 0.03;
  } else if (surface == "bezier") {
    for (const ExactUmbilic& u : height_field_umbilics(HeightField::from_name("bezier")))
      exact.push_back(u.position), index.push_back(u.index);
    tol = 0.015;
  } else if (surface == "blend") {
    blend_surface = blend_mesh(blend, blend_criteria(20000));
    for (const ImplicitUmbilic& u : find_umbilics(blend, blend_surface)) exact.push_back(u.position), index.push_back(u.index);
    tol = 0.02;
  } else {
    std::fprintf(stderr, "cloud_bench: --sweep ellipsoid, bezier or blend\n");
    return 2;
  }
  EstimateOptions fit;
  fit.threads = threads;
  RidgeOptions ro;
  ro.threads = threads;
  int all = 0;
  std::printf("| seed | umbilics (exact %zu) | matched within %.3f, same index | worst distance | lines |\n|---|---|---|---|---|\n",
              exact.size(), tol);
  for (int seed = 1; seed <= seeds; ++seed) {
    const PointCloud cloud = surface == "ellipsoid" ? sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), points, seed)
                             : surface == "bezier"  ? sample_height_field(HeightField::from_name("bezier"), 0, 1, 0, 1, points, seed)
                                                    : sample_implicit(blend, blend_surface, points, seed);
    const PointCloudRidges r = extract_ridges_point_cloud(cloud, fit, ro);
    const auto m = match_umbilics(r.report.umbilics, exact);
    int good = 0;
    double worst = 0;
    for (std::size_t k = 0; k < m.size(); ++k)
      if (m[k].second >= 0 && m[k].first < tol && r.report.umbilics[m[k].second].index == index[k]) ++good, worst = std::max(worst, m[k].first);
    all += good == static_cast<int>(exact.size()) && r.report.umbilics.size() == exact.size();
    std::printf("| %d | %zu | %d | %.4f | %zu |\n", seed, r.report.umbilics.size(), good, worst, r.report.lines.size());
    std::fflush(stdout);
  }
  std::printf("\n%s, %zu points: exactly the %zu umbilics in %d of %d samples\n", surface.c_str(), points, exact.size(), all, seeds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t points = 1000000;
  int threads = 0;
  std::string json_path, sweep_surface;
  int seeds = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sweep" && i + 1 < argc) { sweep_surface = argv[++i]; continue; }
    if (a == "--seeds" && i + 1 < argc) { seeds = std::stoi(argv[++i]); continue; }
    if (a == "--points" && i + 1 < argc) points = std::stoul(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::stoi(argv[++i]);
    else if (a == "--json" && i + 1 < argc) json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: cloud_bench [--points N] [--threads T] [--json FILE] [--sweep SURFACE --seeds S]\n");
      return 2;
    }
  }
  if (!sweep_surface.empty()) return sweep(sweep_surface, points, seeds, threads);
  const HeightField f = HeightField::from_name("bezier");
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(points)))) - 1;  // (side+1)^2 vertices
  EstimateOptions fit;
  fit.threads = threads;
  RidgeOptions ro;
  ro.threads = threads;
  std::printf("cloud_bench: (4,4) Bezier surface, %zu random points against the %d x %d grid; threads %d; load %.2f\n",
              points, side + 1, side + 1, threads, load_average());

  Run mesh_run{"mesh (grid)"};
  {
    auto t = Clock::now();
    const TriMesh grid = height_field_grid(f, 0, 1, 0, 1, side, side);
    const double make = since(t);
    t = Clock::now();
    const std::vector<MongeForm> monge = estimate_mesh(grid, fit);
    mesh_run.stages.emplace_back("jets", since(t));
    mesh_run.stages.emplace_back("surface", 0);
    t = Clock::now();
    const RidgeReport r = extract_ridges(view(grid), monge, ro);
    add_ridge_stages(mesh_run, r, since(t));
    mesh_run.vertices = grid.num_vertices(), mesh_run.faces = grid.num_faces();
    std::printf("  grid made in %.2f s (not counted)\n", make);
  }
  Run cloud_run{"point cloud"};
  {
    auto t = Clock::now();
    const PointCloud cloud = sample_height_field(f, 0, 1, 0, 1, points, 1);
    const double make = since(t);
    t = Clock::now();
    std::vector<MongeForm> monge = estimate_point_cloud(cloud, fit);
    cloud_run.stages.emplace_back("jets", since(t));
    t = Clock::now();
    Reconstruction s = surface_for_ridges(cloud, monge);
    cloud_run.stages.emplace_back("surface", since(t));
    t = Clock::now();
    const RidgeReport r = extract_ridges(view(s.mesh), monge, ro);
    add_ridge_stages(cloud_run, r, since(t));
    cloud_run.vertices = s.points_used, cloud_run.faces = s.mesh.num_faces();
    std::printf("  cloud sampled in %.2f s (not counted); surface: %zu of %zu points used, %zu boundary edges, %zu "
                "components, %zu normals turned\n",
                make, s.points_used, cloud.num_points(), s.boundary_edges, s.components, s.normals_flipped);
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);

  std::printf("\n| input | vertices | faces | jets (s) | surface (s) | ridges (s) | total (s) | umbilics | lines |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  nlohmann::json j;
  j["points"] = points;
  j["threads"] = threads;
  j["peak_rss_mib"] = ru.ru_maxrss / 1024.0;
  for (const Run* run : {&mesh_run, &cloud_run}) {
    std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %zu | %zu |\n", run->name.c_str(), run->vertices, run->faces,
                run->stages[0].second, run->stages[1].second, run->stages[2].second, run->total(), run->umbilics, run->lines);
    nlohmann::json r;
    r["vertices"] = run->vertices, r["faces"] = run->faces, r["umbilics"] = run->umbilics, r["lines"] = run->lines;
    for (const auto& [n, t] : run->stages) r["seconds"][n] = t;
    r["seconds"]["total"] = run->total();
    j[run->name] = r;
  }
  std::printf("\npeak resident memory %.0f MiB; load %.2f\n", ru.ru_maxrss / 1024.0, load_average());
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << "\n";
  return 0;
}
