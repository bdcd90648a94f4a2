// jetridge polysurf curve|turning SURFACE -o OUT.txt [--stats STATS.json]: the exact ridge
// polynomial P (thesis Thm. 14) and turning-point polynomial Q (Thm. 15) of a polynomial
// parametric surface. Further subcommands attach to the CLI::App this file registers.
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace {

namespace ps = jetridge::polysurf;
using Clock = std::chrono::steady_clock;

struct CurveArgs {
  std::string surface, output, stats, check = "exact", time_limit;
};

// The surface file, with SurfaceError messages prefixed by its path.
template <class F>
auto with_surface_path(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const ps::SurfaceError& e) {
    throw ps::SurfaceError(path + ": " + e.what());
  }
}

void add_common_options(CLI::App* cmd, CurveArgs& a, const char* what) {
  cmd->add_option("SURFACE", a.surface,
                  "Surface file: 'domain u0 u1 v0 v1' and 'height <poly>', or 'x/y/z <poly>', or 'bezier M N' "
                  "and its control points (examples/*.surf)")
      ->check(polysurf_cli::surface_file())
      ->required();
  cmd->add_option(
         "-o,--output", a.output,
         std::string(what) + " as one line 'c*u^i*v^j + ...' in OUT.txt (readable by Singular, Maple, PARI/GP); - for stdout")
      ->check(cli_checks::output({".txt"}, true))
      ->required();
  cmd->add_option("--stats", a.stats, "JSON: terms, total_degree, degree_u, degree_v, max_coeff_digits, seconds")
      ->check(cli_checks::output({".json"}));
  cmd->add_option("--check", a.check,
                  "Self-check of the identities: exact (as polynomials), modular (random points mod a prime), none")
      ->check(cli_checks::choice({"exact", "modular", "none"}))
      ->capture_default_str();
  cmd->add_option("--time-limit", a.time_limit,
                  "Stop with an error after this many seconds, greater than 0 and at most 1e7, wherever the "
                  "computation is; nothing is written. Default none")
      ->check(polysurf_cli::time_limit());
}

void summary(const std::string& name, const ps::ZPoly& p, double seconds, const std::string& output) {
  const ps::PolyStats s = ps::stats(p);
  std::FILE* out = output == "-" ? stderr : stdout;
  std::fprintf(out, "%s: %ld terms, total degree %ld (u: %ld, v: %ld), coefficients up to %ld digits, %.3f s%s%s\n",
               name.c_str(), s.terms, s.total_degree, s.degree_u, s.degree_v, s.max_coeff_digits, seconds,
               output == "-" ? "" : " -> ", output == "-" ? "" : output.c_str());
}

nlohmann::json base_stats(const ps::Surface& s, const std::string& path, const std::string& check) {
  return {{"surface", path}, {"kind", polysurf_cli::kind_name(s.kind)}, {"self_check", check}};
}

void run_curve(const CurveArgs& a) {
  const auto start = Clock::now();
  const auto deadline = polysurf_cli::parse_time_limit(a.time_limit, start);
  polysurf_cli::StepTicker ticker;
  if (deadline) ticker.set_deadline(*deadline, a.time_limit);
  ps::ComputeOptions options;
  options.check = polysurf_cli::parse_check(a.check);
  options.progress = ticker.callback();
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  const ps::RidgeCurve r = with_surface_path(a.surface, [&] { return ps::ridge_curve(surface, options); });
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ticker.step("writing " + a.output);
  polysurf_cli::write_polynomial(a.output, r.P);
  if (!a.stats.empty()) {
    nlohmann::json j = base_stats(surface, a.surface, a.check);
    j["polynomial"] = "P";
    j.update(polysurf_cli::stats_json(r.P));
    j["det_I_power_removed"] = r.detI_power;
    j["seconds"] = seconds;
    polysurf_cli::write_json(a.stats, j);
  }
  ticker.step("");
  summary("P", r.P, seconds, a.output);
}

void run_turning(const CurveArgs& a) {
  const auto start = Clock::now();
  const auto deadline = polysurf_cli::parse_time_limit(a.time_limit, start);
  polysurf_cli::StepTicker ticker;
  if (deadline) ticker.set_deadline(*deadline, a.time_limit);
  ps::ComputeOptions options;
  options.check = polysurf_cli::parse_check(a.check);
  options.progress = ticker.callback();
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  const ps::RidgeCurve r = with_surface_path(a.surface, [&] { return ps::ridge_curve(surface, options); });
  const ps::TurningCurve t = with_surface_path(a.surface, [&] { return ps::turning_curve(r, options); });
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ticker.step("writing " + a.output);
  polysurf_cli::write_polynomial(a.output, t.Q);
  if (!a.stats.empty()) {
    nlohmann::json j = base_stats(surface, a.surface, a.check);
    j["polynomial"] = "Q";
    j.update(polysurf_cli::stats_json(t.Q));
    j["det_I_power_removed"] = t.detI_power;
    j["seconds"] = seconds;
    j["seconds_P"] = r.seconds;
    j["P"] = polysurf_cli::stats_json(r.P);
    polysurf_cli::write_json(a.stats, j);
  }
  ticker.step("");
  summary("Q", t.Q, seconds, a.output);
}

}  // namespace

CLI::App* register_polysurf_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "polysurf",
      "Exact ridges of polynomial parametric surfaces (thesis ch. 6-7): the ridge polynomial P (curve), the "
      "turning-point polynomial Q (turning), the exact umbilics (umbilics), the certified plot of P = 0 (plot), the "
      "study points (study) and the certified topology graph of the ridge curve (topology)");
  cmd->require_subcommand(1);

  auto curve = std::make_shared<CurveArgs>();
  CLI::App* c = cmd->add_subcommand(
      "curve", "The ridge polynomial P (Thm. 14): P = 0 is the blue and red ridges and the umbilics, exactly");
  add_common_options(c, *curve, "P");
  c->callback([curve] { run_curve(*curve); });

  auto turning = std::make_shared<CurveArgs>();
  CLI::App* t = cmd->add_subcommand(
      "turning", "The turning-point polynomial Q (Thm. 15): turning points are the solutions of P = Q = 0");
  add_common_options(t, *turning, "Q");
  t->callback([turning] { run_turning(*turning); });
  return cmd;
}
