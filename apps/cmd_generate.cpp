// jetridge generate SURFACE -o OUT.off: the thesis's test meshes.
#include "commands.hpp"

#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <cstdio>
#include <memory>

namespace {

struct GenerateArgs {
  std::string surface = "bezier";
  std::string output;
  int n = 0;  // 0: the surface's default resolution
  double perturbation = 0.0;
  std::uint64_t seed = 1;
};

// Domain and default grid of each height field.
struct GridSpec {
  double u0, u1, v0, v1;
  int n;
};
GridSpec grid_spec(const std::string& name) {
  if (name == "bezier") return {0, 1, 0, 1, 244};  // 245^2 = 60025 vertices, the thesis's 60k grid
  return {-0.5, 0.5, -0.5, 0.5, 64};
}

}  // namespace

jetridge::TriMesh generate_height_field(const std::string& name, int n, double perturbation, std::uint64_t seed) {
  const GridSpec g = grid_spec(name);
  const int res = n > 0 ? n : g.n;
  return jetridge::height_field_grid(jetridge::HeightField::from_name(name), g.u0, g.u1, g.v0, g.v1, res, res,
                                     perturbation, seed);
}

void register_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "Make the thesis's test surfaces as triangle meshes");
  cmd->add_option("SURFACE", args->surface,
                  "bezier: the (4,4) Bezier height field of eq. 3.15-3.16 over [0,1]^2; exp: 0.1 exp(2u+v-v^2) and "
                  "poly: 4u^2+2v^2 over [-0.5,0.5]^2 (§4.7.1)")
      ->check(CLI::IsMember({"bezier", "exp", "poly"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output mesh (.off, .csv and .ply are not meshes: use .off)")->required();
  cmd->add_option("-n,--resolution", args->n, "Grid cells per side (default: bezier 244, i.e. 60025 vertices; others 64)")
      ->check(CLI::Range(1, 20000));
  cmd->add_option("--perturb", args->perturbation,
                  "Move each grid point by (delta h, delta' h), delta, delta' uniform in [0, P] (the thesis uses 0.9)")
      ->check(CLI::Range(0.0, 0.99));
  cmd->add_option("--seed", args->seed, "Random seed of the perturbation")->capture_default_str();
  cmd->callback([args] {
    const jetridge::TriMesh mesh = generate_height_field(args->surface, args->n, args->perturbation, args->seed);
    jetridge::write_off(args->output, jetridge::view(mesh));
    std::printf("%s: %zu vertices, %zu faces\n", args->output.c_str(), mesh.num_vertices(), mesh.num_faces());
  });
}
