// jetridge generate SURFACE [options] -o OUT.off: the thesis's test meshes.
#include "cli_checks.hpp"
#include "commands.hpp"
#include "memory.hpp"

#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <sys/resource.h>
#include <array>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace {

// Domain and default grid of each height field.
struct GridSpec {
  double u0, u1, v0, v1;
  int n;
};
GridSpec grid_spec(const std::string& name) {
  if (name == "bezier") return {0, 1, 0, 1, 244};  // 245^2 = 60025 vertices, the thesis's 60k grid
  return {-0.5, 0.5, -0.5, 0.5, 64};
}

// --points N: a random area-uniform sample of N points instead of a mesh, as XYZ.
struct CloudArgs {
  std::size_t points = 0;
  bool normals = false;
};

struct GridArgs {
  int n = 0;  // 0: the surface's default resolution
  double perturbation = 0.0;
  std::uint64_t seed = 1;
  CloudArgs cloud;
};

struct EllipsoidArgs {
  std::vector<double> axes{1, 0.8, 0.6};
  std::size_t vertices = 10242;
  int frequency = 0;
  int relax = -1;  // 8 n
  std::uint64_t seed = 1;
  CloudArgs cloud;
};

struct TorusArgs {
  double R = 1, r = 0.4;
  std::size_t vertices = 10000;
  int around = 0, tube = 0;
};

struct BlendArgs {
  std::size_t vertices = 40000;
  double angle = 30, radius = 0, distance = 0, error_bound = 1e-7;
  std::uint64_t seed = 1;
  CloudArgs cloud;
};

// Imperfections of any generated mesh: irregular vertices (Delaunay refinement) and
// Gaussian noise along the exact normals, as in a scan.
struct ImperfectArgs {
  double noise = 0;  // sigma as a fraction of the mean edge length
  std::uint64_t noise_seed = 1;
  bool irregular = false;
};

void add_noise_options(CLI::App* cmd, ImperfectArgs& a) {
  cmd->add_option("--noise", a.noise,
                  "Move every vertex along the exact normal by Gaussian noise of this standard deviation, as a "
                  "fraction of the mean edge length (0.01: 1 %)")
      ->check(cli_checks::number(0, 10, "mean edge lengths"));
  cmd->add_option("--noise-seed", a.noise_seed, "Seed of the noise")->check(cli_checks::seed())->capture_default_str();
}

// The noise of --noise on a mesh of the surface, with its exact normals.
template <class Surface>
void apply_noise(jetridge::TriMesh& mesh, const Surface& surface, const ImperfectArgs& a) {
  if (a.noise == 0) return;
  const std::vector<double> normals = jetridge::exact_normals(surface, jetridge::view(mesh));
  jetridge::perturb_along_normals(mesh, normals, a.noise, a.noise_seed);
}

// A finite length > 0 in model units (the surfaces are of size about 1).
const CLI::Validator kPositive = cli_checks::number(0, 1e6, "model units", true);

// Peak memory per vertex of each generator: maximum resident size over vertices measured with
// /usr/bin/time (torus, grid 58 MB and ellipsoid 146 MB at 1e6 vertices, blend 104 MB at 4e4),
// rounded up.
constexpr double grid_bytes_per_vertex = 100, ellipsoid_bytes_per_vertex = 200, torus_bytes_per_vertex = 100,
                 blend_bytes_per_vertex = 3000;

// Only OFF holds a mesh among jetridge's writers; refuse other extensions
// rather than writing OFF under a misleading name.
void check_output(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".off")
    throw std::invalid_argument(path + ": the mesh is written as OFF: name the output *.off (grids: or *.ply)");
}

void add_cloud_options(CLI::App* cmd, CloudArgs& cloud) {
  cmd->add_option("--points", cloud.points,
                  "Write a point cloud instead: N random points, area-uniform on the surface (no mesh), as XYZ "
                  "(*.xyz), from --seed")
      ->check(cli_checks::integer(4, 100000000));
  cmd->add_flag("--normals", cloud.normals, "With --points: write the exact unit normals too (x y z nx ny nz)");
}

// Only XYZ holds a cloud.
void check_cloud_output(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".xyz") throw std::invalid_argument(path + ": the point cloud is written as XYZ: name the output *.xyz");
}

void write_cloud(const std::string& output, const jetridge::PointCloud& cloud, double seconds) {
  jetridge::write_xyz(output, cloud);
  std::printf("%s: %zu points%s (%.2f s)\n", output.c_str(), cloud.num_points(), cloud.has_normals() ? " with normals" : "",
              seconds);
}

void write(const std::string& output, const jetridge::TriMesh& mesh, double seconds) {
  jetridge::write_off(output, jetridge::view(mesh));
  std::printf("%s: %zu vertices, %zu faces (%.2f s)\n", output.c_str(), mesh.num_vertices(), mesh.num_faces(), seconds);
}

// Refuses, before any work, a mesh whose estimated peak memory (measured bytes per vertex of
// each generator) exceeds what is available, instead of failing later in an allocation.
void check_memory(const std::string& what, double vertices, double bytes_per_vertex) {
  const double need = vertices * bytes_per_vertex, have = cli_memory::available_bytes();
  if (have > 0 && need > have) {
    char text[256];
    std::snprintf(text, sizeof text, "%s: %.3g vertices need about %.3g GB of memory, more than the %.3g GB available",
                  what.c_str(), vertices, need / 1e9, have / 1e9);
    throw std::runtime_error(text);
  }
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CLI::App* add_output(CLI::App* cmd, std::string& output) {
  cmd->add_option("-o,--output", output,
                  "Output mesh, OFF (*.off) or, for the grids, binary PLY written as it is generated (*.ply: meshes "
                  "larger than memory), or with --points the point cloud, XYZ (*.xyz); written atomically")
      ->check(cli_checks::output({".off", ".ply", ".xyz"}))
      ->required();
  return cmd;
}

void add_grid_command(CLI::App* generate, const std::string& name, const std::string& what,
                      const std::shared_ptr<std::string>& output) {
  auto args = std::make_shared<GridArgs>();
  auto imperfect = std::make_shared<ImperfectArgs>();
  CLI::App* cmd = generate->add_subcommand(name, what);
  add_output(cmd, *output);
  const GridSpec g = grid_spec(name);
  cmd->add_option("-n,--resolution", args->n,
                  "Grid cells per side (default " + std::to_string(g.n) + ", i.e. " +
                      std::to_string((g.n + 1) * (g.n + 1)) + " vertices)")
      ->check(cli_checks::integer(1, 20000));
  cmd->add_option("--perturb", args->perturbation,
                  "Move each grid point by (delta h, delta' h), delta, delta' uniform in [0, P] (the thesis uses 0.9)")
      ->check(cli_checks::number(0, 0.99, "grid steps"));
  cmd->add_option("--seed", args->seed, "Random seed of the perturbation or of --points")->check(cli_checks::seed())->capture_default_str();
  cmd->add_flag("--irregular", imperfect->irregular,
                "An irregular mesh instead of the grid: CGAL's 2D Delaunay refinement of the domain with about as "
                "many vertices as the grid, lifted onto the surface");
  add_noise_options(cmd, *imperfect);
  add_cloud_options(cmd, args->cloud);
  cmd->callback([args, imperfect, output, name] {
    if (args->cloud.points > 0) {
      check_cloud_output(*output);
      const auto t0 = std::chrono::steady_clock::now();
      const GridSpec g = grid_spec(name);
      const jetridge::PointCloud c = jetridge::sample_height_field(jetridge::HeightField::from_name(name), g.u0, g.u1, g.v0,
                                                                   g.v1, args->cloud.points, args->seed, args->cloud.normals);
      write_cloud(*output, c, since(t0));
      return;
    }
    std::string ext = output->size() >= 4 ? output->substr(output->size() - 4) : "";
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".ply") {
      // Binary PLY, streamed: meshes larger than memory.
      if (imperfect->irregular || imperfect->noise != 0)
        throw std::invalid_argument(*output + ": --irregular and --noise write OFF: name the output *.off");
      const auto t0 = std::chrono::steady_clock::now();
      const GridSpec g = grid_spec(name);
      const int n = args->n > 0 ? args->n : g.n;
      const std::size_t nv = (n + 1ull) * (n + 1ull), nf = 2ull * n * n;
      jetridge::PlyMeshStream ply(*output, nv, nf);
      jetridge::height_field_grid_stream(jetridge::HeightField::from_name(name), g.u0, g.u1, g.v0, g.v1, n, n,
                                         args->perturbation, args->seed, [&](const double* p) { ply.vertex(p); },
                                         [&](const jetridge::index_t* t) { ply.face(t); });
      ply.commit();
      std::printf("%s: %zu vertices, %zu faces, binary PLY (%.2f s)\n", output->c_str(), nv, nf, since(t0));
      return;
    }
    check_output(*output);
    if (imperfect->irregular && args->perturbation != 0)
      throw std::invalid_argument("--perturb moves grid points: it does not apply to --irregular");
    check_memory("generate " + name, (args->n + 1.0) * (args->n + 1.0), grid_bytes_per_vertex);
    const auto t0 = std::chrono::steady_clock::now();
    const jetridge::HeightField f = jetridge::HeightField::from_name(name);
    jetridge::TriMesh mesh;
    if (imperfect->irregular) {
      const GridSpec g = grid_spec(name);
      const std::size_t n = static_cast<std::size_t>(args->n > 0 ? args->n : g.n);
      mesh = jetridge::irregular_height_field_mesh(f, g.u0, g.u1, g.v0, g.v1, (n + 1) * (n + 1));
    } else {
      mesh = generate_height_field(name, args->n, args->perturbation, args->seed);
    }
    apply_noise(mesh, f, *imperfect);
    write(*output, mesh, since(t0));  // mesh made before the time is read
  });
}

void add_ellipsoid_command(CLI::App* generate, const std::shared_ptr<std::string>& output) {
  auto args = std::make_shared<EllipsoidArgs>();
  auto imperfect = std::make_shared<ImperfectArgs>();
  CLI::App* cmd = generate->add_subcommand("ellipsoid", "An ellipsoid with three distinct axes (Figs. 3.14-3.15)");
  cmd->footer(
      "The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1; with a > b > c its 4 umbilics (index +1/2) lie in the xz-plane\n"
      "at x = +-a sqrt((a^2-b^2)/(a^2-c^2)), z = +-c sqrt((b^2-c^2)/(a^2-c^2)). The mesh is a geodesic icosahedron of\n"
      "frequency n (10 n^2 + 2 vertices: n = 32 gives 10242, n = 64 gives 40962) scaled to the axes, then relaxed on\n"
      "the surface by springs of equal rest length so the triangles are near-equilateral and of near-equal size.\n"
      "Vertices on the ellipsoid to rounding, faces counter-clockwise seen from outside.");
  add_output(cmd, *output);
  cmd->add_option("--axes", args->axes, "Semi-axes a b c along x, y, z")
      ->expected(3)
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--vertices", args->vertices,
                  "About this many vertices: the frequency n whose 10 n^2 + 2 is nearest")
      ->check(cli_checks::integer(12, 100000000))
      ->capture_default_str();
  cmd->add_option("--frequency", args->frequency, "The frequency n itself (overrides --vertices)")
      ->check(cli_checks::integer(1, 3000));
  cmd->add_option("--relax", args->relax,
                  "Relaxation steps on the surface (default 8 n, converged; 0: the scaled geodesic sphere)")
      ->check(cli_checks::integer(0, 1000000));
  cmd->add_flag("--irregular", imperfect->irregular,
                "An irregular mesh instead: CGAL's Surface_mesher (Delaunay refinement) with about --vertices "
                "vertices and its default error bound, vertices left off the surface by a few % of an edge");
  cmd->add_option("--seed", args->seed, "Seed of CGAL's random initial points (--irregular) and of --points")
      ->check(cli_checks::seed())->capture_default_str();
  add_noise_options(cmd, *imperfect);
  add_cloud_options(cmd, args->cloud);
  cmd->callback([args, imperfect, output] {
    const jetridge::Ellipsoid e(args->axes[0], args->axes[1], args->axes[2]);
    if (args->cloud.points > 0) {
      check_cloud_output(*output);
      const auto t0 = std::chrono::steady_clock::now();
      const jetridge::PointCloud c = jetridge::sample_ellipsoid(e, args->cloud.points, args->seed, args->cloud.normals);
      write_cloud(*output, c, since(t0));  // cloud made before the time is read
      return;
    }
    check_output(*output);
    if (imperfect->irregular && (args->frequency > 0 || args->relax >= 0))
      throw std::invalid_argument("--frequency and --relax shape the geodesic mesh: they do not apply to --irregular");
    const auto t0 = std::chrono::steady_clock::now();
    jetridge::TriMesh mesh;
    if (imperfect->irregular) {
      mesh = jetridge::irregular_ellipsoid_mesh(e, args->vertices, args->seed);
    } else {
      const int n = args->frequency > 0 ? args->frequency : jetridge::ellipsoid_frequency(args->vertices);
      check_memory("generate ellipsoid", 10.0 * n * n + 2, ellipsoid_bytes_per_vertex);
      mesh = jetridge::ellipsoid_mesh(e, n, args->relax);
    }
    apply_noise(mesh, e, *imperfect);
    write(*output, mesh, since(t0));
  });
}

void add_torus_command(CLI::App* generate, const std::shared_ptr<std::string>& output) {
  auto args = std::make_shared<TorusArgs>();
  auto imperfect = std::make_shared<ImperfectArgs>();
  CLI::App* cmd = generate->add_subcommand("torus", "A torus (no umbilics, Euler characteristic 0)");
  cmd->footer(
      "The torus of axis z, centre circle of radius R in the plane z = 0, tube of radius r: with t the angle around\n"
      "the tube, k1 = -cos t / (R + r cos t) along the parallels and k2 = -1/r along the meridians. The mesh is a\n"
      "regular grid of its two angles, every other ring shifted by half a step (isosceles triangles); vertices on\n"
      "the torus to rounding, faces counter-clockwise seen from outside.");
  add_output(cmd, *output);
  cmd->add_option("-R,--major-radius", args->R, "Radius R of the centre circle")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("-r,--minor-radius", args->r, "Radius r of the tube (< R)")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--vertices", args->vertices,
                  "About this many vertices, the grid chosen for near-equilateral triangles on top of the tube")
      ->check(cli_checks::integer(12, 100000000))
      ->capture_default_str();
  cmd->add_option("--around", args->around, "Points per ring around the z axis (with --tube, overrides --vertices)")
      ->check(cli_checks::integer(3, 1000000));
  cmd->add_option("--tube", args->tube, "Rings around the tube, even (with --around)")->check(cli_checks::integer(4, 1000000));
  add_noise_options(cmd, *imperfect);
  cmd->callback([args, imperfect, output] {
    check_output(*output);
    if ((args->around > 0) != (args->tube > 0)) throw std::invalid_argument("torus: give both --around and --tube");
    if (args->tube % 2 != 0) throw std::invalid_argument("torus: --tube must be even");
    const auto t0 = std::chrono::steady_clock::now();
    const jetridge::Torus torus(args->R, args->r);
    std::array<int, 2> res = {args->around, args->tube};
    if (args->around == 0) res = jetridge::torus_resolution(torus, args->vertices);
    check_memory("generate torus", static_cast<double>(res[0]) * res[1], torus_bytes_per_vertex);
    jetridge::TriMesh mesh = jetridge::torus_mesh(torus, res[0], res[1]);
    apply_noise(mesh, torus, *imperfect);
    write(*output, mesh, since(t0));
  });
}

void add_blend_command(CLI::App* generate, const std::shared_ptr<std::string>& output) {
  auto args = std::make_shared<BlendArgs>();
  auto imperfect = std::make_shared<ImperfectArgs>();
  CLI::App* cmd = generate->add_subcommand("blend", "The implicit blend of two ellipsoids (eq. 3.13-3.14, Fig. 3.16)");
  cmd->footer(
      "The surface 1 - exp(-0.7(x^2/0.15^2 + y^2/0.25^2 + z^2/0.35^2 - 1))\n"
      "            - exp(-0.7((x-0.25)^2/0.1^2 + (y-0.1)^2/0.2^2 + (z-0.1)^2/0.3^2 - 1)) = 0\n"
      "(6 umbilics of index +1/2 and 2 of index -1/2), meshed by CGAL's Surface_mesher (the Boissonnat-Oudot\n"
      "algorithm the thesis used) with Surface_mesh_default_criteria_3(angle, radius, distance) and the manifold\n"
      "tag; the vertices are then moved onto the surface by Newton steps and the faces oriented outward. The\n"
      "result is a closed 2-manifold of genus 0. A few seconds for 40k vertices; the same --seed gives the same file.");
  add_output(cmd, *output);
  cmd->add_option("--vertices", args->vertices,
                  "About this many vertices (sets --radius and --distance from a measured density; within a few %)")
      ->check(cli_checks::integer(100, 50000000))
      ->capture_default_str();
  cmd->add_option("--angle", args->angle, "Lower bound on facet angles, degrees (Surface_mesh_default_criteria_3)")
      ->check(cli_checks::number(1, 30, "degrees"))
      ->capture_default_str();
  cmd->add_option("--radius", args->radius,
                  "Upper bound on the radii of surface Delaunay balls (default from --vertices: 0.0045 at 40000)")
      ->check(kPositive);
  cmd->add_option("--distance", args->distance,
                  "Upper bound on the distance from a facet's circumcentre to its surface Delaunay ball's centre "
                  "(default: radius / 10)")
      ->check(kPositive);
  cmd->add_option("--error-bound", args->error_bound,
                  "Precision of the mesher's surface intersections, relative to the bounding radius")
      ->check(cli_checks::number(1e-15, 1e-2))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of CGAL's random initial points, and of --points")->check(cli_checks::seed())->capture_default_str();
  auto* irregular = cmd->add_flag("--irregular", imperfect->irregular,
                                  "Leave the vertices where the mesher puts them with CGAL's default error bound "
                                  "1e-3 (off the surface by a few % of an edge, like a scan) instead of moving them "
                                  "onto the surface; about --vertices vertices");
  add_noise_options(cmd, *imperfect);
  add_cloud_options(cmd, args->cloud);
  for (const char* o : {"--angle", "--radius", "--distance", "--error-bound"}) irregular->excludes(cmd->get_option(o));
  cmd->callback([args, imperfect, output] {
    if (args->cloud.points > 0) check_cloud_output(*output);
    else check_output(*output);
    const auto t0 = std::chrono::steady_clock::now();
    check_memory("generate blend", static_cast<double>(args->vertices), blend_bytes_per_vertex);
    const jetridge::EllipsoidBlend blend;
    if (imperfect->irregular) {
      jetridge::TriMesh mesh = jetridge::irregular_blend_mesh(blend, args->vertices, args->seed);
      apply_noise(mesh, blend, *imperfect);
      write(*output, mesh, since(t0));
      return;
    }
    jetridge::SurfaceMesherCriteria c = jetridge::blend_criteria(args->vertices);
    c.angle = args->angle;
    if (args->radius > 0) {
      c.radius = args->radius;
      c.distance = args->radius / 10;
    }
    if (args->distance > 0) c.distance = args->distance;
    c.error_bound = args->error_bound;
    c.seed = args->seed;
    jetridge::TriMesh mesh = jetridge::blend_mesh(blend, c);
    if (args->cloud.points > 0) {
      // Sampled on the mesh's triangles (--vertices sets its fineness), each point projected onto the surface.
      const jetridge::PointCloud cloud = jetridge::sample_implicit(blend, mesh, args->cloud.points, args->seed, args->cloud.normals);
      write_cloud(*output, cloud, since(t0));
      return;
    }
    apply_noise(mesh, blend, *imperfect);
    write(*output, mesh, since(t0));
  });
}

}  // namespace

jetridge::TriMesh generate_height_field(const std::string& name, int n, double perturbation, std::uint64_t seed) {
  const GridSpec g = grid_spec(name);
  const int res = n > 0 ? n : g.n;
  return jetridge::height_field_grid(jetridge::HeightField::from_name(name), g.u0, g.u1, g.v0, g.v1, res, res,
                                     perturbation, seed);
}

void register_generate_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Make the thesis's test surfaces as triangle meshes: 'jetridge generate SURFACE -o OUT.off [options]', "
      "SURFACE one of bezier, exp, poly, ellipsoid, torus, blend ('jetridge generate SURFACE --help' for its "
      "parameters)");
  cmd->require_subcommand(1);
  auto output = std::make_shared<std::string>();
  add_grid_command(cmd, "bezier", "The (4,4) Bezier height field of eq. 3.15-3.16 on a grid over [0,1]^2", output);
  add_grid_command(cmd, "exp", "The graph of 0.1 exp(2u + v - v^2) over [-0.5,0.5]^2 (§4.7.1)", output);
  add_grid_command(cmd, "poly", "The graph of 4u^2 + 2v^2 over [-0.5,0.5]^2 (§4.7.1)", output);
  add_ellipsoid_command(cmd, output);
  add_torus_command(cmd, output);
  add_blend_command(cmd, output);
}
