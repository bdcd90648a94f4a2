// cloud_bench: the point-cloud pipeline (jets on the points, advancing-front
// surface, ch. 5 on it) against the mesh pipeline on the same surface, stage by
// stage: a random area-uniform sample of the thesis's (4,4) Bézier surface
// against the regular grid with as many vertices. Not a test.
//   cmake --build build --target cloud_bench && build/bench/cloud_bench [--points N] [--threads T] [--json F]
#include <jetridge/differential_quantities.hpp>
#include <jetridge/reconstruct.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <nlohmann/json.hpp>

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

}  // namespace

int main(int argc, char** argv) {
  std::size_t points = 1000000;
  int threads = 0;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--points" && i + 1 < argc) points = std::stoul(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::stoi(argv[++i]);
    else if (a == "--json" && i + 1 < argc) json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: cloud_bench [--points N] [--threads T] [--json FILE]\n");
      return 2;
    }
  }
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
