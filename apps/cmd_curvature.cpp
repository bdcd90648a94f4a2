// jetridge curvature INPUT -o OUT.{csv,ply}: differential quantities at every vertex (thesis ch. 4).
#include "commands.hpp"
#include "fit_options.hpp"
#include "progress.hpp"
#include "summary.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

struct CurvatureArgs {
  std::string input, output;
  FitCliOptions fit;
  bool lenient = false, quiet = false;
};

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

void run_curvature(const CurvatureArgs& a) {
  using clock = std::chrono::steady_clock;
  const std::string ext = lower_extension(a.output);
  if (ext != ".csv" && ext != ".ply")
    throw std::invalid_argument(a.output + ": output must end in .csv or .ply");
  jetridge::EstimateOptions options = a.fit.resolve();

  const auto t0 = clock::now();
  jetridge::ReadOptions ro;
  ro.lenient = a.lenient;
  const jetridge::SurfaceSample sample = jetridge::read_surface(a.input, ro);
  if (!sample.is_mesh && a.fit.rings > 0)
    throw std::invalid_argument(a.input + ": --rings needs a mesh; this file is a point cloud (use --neighbors K)");
  if (!sample.is_mesh && a.fit.radius_given())
    throw std::invalid_argument(a.input + ": --radius needs a mesh; this file is a point cloud (use --neighbors K)");
  const auto t1 = clock::now();

  ProgressBar bar("jets", !a.quiet);
  options.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  std::vector<jetridge::MongeForm> q;
  const std::vector<double>& positions = sample.is_mesh ? sample.mesh.positions : sample.cloud.positions;
  if (sample.is_mesh) {
    q = jetridge::estimate_mesh(sample.mesh, options);
  } else {
    q = jetridge::estimate_point_cloud(sample.cloud, options);
  }
  bar.finish();
  const auto t2 = clock::now();

  static const std::vector<jetridge::index_t> no_faces;
  if (ext == ".csv") jetridge::write_quantities_csv(a.output, positions, q);
  else jetridge::write_quantities_ply(a.output, positions, sample.is_mesh ? sample.mesh.triangles : no_faces, q);
  const auto t3 = clock::now();

  if (!a.quiet) {
    RunSummary s;
    s.input = a.input;
    s.output = a.output;
    s.vertices = positions.size() / 3;
    s.faces = sample.is_mesh ? sample.mesh.num_faces() : 0;
    s.point_cloud = !sample.is_mesh;
    s.read_s = std::chrono::duration<double>(t1 - t0).count();
    s.fit_s = std::chrono::duration<double>(t2 - t1).count();
    s.write_s = std::chrono::duration<double>(t3 - t2).count();
    s.options = options;
    print_summary(stdout, s, q);
  }
}

}  // namespace

void register_curvature_command(CLI::App& app) {
  auto args = std::make_shared<CurvatureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "curvature",
      "Estimate normal, principal curvatures k1 >= k2 and directions, Monge coefficients b0..b3, c0..c4 and "
      "P1, P2 at every vertex of a mesh (OFF, OBJ, PLY, STL) or point of a cloud (XYZ, PLY without faces) "
      "by fitting osculating jets (thesis ch. 4)");
  cmd->add_option("INPUT", args->input, "Mesh or point cloud")->required();
  cmd->add_option("-o,--output", args->output,
                  "OUT.csv (one row per input vertex, in input order) or OUT.ply (binary, per-vertex properties)")
      ->required();
  args->fit.add_to(*cmd);
  cmd->add_flag("--lenient", args->lenient,
                "Accept isolated vertices (flagged, NaN) and non-manifold edges instead of refusing the file");
  cmd->add_flag("--quiet,-q", args->quiet, "No summary and no progress bar");
  cmd->footer(
      "Columns: x,y,z,nx,ny,nz,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,b0,b1,b2,b3,c0,c1,c2,c3,c4,P1,P2,cond,flags.\n"
      "Entries the degree cannot give are nan. The normal points outward on a closed oriented mesh; (d1, d2, n)\n"
      "is direct and d1's largest component is positive (odd coefficients b0..b3 change sign with d1).\n"
      "flags: 1 degree lowered, 2 points added, 4 ill-conditioned, 8 failed, 16 isolated, 32 unoriented,\n"
      "128 boundary vertex. See docs/conventions.md.");
  cmd->callback([args] { run_curvature(*args); });
}
