// jetridge curvature INPUT -o OUT.{csv,ply}: differential quantities at every vertex (thesis ch. 4).
#include "commands.hpp"
#include "fit_options.hpp"
#include "progress.hpp"
#include "render_options.hpp"
#include "summary.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/out_of_core.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridges.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

struct CurvatureArgs {
  std::string input, output, png, view, size = "1200x900";
  FitCliOptions fit;
  PictureCliOptions picture;
  int parts = 1;
  std::string memory;  // out of core: a size such as 4G
  bool lenient = false, quiet = false, white = false, no_legend = false;
};

void run_curvature(const CurvatureArgs& a) {
  using clock = std::chrono::steady_clock;
  const std::string ext = cli_checks::lower_extension(a.output);  // .csv or .ply (checked when parsed)
  jetridge::EstimateOptions options = a.fit.resolve();
  options.parts = a.parts;
  jetridge::RenderOptions render;
  a.picture.check();
  if (a.png.empty() && !a.picture.up.empty()) throw std::invalid_argument("--up needs --png");
  if (!a.png.empty()) {
    parse_picture_size(a.size, render.width, render.height);
    if (!a.view.empty()) render.automatic_view = false, render.view = parse_view_angles(a.view);
    render.white_background = a.white;
    render.legend = !a.no_legend;
    render.threads = a.fit.threads;
  }

  if (!a.memory.empty()) {
    // Out of core: the file read part by part, the rows streamed out (out_of_core.hpp).
    const std::size_t memory = jetridge::parse_memory_size(a.memory);
    if (ext != ".csv") throw std::invalid_argument("--memory writes CSV: name the output *.csv");
    if (!a.png.empty()) throw std::invalid_argument("--memory: no --png (the picture needs the whole mesh)");
    if (a.parts > 1) throw std::invalid_argument("--memory cuts the mesh itself: no --parts");
    if (cli_checks::lower_extension(a.input) != ".ply") throw std::invalid_argument(a.input + ": --memory reads binary PLY (*.ply)");
    jetridge::OutOfCoreOptions limits;
    limits.memory = memory;
    limits.lenient = a.lenient;
    ProgressBar bar("jets", !a.quiet);
    options.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
    const auto t0 = clock::now();
    jetridge::OutOfCoreStats st;
    jetridge::curvature_out_of_core(a.input, a.output, options, limits, &st);
    bar.finish();
    if (!a.quiet)
      std::printf("input      %s: %zu vertices, %zu faces, out of core: %d parts of %zu vertices, largest with its halo "
                  "%zu, halo depth %d, %.3g MB of sorted faces on disk\noutput     %s (%.3fs)\n",
                  a.input.c_str(), st.vertices, st.faces, st.parts, st.part_vertices, st.largest_region, st.max_depth,
                  static_cast<double>(st.temp_bytes) / 1048576.0, a.output.c_str(),
                  std::chrono::duration<double>(clock::now() - t0).count());
    return;
  }
  const auto t0 = clock::now();
  jetridge::ReadOptions ro;
  ro.lenient = a.lenient;
  const jetridge::SurfaceSample sample = jetridge::read_surface(a.input, ro);
  if (!sample.is_mesh && !a.png.empty())
    throw std::invalid_argument(a.input + ": --png needs a mesh; this file is a point cloud");
  if (!sample.is_mesh && a.parts > 1)
    throw std::invalid_argument(a.input + ": --parts needs a mesh; this file is a point cloud");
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

  RunSummary s;
  s.input = a.input;
  s.output = a.output;
  if (!a.png.empty()) s.output += ", " + a.png;
  s.vertices = positions.size() / 3;
  s.faces = sample.is_mesh ? sample.mesh.num_faces() : 0;
  s.point_cloud = !sample.is_mesh;
  s.read_s = std::chrono::duration<double>(t1 - t0).count();
  s.fit_s = std::chrono::duration<double>(t2 - t1).count();
  s.options = options;
  // Nothing at all could be fitted: say so, write nothing, fail.
  if (fitted_vertices(q) == 0) {
    s.output = "none written";
    if (!a.quiet) print_summary(stdout, s, q);
    jetridge::require_curvatures(q, a.input);
  }

  static const std::vector<jetridge::index_t> no_faces;
  if (ext == ".csv") jetridge::write_quantities_csv(a.output, positions, q);
  else {
    // Vertex colours of --color (mean curvature by default) and the scalars MeshLab and ParaView show.
    jetridge::PlyColors colors;
    if (!a.picture.color.empty()) colors.quantity = jetridge::parse_quantity(a.picture.color);
    if (!a.picture.range.empty()) colors.range = jetridge::parse_range(a.picture.range);
    jetridge::write_quantities_ply(a.output, positions, sample.is_mesh ? sample.mesh.triangles : no_faces, q, colors);
  }
  if (!a.png.empty()) {
    const std::vector<float> values = a.picture.values(q);
    a.picture.apply(render, values);
    jetridge::write_png(a.png, jetridge::render_ridges(jetridge::view(sample.mesh), jetridge::RidgeReport{}, render));
  }
  const auto t3 = clock::now();

  if (!a.quiet) {
    s.write_s = std::chrono::duration<double>(t3 - t2).count();
    print_summary(stdout, s, q);
    for (const std::string& w : jetridge::fit_warnings(q, options, {})) print_warning("curvature", w);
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
  cmd->add_option("INPUT", args->input, "Mesh or point cloud")->check(cli_checks::input("mesh or point cloud"))->required();
  cmd->add_option("-o,--output", args->output,
                  "OUT.csv (one row per input vertex, in input order) or OUT.ply (binary, per-vertex properties)")
      ->check(cli_checks::output({".csv", ".ply"}))
      ->required();
  auto* png = cmd->add_option("--png", args->png, "Picture of the shaded mesh, coloured by --color (PNG)")
                  ->check(cli_checks::output({".png"}));
  cmd->add_option("--view", args->view, "Viewing direction AZ,EL in degrees around the up axis (see jetridge ridges)")
      ->check(view_check())
      ->needs(png);
  cmd->add_option("--size", args->size, "Picture size WxH in pixels")->check(size_check())->needs(png)->capture_default_str();
  cmd->add_flag("--white", args->white, "White background in the picture (default dark)")->needs(png);
  cmd->add_flag("--no-legend", args->no_legend, "No colour bar in the picture")->needs(png);
  args->picture.add_to(*cmd, nullptr, false, "the PLY output's vertex colours (default mean) and the picture");
  args->fit.add_to(*cmd);
  cmd->add_option("--parts", args->parts,
                  "Cut the mesh into K parts (Morton order of the vertices), each fitted with the halo its "
                  "neighbourhoods need: the same results as one part")
      ->check(cli_checks::integer(1, 1 << 20, "parts"))
      ->capture_default_str();
  cmd->add_option("--memory", args->memory,
                  "Out of core: read a binary PLY mesh part by part within about this much memory (e.g. 4G) and "
                  "stream the CSV rows out; the same file as in memory")
      ->type_name("SIZE")
      ->check(cli_checks::format("SIZE", [](const std::string& s) { jetridge::parse_memory_size(s); }));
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
