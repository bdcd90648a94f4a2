// jetridge polysurf umbilics SURFACE --json UMB.json [--width W]: the exact umbilics of a
// polynomial parametric surface (thesis §7.3.2), counted, in certified boxes, classified
// 1-ridge / 3-ridge (polysurf_umbilics.hpp).
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <jetridge/polysurf_io.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <stdexcept>

namespace {

namespace ps = jetridge::polysurf;

struct UmbilicArgs {
  std::string surface, json, width = "1e-6";
};

void run_umbilics(const UmbilicArgs& a) {
  const std::optional<ps::Rational> width = ps::Rational::parse(a.width);
  if (!width || width->sign() <= 0) throw std::invalid_argument("--width must be a positive number, not '" + a.width + "'");
  polysurf_cli::StepTicker ticker;
  ps::UmbilicOptions options;
  options.width = *width;
  options.progress = ticker.callback();
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  ps::UmbilicSet u;
  try {
    u = ps::umbilics(surface, options);
  } catch (const ps::SurfaceError& e) {
    throw ps::SurfaceError(a.surface + ": " + e.what());
  } catch (const ps::UmbilicError& e) {
    throw ps::UmbilicError(a.surface + ": " + e.what());
  }
  ticker.step("writing " + a.json);
  jetridge::write_file_atomic(a.json, ps::umbilics_json(u, surface, a.surface, *width));
  ticker.step("");
  // ridges 0: the sign of the Monge cubic's discriminant could not be certified (delta(P3) = 0).
  long three = 0, one = 0, unclassified = 0;
  for (const ps::Umbilic& m : u.umbilics) (m.ridges == 3 ? three : m.ridges == 1 ? one : unclassified) += 1;
  std::string kinds = std::to_string(three) + " 3-ridge, " + std::to_string(one) + " 1-ridge";
  if (unclassified > 0)
    kinds += ", " + std::to_string(unclassified) + " unclassified, delta(P3) = 0: neither 1- nor 3-ridge is certain";
  std::printf("S_u: %ld complex solutions, %ld real, %ld in the domain (%s), %.3f s -> %s\n", u.complex_solutions,
              u.real_solutions, u.in_domain, kinds.c_str(), u.seconds, a.json.c_str());
}

}  // namespace

void register_polysurf_umbilics_command(CLI::App* polysurf) {
  auto a = std::make_shared<UmbilicArgs>();
  CLI::App* c = polysurf->add_subcommand(
      "umbilics",
      "Exact umbilics (thesis §7.3.2): the solutions of A - D = B = C = 0 counted (distinct complex, real, "
      "in the domain), each real one in the domain in a certified box, classified 1-ridge / 3-ridge by the "
      "sign of the discriminant of its Monge cubic (Prop. 6)");
  c->footer(
      "Each box [u_box] x [v_box] contains exactly one umbilic (proved by exact elimination, "
      "subresultants and Descartes isolation; Arb balls for v), and is at most --width wide in u and v. "
      "u_box/v_box are doubles rounded outward; u_box_exact/v_box_exact the exact rational box.");
  c->add_option("SURFACE", a->surface, "Surface file (examples/*.surf)")->check(polysurf_cli::surface_file())->required();
  c->add_option("--json", a->json,
                "Output JSON: complex, real, in_domain, umbilics [{u_box, v_box, u, v, ridges, u_box_exact, "
                "v_box_exact}], method, seconds")
      ->check(cli_checks::output({".json"}))
      ->required();
  c->add_option("--width", a->width, "Largest box width in u and in v (exact decimal or fraction, > 0)")
      ->check(polysurf_cli::box_width())
      ->capture_default_str();
  c->callback([a] { run_umbilics(*a); });
}
