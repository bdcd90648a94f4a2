// jetridge view INPUT [--ridges REPORT.json] [--curvature CSV|PLY] -o VIEW.html: an interactive
// viewer in one self-contained HTML file (no network, no server).
#include "cli_checks.hpp"
#include "commands.hpp"
#include "fit_options.hpp"

#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_sample.hpp>
#include <jetridge/render.hpp>
#include <jetridge/view.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

struct ViewArgs {
  std::string input, output, ridges, curvature, up, topology;
  int grid = 200;
  long long coarse_above = 500000;
  FitCliOptions fit;
  bool no_jets = false, no_deflate = false, lenient = false, quiet = false;
};

void run_view(const ViewArgs& a) {
  using namespace jetridge;
  if (!viewer_available())
    throw std::invalid_argument("this jetridge was built without the viewer's script: run npm ci in viewer/ and rebuild");
  ViewOptions vo;
  vo.title = std::filesystem::path(a.input).filename().string();
  if (!a.up.empty()) vo.up = parse_up_axis(a.up);
  vo.deflate = !a.no_deflate;
  vo.coarse_above = static_cast<std::size_t>(a.coarse_above);
  const EstimateOptions fit = a.fit.resolve();
  ReadOptions ro;
  ro.lenient = a.lenient;
  // A polynomial surface (.surf): Phi on a grid of its domain, and its certified graph when given.
  const bool parametric = std::filesystem::path(a.input).extension() == ".surf";
  if (!parametric && !a.topology.empty())
    throw std::invalid_argument("--topology needs the polynomial surface (.surf) it was computed from as INPUT");
  TriMesh mesh;
  std::vector<double> uv;
  ViewGraph graph;
  if (parametric) {
    const polysurf::Surface surface = polysurf::read_surface_file(a.input);
    const polysurf::Domain& d = surface.domain;
    const std::array<double, 4> domain{d.u0.to_double(), d.u1.to_double(), d.v0.to_double(), d.v1.to_double()};
    const polysurf::SurfaceSampler phi(surface);
    mesh = parametric_grid(phi, domain, a.grid, uv);
    if (!a.topology.empty()) {
      graph = read_topology_graph(a.topology);
      for (int k = 0; k < 4; ++k)
        if (std::abs(graph.domain[k] - domain[k]) > 1e-12 * (1 + std::abs(domain[k])))
          throw std::invalid_argument("--topology " + a.topology + ": its domain is not the surface's (another surface?)");
      lift_graph(graph, phi);
      vo.graph = &graph;
      vo.mesh_uv = uv;
    }
  } else {
    mesh = read_mesh(a.input, ro);
  }
  RidgeReport report;
  if (!a.ridges.empty()) report = read_ridge_report(a.ridges);
  // The quantities: from the file given, else fitted here (the default jets of `curvature`).
  std::vector<MongeForm> forms;
  if (!a.curvature.empty()) forms = read_quantities(a.curvature, mesh.num_vertices());
  else if (!a.no_jets) forms = estimate_mesh(mesh, fit);
  write_viewer_html(a.output, view(mesh), forms, a.ridges.empty() ? nullptr : &report, vo);
  if (!a.quiet)
    std::printf("view       %s: %zu vertices, %zu faces%s%s%s -> %s (%.1f MB)\n", a.input.c_str(), mesh.num_vertices(),
                mesh.num_faces(), forms.empty() ? "" : ", quantities",
                a.ridges.empty() ? "" : (", " + std::to_string(report.lines.size()) + " ridge lines").c_str(),
                a.topology.empty() ? "" : (", certified graph of " + std::to_string(graph.num_vertices()) + " vertices").c_str(),
                a.output.c_str(), std::filesystem::file_size(a.output) / 1e6);
}

}  // namespace

void register_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write an interactive viewer: one self-contained HTML file (WebGL, no network, no server) with the mesh "
      "coloured by any curvature quantity, the ridges by class with strength/sharpness filters, umbilics, turning "
      "and purple points, principal directions, and the values of a clicked vertex");
  cmd->add_option("INPUT", args->input,
                  "Triangle mesh (OFF, OBJ, PLY, STL), or a polynomial surface (.surf, as polysurf reads it): drawn as "
                  "Phi on a grid of its domain")->check(cli_checks::input("mesh or surface"))->required();
  cmd->add_option("-o,--output", args->output, "VIEW.html")->check(cli_checks::output({".html", ".htm"}))->required();
  cmd->add_option("--ridges", args->ridges, "The JSON report of jetridge ridges --report (of the same mesh)")
      ->check(cli_checks::input("ridge report"));
  auto* curv = cmd->add_option("--curvature", args->curvature,
                               "Per-vertex quantities: the CSV or PLY of jetridge curvature (of the same mesh). "
                               "Default: fitted here with the options below")
                   ->check(cli_checks::input("quantities"));
  cmd->add_option("--topology", args->topology,
                  "The certified ridge graph of INPUT (.surf): the JSON of jetridge polysurf topology --json, drawn on "
                  "the surface and, with a switch, over the domain (u, v)")
      ->check(cli_checks::input("topology graph"));
  cmd->add_option("--grid", args->grid, "Points per side of the grid of a .surf INPUT (default 200)")
      ->check(cli_checks::integer(2, 4096, "points"));
  cmd->add_option("--up", args->up, "World axis up at first: x, y, z, -x, -y, -z (default z)")
      ->check(cli_checks::choice({"x", "y", "z", "-x", "-y", "-z"}));
  cmd->add_flag("--no-jets", args->no_jets, "No quantities (shading and ridges only)")->excludes(curv);
  cmd->add_option("--coarse-above", args->coarse_above,
                  "Meshes with more faces get a coarse copy (about 120 000 triangles, meshoptimizer's clustering) "
                  "drawn first and while the view moves, as software WebGL draws a million triangles in seconds; "
                  "0: never (default 500000)")
      ->check(cli_checks::integer(0, 4000000000LL, "faces"));
  cmd->add_flag("--no-deflate", args->no_deflate, "Arrays not deflated: a larger file (about 1.6 times) that opens faster");
  args->fit.add_to(*cmd);
  cmd->add_flag("--lenient", args->lenient, "Accept isolated vertices and non-manifold edges");
  cmd->add_flag("--quiet,-q", args->quiet, "No summary");
  cmd->footer(
      "Example: jetridge ridges m.off --report r.json && jetridge view m.off --ridges r.json -o m.html\n"
      "         jetridge polysurf topology s.surf --json g.json && jetridge view s.surf --topology g.json -o s.html\n"
      "Open the file in a browser: drag to orbit, right-drag to pan, wheel to zoom; click a vertex for its values.");
  cmd->callback([args] { run_view(*args); });
}
