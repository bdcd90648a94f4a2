// jetridge ridges INPUT -o RIDGES.{vtk,obj,ply} --report REPORT.json [--png PICTURE.png]: ridges and
// umbilics of a triangle mesh (thesis ch. 5), from degree-4 jets by default.
#include "commands.hpp"
#include "fit_options.hpp"
#include "progress.hpp"
#include "render_options.hpp"
#include "summary.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/out_of_core.hpp>
#include <jetridge/reconstruct.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/ridges.hpp>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

struct RidgesArgs {
  std::string input, output, report, png;
  std::string view, size = "1200x900";
  FitCliOptions fit;
  PictureCliOptions picture;  // --color, --range, --up, marker filters (render_options.hpp)
  int tag = 3;
  double umbilic_patch = 3;
  std::string filter = "none";
  double threshold = 0;
  std::string umbilics = "auto";
  int parts = 1;
  std::string memory;  // out of core: a size such as 4G
  bool crest = false, binary = false, white = false, no_legend = false, lenient = false, quiet = false;
};

// "jetridge ridges: <stage> ..." on stderr when a stage without its own progress bar runs
// for more than 2 s, then every 10 s.
class StageTicker {
 public:
  StageTicker(std::string stage, bool enabled) : stage_(std::move(stage)) {
    if (enabled) watcher_ = std::thread([this] { watch(); });
  }
  ~StageTicker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (watcher_.joinable()) watcher_.join();
  }

 private:
  void watch() {
    const auto start = Clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    for (double next = 2; !done_;) {
      wake_.wait_for(lock, std::chrono::milliseconds(100));
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      if (done_ || s < next) continue;
      std::fprintf(stderr, "jetridge ridges: %s ... (%.0f s)\n", stage_.c_str(), s);
      std::fflush(stderr);
      next = next < 10 ? 10 : next + 10;
    }
  }
  std::string stage_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread watcher_;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void print_summary(const RidgesArgs& a, std::size_t vertices, std::size_t faces, const jetridge::EstimateOptions& fit,
                   const jetridge::ScaleChoice& scale, const jetridge::RidgeReport& r,
                   const std::vector<std::pair<std::string, double>>& timings,
                   const jetridge::Reconstruction* cloud = nullptr) {
  using namespace jetridge;
  if (cloud)
    std::printf("input      %s: %zu points (cloud)\nsurface    advancing front: %zu points used, %zu faces (%zu folded "
                "removed), %zu boundary edges, %zu components (%zu closed), %zu normals turned to the faces, %.3fs\n",
                a.input.c_str(), vertices, cloud->points_used, faces, cloud->folded_faces,
                cloud->boundary_edges, cloud->components, cloud->closed_components, cloud->normals_flipped, cloud->seconds);
  else
    std::printf("input      %s: %zu vertices, %zu faces\n", a.input.c_str(), vertices, faces);
  std::printf("jets       degree %d, Monge order %d, %s; tag %d, umbilic patch %g", fit.jet.degree,
              fit.jet.monge_degree, fit.jet.scheme == FitScheme::interpolation ? "interpolation" : "approximation",
              a.tag, a.umbilic_patch);
  if (a.filter != "none") std::printf(", %s >= %g", a.filter.c_str(), a.threshold);
  std::printf("%s\n", a.crest ? ", crest lines only" : "");
  if (scale.samples > 0 && scale.negligible)
    std::printf("scale      noise %.2g%% of an edge: exact data, default neighbourhood\n",
                100 * scale.noise / scale.mean_edge);
  if (fit.neighborhood.kind == NeighborhoodRule::Kind::radius) {
    std::printf("scale      radius %.4g", fit.neighborhood.radius);
    if (scale.mean_edge > 0) std::printf(" (%.2f mean edge lengths)", fit.neighborhood.radius / scale.mean_edge);
    if (scale.samples > 0 && std::abs(scale.radius - fit.neighborhood.radius) <= 1e-12 * scale.radius)
      std::printf(", automatic: noise %.3g (%.2f%% of an edge), %.0f points per fit%s", scale.noise,
                  100 * scale.noise / scale.mean_edge, scale.mean_points, scale.at_max ? ", at the largest radius tried" : "");
    std::printf("\n");
  }
  std::size_t kinds[3] = {}, three = 0;
  double index_sum = 0;
  for (const Umbilic& u : r.umbilics) {
    ++kinds[static_cast<int>(u.kind) % 3];
    three += u.ridges == 3;
    index_sum += u.index;
  }
  std::printf("umbilics   %zu: %zu lemon, %zu monstar, %zu star (index sum %+g); %zu 1-ridge, %zu 3-ridge\n",
              r.umbilics.size(), kinds[0], kinds[1], kinds[2], index_sum, r.umbilics.size() - three, three);
  std::size_t count[2][3] = {}, closed = 0, crest = 0, points = 0;
  for (const RidgeLine& l : r.lines) {
    ++count[static_cast<int>(l.color) & 1][std::min(static_cast<int>(l.type), 2)];
    closed += l.closed;
    crest += l.crest;
    points += l.num_points();
  }
  std::printf("lines      %zu: blue %zu elliptic, %zu hyperbolic, %zu mixed; red %zu elliptic, %zu hyperbolic, %zu mixed; "
              "%zu closed, %zu crest; %zu points\n",
              r.lines.size(), count[0][0], count[0][1], count[0][2], count[1][0], count[1][1], count[1][2], closed, crest,
              points);
  std::printf("points     %zu turning, %zu purple", r.turning_points.size(), r.purple_points.size());
  if (r.odd_triangles)
    std::printf("; %zu triangles with 1 or 3 crossings, no segment drawn (mesh not compliant there: docs/warnings.md)",
                r.odd_triangles);
  std::printf("\ntime      ");
  double total = 0;
  for (const auto& [stage, s] : timings) {
    std::printf(" %s %.3fs,", stage.c_str(), s);
    total += s;
  }
  std::printf(" total %.3fs\n", total);
  std::string outs;
  for (const std::string* p : {&a.output, &a.report, &a.png})
    if (!p->empty()) outs += (outs.empty() ? "" : ", ") + *p;
  std::printf("output     %s\n", outs.c_str());
}

// --memory: the file read part by part, the jets kept on disk, the ridges traced by
// parts and stitched (out_of_core.hpp); the same outputs as in memory but the picture.
void run_ridges_out_of_core(const RidgesArgs& a, jetridge::EstimateOptions fit, jetridge::RidgeOptions ro) {
  using namespace jetridge;
  const std::size_t memory = parse_memory_size(a.memory);
  if (!a.png.empty()) throw std::invalid_argument("--memory: no --png (the picture needs the whole mesh)");
  if (a.parts > 1) throw std::invalid_argument("--memory cuts the mesh itself: no --parts");
  if (cli_checks::lower_extension(a.input) != ".ply") throw std::invalid_argument(a.input + ": --memory reads binary PLY (*.ply)");
  if (a.umbilics == "regions")
    throw std::invalid_argument("--memory: --umbilic-method regions needs the whole mesh in memory (use thesis)");
  std::vector<std::pair<std::string, double>> before, after;
  auto t = Clock::now();
  OutOfCoreOptions limits;
  limits.memory = memory;
  limits.lenient = a.lenient;
  std::unique_ptr<OutOfCoreMesh> mesh;
  {
    StageTicker ticker("reading " + a.input, !a.quiet);
    mesh = std::make_unique<OutOfCoreMesh>(a.input, limits);
  }
  before.emplace_back("read", seconds_since(t));
  t = Clock::now();
  ScaleChoice scale;
  {
    ProgressBar bar("jets", !a.quiet);
    StageTicker ticker("jets", !a.quiet && !isatty(STDERR_FILENO));
    fit.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
    fit = mesh->estimate(fit, &scale);
  }
  fit.progress = nullptr;
  fit.parts = 1;
  before.emplace_back("jets", seconds_since(t));
  const std::vector<std::string> fit_warns = fit_warnings(mesh->fit_tally(), fit, scale);
  if (a.umbilics == "auto") ro = noise_aware(ro, scale, fit);
  if (ro.umbilics == UmbilicMethod::regions)
    throw std::invalid_argument(a.input + ": noise found, and --umbilic-method auto would take the regions method, which "
                                          "needs the whole mesh in memory; with --memory give --umbilic-method thesis");
  ro.parts = 1;
  RidgeReport report;
  PartStats parts;
  {
    StageTicker ticker("umbilics and ridges", !a.quiet);
    report = ridges_by_parts(*mesh, ro, &parts);
  }
  OutputSet outputs;  // all of -o, --report appear, or none
  if (!a.output.empty()) {
    t = Clock::now();
    RidgeFileOptions fo;
    fo.binary = a.binary;
    write_ridges(a.output, report, fo);
    after.emplace_back("write", seconds_since(t));
  }
  const OutOfCoreStats& st = mesh->stats();
  if (!a.report.empty()) {
    RidgeRunInfo info;
    info.input = a.input;
    info.vertices = mesh->num_vertices();
    info.faces = mesh->num_faces();
    info.fit = fit;
    info.scale = scale;
    info.warnings = fit_warns;
    info.ridges = ro;
    info.timings_s_before = before;
    info.timings_s_after = after;
    write_ridge_report(a.report, report, info);
  }
  outputs.commit();
  if (!a.quiet) {
    std::vector<std::pair<std::string, double>> all = before;
    all.insert(all.end(), report.timings_s.begin(), report.timings_s.end());
    all.insert(all.end(), after.begin(), after.end());
    print_summary(a, mesh->num_vertices(), mesh->num_faces(), fit, scale, report, all);
    std::printf("out of core %d parts of %zu vertices, largest with its halo %zu, halo depth %d, %.3g MB of sorted faces "
                "on disk\n",
                st.parts, st.part_vertices, st.largest_region, st.max_depth, static_cast<double>(st.temp_bytes) / 1048576.0);
    for (const std::string& w : fit_warns) print_warning("ridges", w);
    for (const std::string& w : report.warnings) print_warning("ridges", w);
  }
}

void run_ridges(const RidgesArgs& a) {
  using namespace jetridge;
  // Everything that can be refused is refused before the long stages.
  if (a.output.empty() && a.report.empty() && a.png.empty())
    throw std::invalid_argument("nothing to write: give -o RIDGES.{vtk,obj,ply}, --report REPORT.json or --png PICTURE.png");
  // The outputs' names and folders, --size and --view are checked when parsed (cli_checks.hpp).
  RenderOptions render;
  if (!a.png.empty()) {
    parse_picture_size(a.size, render.width, render.height);
    if (!a.view.empty()) {
      render.automatic_view = false;
      render.view = parse_view_angles(a.view);
    }
    render.white_background = a.white;
    render.legend = !a.no_legend;
    render.threads = a.fit.threads;
    a.picture.check();
  }
  // The outputs differ from each other by their extensions; none may be the input.
  for (const std::string* out : {&a.output, &a.report, &a.png}) {
    std::error_code ec;
    if (!out->empty() && std::filesystem::equivalent(*out, a.input, ec))
      throw std::invalid_argument(*out + ": would overwrite the input");
  }
  EstimateOptions fit = a.fit.resolve();
  if (fit.jet.monge_degree < 3)
    throw std::invalid_argument("ridges need the third-order Monge coefficients b0, b3: --degree and --monge-degree >= 3");
  if (a.tag == 4 && fit.jet.monge_degree < 4)
    throw std::invalid_argument("--tag 4 needs P1, P2 (fourth order): --degree 4 or more and --monge-degree 4");
  if (a.filter == "sharpness" && fit.jet.monge_degree < 4)
    throw std::invalid_argument("--filter sharpness needs P1, P2 (fourth order): --degree 4 or more and --monge-degree 4");
  RidgeOptions ro;
  ro.tag = a.tag;
  ro.umbilic_patch = a.umbilic_patch;
  ro.filter = a.filter == "strength" ? RidgeFilter::strength : a.filter == "sharpness" ? RidgeFilter::sharpness : RidgeFilter::none;
  ro.threshold = ro.filter == RidgeFilter::none ? 0 : a.threshold;
  ro.crest = a.crest;
  ro.threads = a.fit.threads;
  fit.parts = ro.parts = a.parts;
  if (!a.memory.empty()) return run_ridges_out_of_core(a, fit, ro);

  std::vector<std::pair<std::string, double>> before, after;
  auto t = Clock::now();
  ReadOptions read;
  read.lenient = a.lenient;
  TriMesh mesh;
  SurfaceSample sample;  // a mesh, or a point cloud given a surface after its jets
  {
    StageTicker ticker("reading " + a.input, !a.quiet);
    sample = read_surface(a.input, read);
  }
  if (sample.is_mesh) mesh = std::move(sample.mesh);
  else if (fit.neighborhood.kind == NeighborhoodRule::Kind::rings)
    throw std::invalid_argument(a.input + ": --rings needs a mesh; this file is a point cloud (use --neighbors K)");
  else if (a.parts > 1)
    throw std::invalid_argument(a.input + ": --parts needs a mesh; this file is a point cloud");
  else if (a.fit.radius_given() && a.fit.radius != "auto" && a.fit.radius != "off")
    throw std::invalid_argument(a.input + ": --radius R needs a mesh; this file is a point cloud (use --neighbors K, "
                                          "or --radius auto: the noise is measured on the surface through the points)");
  before.emplace_back("read", seconds_since(t));

  t = Clock::now();
  std::vector<MongeForm> monge;
  ScaleChoice scale;
  {
    ProgressBar bar("jets", !a.quiet);  // on a terminal; elsewhere a line now and then
    StageTicker ticker("jets", !a.quiet && !isatty(STDERR_FILENO));
    fit.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
    if (sample.is_mesh) {
      const Csr adjacency = vertex_adjacency(mesh.triangles, mesh.num_vertices(), fit.threads);
      monge.resize(mesh.num_vertices());
      fit = estimate_mesh_at_scale(view(mesh), adjacency, fit, monge, &scale);
    } else {
      monge = estimate_point_cloud(sample.cloud, fit);
    }
  }
  fit.progress = nullptr;
  // No curvature anywhere (every fit failed, or none reached degree 2): no ridges to trace.
  require_curvatures(monge, a.input);
  before.emplace_back("jets", seconds_since(t));
  Reconstruction cloud;
  if (!sample.is_mesh) {
    StageTicker ticker("surface through the points", !a.quiet);
    cloud = surface_for_ridges(sample.cloud, monge);
    mesh = std::move(cloud.mesh);
    sample.cloud = PointCloud();
    before.emplace_back("surface", cloud.seconds);
    if (fit.automatic_scale) {
      t = Clock::now();
      fit = refit_on_surface(mesh, fit, monge, &scale);
      before.emplace_back("scale", seconds_since(t));
    }
  }

  const std::vector<std::string> fit_warns = fit_warnings(monge, fit, scale);
  if (a.umbilics == "auto") ro = noise_aware(ro, scale, fit);
  else if (a.umbilics == "regions") ro.umbilics = UmbilicMethod::regions;
  RidgeReport report;
  {
    StageTicker ticker("umbilics and ridges", !a.quiet);
    report = extract_ridges(view(mesh), monge, ro);
  }
  const std::vector<float> colour_values = a.picture.values(monge);  // --color
  std::vector<MongeForm>().swap(monge);

  OutputSet outputs;  // all of -o, --png, --report appear, or none
  if (!a.output.empty()) {
    t = Clock::now();
    RidgeFileOptions fo;
    fo.binary = a.binary;
    write_ridges(a.output, report, fo);
    after.emplace_back("write", seconds_since(t));
  }
  if (!a.png.empty()) {
    t = Clock::now();
    StageTicker ticker("rendering " + a.png, !a.quiet);
    a.picture.apply(render, colour_values);
    write_png(a.png, render_ridges(view(mesh), report, render));
    after.emplace_back("render", seconds_since(t));
  }
  if (!a.report.empty()) {
    RidgeRunInfo info;
    info.input = a.input;
    info.vertices = mesh.num_vertices();
    info.faces = mesh.num_faces();
    info.fit = fit;
    info.scale = scale;
    info.warnings = fit_warns;
    info.ridges = ro;
    info.timings_s_before = before;
    info.timings_s_after = after;
    if (!sample.is_mesh)
      info.point_cloud_surface = {{"points", mesh.num_vertices()}, {"points_used", cloud.points_used},
                                  {"faces", mesh.num_faces()}, {"boundary_edges", cloud.boundary_edges},
                                  {"non_manifold_edges", cloud.non_manifold_edges},
                                  {"folded_faces_removed", cloud.folded_faces}, {"components", cloud.components},
                                  {"closed_components", cloud.closed_components},
                                  {"normals_flipped", cloud.normals_flipped}, {"seconds", cloud.seconds}};
    write_ridge_report(a.report, report, info);
  }
  outputs.commit();
  if (!a.quiet) {
    std::vector<std::pair<std::string, double>> all = before;
    all.insert(all.end(), report.timings_s.begin(), report.timings_s.end());
    all.insert(all.end(), after.begin(), after.end());
    print_summary(a, mesh.num_vertices(), mesh.num_faces(), fit, scale, report, all, sample.is_mesh ? nullptr : &cloud);
  }
  if (!a.quiet) {
    for (const std::string& w : fit_warns) print_warning("ridges", w);
    for (const std::string& w : report.warnings) print_warning("ridges", w);
  }
}

}  // namespace

void register_ridges_command(CLI::App& app) {
  auto args = std::make_shared<RidgesArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ridges",
      "Ridges and umbilics of a triangle mesh or a point cloud (thesis ch. 5): umbilics with their index and type, "
      "blue (k1) and red (k2) ridge lines tagged elliptic/hyperbolic, turning and purple points, strength and "
      "sharpness; as polylines, a JSON report and a picture. A point cloud's jets are fitted on its points, and "
      "the lines are traced on a surface through them (advancing-front reconstruction)");
  cmd->add_option("INPUT", args->input, "Triangle mesh (OFF, OBJ, PLY, STL) or point cloud (XYZ, PLY without faces)")
      ->check(cli_checks::input("mesh or point cloud"))
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "Ridge polylines by extension: .vtk (VTK legacy polydata, ParaView), .obj (v/l lines with vertex "
                  "colours, MeshLab), .ply (vertices and edges with colours)")
      ->check(cli_checks::output({".vtk", ".obj", ".ply"}));
  cmd->add_option("--report", args->report,
                  "JSON report: umbilics, ridge lines with their points, turning and purple points, timings, options")
      ->check(cli_checks::output({".json"}));
  auto* png = cmd->add_option("--png", args->png, "Picture of the shaded mesh with the ridges and umbilics (PNG)")
                  ->check(cli_checks::output({".png"}));
  cmd->add_option("--view", args->view,
                  "Viewing direction AZ,EL in degrees (azimuth around +z from +x, elevation above the xy plane). "
                  "Default: 30,35; a height field is seen from above (-60,55)")
      ->check(view_check())
      ->needs(png);
  cmd->add_option("--size", args->size, "Picture size WxH in pixels")->check(size_check())->needs(png)->capture_default_str();
  cmd->add_flag("--white", args->white, "White background in the picture (default dark)")->needs(png);
  cmd->add_flag("--no-legend", args->no_legend, "No legend in the picture")->needs(png);
  args->picture.add_to(*cmd, png, true);
  args->fit.add_to(*cmd);
  cmd->add_option("--tag", args->tag,
                  "Elliptic/hyperbolic tag: 3, the third-order rule on each triangle (§5.4.4); 4, the sign of P1 "
                  "(blue) or P2 (red), which needs degree 4")
      ->check(cli_checks::choice({"3", "4"}))
      ->capture_default_str();
  cmd->add_option("--umbilic-patch", args->umbilic_patch,
                  "Umbilic patch size, a multiple of the largest 1-ring grade (§5.4.2)")
      ->check(cli_checks::number(0.5, 100, "times the largest 1-ring grade"))
      ->capture_default_str();
  auto* filter = cmd->add_option("--filter", args->filter,
                                 "Drop ridge lines below --threshold of: strength (integral of |k|), sharpness "
                                 "(integral of |P/(k1-k2)| times the squared model size, needs degree 4) (§5.5)")
                     ->check(cli_checks::choice({"none", "strength", "sharpness"}))
                     ->capture_default_str();
  auto* threshold = cmd->add_option("--threshold", args->threshold, "Threshold of --filter, 0..1e15 (scale independent)")
                        ->check(cli_checks::number(0, 1e15))
                        ->needs(filter);
  filter->needs(threshold);
  cmd->add_option("--umbilic-method", args->umbilics,
                  "Umbilic detection: thesis (§5.4.2: a patch per triangle where k1 - k2 is least, index along its "
                  "contour), regions (the index of every triangle from a discrete connection, summing to the Euler "
                  "characteristic; singular triangles the data cannot resolve taken together), auto (regions when the "
                  "automatic scale found noise, with the line significance test; else thesis)")
      ->check(cli_checks::choice({"auto", "thesis", "regions"}))
      ->capture_default_str();
  cmd->add_option("--parts", args->parts,
                  "Cut the mesh into K parts (Morton order of the vertices), each fitted and traced with the halo it "
                  "needs, the lines joined across the parts: the same results as one part")
      ->check(cli_checks::integer(1, 1 << 20, "parts"))
      ->capture_default_str();
  cmd->add_option("--memory", args->memory,
                  "Out of core: read a binary PLY mesh part by part within about this much memory (e.g. 4G), the jets "
                  "kept on disk, the lines traced by parts and joined; the same outputs as in memory (no --png)")
      ->type_name("SIZE")
      ->check(cli_checks::format("SIZE", [](const std::string& s) { jetridge::parse_memory_size(s); }));
  cmd->add_flag("--crest", args->crest, "Keep crest lines only (elliptic ridges of max(|k1|, |k2|))");
  cmd->add_flag("--binary", args->binary, "Binary VTK or PLY (default ASCII)");
  cmd->add_flag("--lenient", args->lenient, "Accept isolated vertices and non-manifold edges instead of refusing the file");
  cmd->add_flag("--quiet,-q", args->quiet, "No summary and no progress on stderr");
  cmd->footer(
      "Colours: blue elliptic = blue, blue hyperbolic = green, red elliptic = red, red hyperbolic = yellow; a mixed\n"
      "line is coloured segment by segment. Umbilics: lemon = orange, monstar = magenta, star = cyan.\n"
      "Blue ridges are those of k1 (zeros of b0), red those of k2 (b3), k1 >= k2, normal outward on a closed mesh\n"
      "(docs/conventions.md). At least one of -o, --report, --png; every file appears only when complete.");
  cmd->callback([args] { run_ridges(*args); });
}
