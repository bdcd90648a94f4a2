// jetridge demo: the main job on the embedded default example — the thesis's
// (4,4) Bezier surface as a 60k-vertex mesh, its differential quantities and
// their errors against the exact values of the analytic surface, then its
// ridges and umbilics (ch. 5) as polylines, a JSON report and a picture.
#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "summary.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>


namespace {

struct DemoArgs {
  std::string dir = "jetridge-demo";
  int n = 244;
  int threads = 0;
};

void run_demo(const DemoArgs& a) {
  namespace fs = std::filesystem;
  using clock = std::chrono::steady_clock;
  fs::create_directories(a.dir);
  const jetridge::TriMesh mesh = generate_height_field("bezier", a.n, 0.0, 1);
  const std::string off = (fs::path(a.dir) / "bezier.off").string();
  jetridge::write_off(off, jetridge::view(mesh));

  jetridge::EstimateOptions options;  // degree 4, Monge order 4, approximation, PCA frame
  options.threads = a.threads;
  ProgressBar bar("jets");
  options.progress = [&](std::size_t d, std::size_t t) { bar.update(d, t); };
  const auto t0 = clock::now();
  const std::vector<jetridge::MongeForm> q = jetridge::estimate_mesh(mesh, options);
  const auto t1 = clock::now();
  bar.finish();
  const std::string csv = (fs::path(a.dir) / "bezier-curvature.csv").string();
  const std::string ply = (fs::path(a.dir) / "bezier-curvature.ply").string();
  jetridge::write_quantities_csv(csv, mesh.positions, q);
  jetridge::write_quantities_ply(ply, mesh.positions, mesh.triangles, q);
  const auto t2 = clock::now();

  RunSummary s;
  s.input = "(4,4) Bezier height field of eq. 3.15-3.16, " + std::to_string(a.n + 1) + "^2 grid over [0,1]^2";
  s.output = csv + ", " + ply + " (mesh: " + off + ")";
  s.vertices = mesh.num_vertices();
  s.faces = mesh.num_faces();
  s.fit_s = std::chrono::duration<double>(t1 - t0).count();
  s.write_s = std::chrono::duration<double>(t2 - t1).count();
  s.options = options;
  print_summary(stdout, s, q);

  // Accuracy against the analytic surface, away from the border (two rings in).
  const auto f = jetridge::HeightField::from_name("bezier");
  double en = 0, e1 = 0, e2 = 0, en_max = 0, e1_max = 0, e2_max = 0;
  std::size_t count = 0;
  const double margin = 2.5 / a.n;
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    const double u = mesh.positions[3 * i], v = mesh.positions[3 * i + 1];
    if (u < margin || u > 1 - margin || v < margin || v > 1 - margin || !std::isfinite(q[i].k1)) continue;
    const jetridge::ExactQuantities x = jetridge::exact_quantities(f, u, v);
    const double c[3] = {q[i].n[1] * x.n[2] - q[i].n[2] * x.n[1], q[i].n[2] * x.n[0] - q[i].n[0] * x.n[2],
                         q[i].n[0] * x.n[1] - q[i].n[1] * x.n[0]};
    const double sn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double scale = std::max({std::abs(x.k1), std::abs(x.k2), 1.0});
    const double d1 = std::abs(q[i].k1 - x.k1) / scale, d2 = std::abs(q[i].k2 - x.k2) / scale;
    en += sn, e1 += d1, e2 += d2;
    en_max = std::max(en_max, sn), e1_max = std::max(e1_max, d1), e2_max = std::max(e2_max, d2);
    ++count;
  }
  std::printf("accuracy   against the exact surface at %zu interior vertices (curvature errors relative to max(|k|, 1)):\n", count);
  std::printf("           sin(normal angle) mean %.2e max %.2e; k1 mean %.2e max %.2e; k2 mean %.2e max %.2e\n",
              en / count, en_max, e1 / count, e1_max, e2 / count, e2_max);
  for (const std::string& w : jetridge::fit_warnings(q, options, {})) print_warning("demo", w);

  // The ridges and umbilics of the same jets (as `jetridge ridges bezier.off -o .vtk --report .json --png .png`).
  const auto t3 = clock::now();
  jetridge::RidgeOptions ro;
  ro.threads = a.threads;
  const jetridge::RidgeReport report = jetridge::extract_ridges(jetridge::view(mesh), q, ro);
  const auto t4 = clock::now();
  const std::string vtk = (fs::path(a.dir) / "bezier-ridges.vtk").string();
  const std::string json = (fs::path(a.dir) / "bezier-ridges.json").string();
  const std::string png = (fs::path(a.dir) / "bezier-ridges.png").string();
  jetridge::write_ridges(vtk, report);
  jetridge::RenderOptions render;
  render.threads = a.threads;
  jetridge::write_png(png, jetridge::render_ridges(jetridge::view(mesh), report, render));
  jetridge::RidgeRunInfo info;
  info.input = off;
  info.vertices = mesh.num_vertices();
  info.faces = mesh.num_faces();
  info.fit = options;
  info.fit.progress = nullptr;
  info.warnings = jetridge::fit_warnings(q, options, {});
  info.ridges = ro;
  info.timings_s_before = {{"jets", s.fit_s}};
  info.timings_s_after = {{"write_and_render", std::chrono::duration<double>(clock::now() - t4).count()}};
  jetridge::write_ridge_report(json, report, info);
  std::size_t three = 0, blue = 0;
  for (const jetridge::Umbilic& u : report.umbilics) three += u.ridges == 3;
  for (const jetridge::RidgeLine& l : report.lines) blue += l.color == jetridge::RidgeColor::blue;
  std::printf("ridges     %zu umbilics (%zu 3-ridge), %zu lines (%zu blue, %zu red), %zu turning, %zu purple points, %.3fs\n",
              report.umbilics.size(), three, report.lines.size(), blue, report.lines.size() - blue,
              report.turning_points.size(), report.purple_points.size(), std::chrono::duration<double>(t4 - t3).count());
  std::printf("output     %s, %s, %s\n", vtk.c_str(), json.c_str(), png.c_str());
  for (const std::string& w : report.warnings) print_warning("demo", w);
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Run the main job on the embedded example: mesh the thesis's (4,4) Bezier surface (60k vertices), estimate "
      "its differential quantities (degree 4), write CSV and PLY, report the accuracy against the exact surface, "
      "then extract its ridges and umbilics (ch. 5): bezier-ridges.vtk, .json (the report) and .png");
  cmd->add_option("-o,--output-dir", args->dir, "Folder for the outputs")->check(cli_checks::directory())->capture_default_str();
  cmd->add_option("-n,--resolution", args->n, "Grid cells per side")->check(cli_checks::integer(4, 5000))->capture_default_str();
  cmd->add_option("--threads,-t", args->threads, "Threads (0: all cores)")->check(cli_checks::integer(0, 1024, "threads"));
  cmd->callback([args] { run_demo(*args); });
}
