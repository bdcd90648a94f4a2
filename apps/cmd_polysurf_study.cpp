// jetridge polysurf study SURFACE --json STUDY.json [--width W] [--no-critical] [--threads N]:
// the study points of the ridge curve (thesis §7.3.2, §7.7.3, Table 7.1): umbilics S_u, purple
// points S_p, critical points S_c, border points S_b, each system localized by the earlier
// ones, counted exactly, the in-domain real solutions in certified boxes (polysurf_study.hpp).
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

namespace {

namespace ps = jetridge::polysurf;

struct StudyArgs {
  std::string surface, json, width = "1e-6";
  bool no_critical = false;
  int threads = 1;
};

nlohmann::json system_json(const ps::StudySystem& s, const char* kind_key) {
  nlohmann::json pts = nlohmann::json::array();
  const ps::Rational two(2);
  for (const ps::StudyPoint& p : s.points) {
    const auto [ul, uh] = ps::enclosing_doubles(p.box.u0, p.box.u1);
    const auto [vl, vh] = ps::enclosing_doubles(p.box.v0, p.box.v1);
    nlohmann::json j = {{"u", ((p.box.u0 + p.box.u1) / two).to_double()},
                        {"v", ((p.box.v0 + p.box.v1) / two).to_double()},
                        {"u_box", {ul, uh}},
                        {"v_box", {vl, vh}},
                        {"u_box_exact", {p.box.u0.str(), p.box.u1.str()}},
                        {"v_box_exact", {p.box.v0.str(), p.box.v1.str()}}};
    if (kind_key) j[kind_key] = p.kind;
    pts.push_back(std::move(j));
  }
  return {{"complex", s.complex_solutions}, {"real", s.real_solutions}, {"in_domain", s.in_domain}, {"on_sides", s.on_sides}, {"complex_before_localization", s.complex_before_localization},
          {"points", std::move(pts)},       {"method", s.method},         {"seconds", s.seconds}};
}

void run_study(const StudyArgs& a) {
  const std::optional<ps::Rational> width = ps::Rational::parse(a.width);
  if (!width || width->sign() <= 0) throw std::invalid_argument("--width must be a positive number, not '" + a.width + "'");
  if (a.threads < 0) throw std::invalid_argument("--threads must be 0 (all cores) or more");
  polysurf_cli::StepTicker ticker;
  ps::StudyOptions options;
  options.width = *width;
  options.critical = !a.no_critical;
  options.threads = a.threads;
  options.progress = ticker.callback();
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  ps::StudyPoints st;
  try {
    st = ps::study_points(surface, options);
  } catch (const ps::SurfaceError& e) {
    throw ps::SurfaceError(a.surface + ": " + e.what());
  } catch (const ps::UmbilicError& e) {
    throw ps::UmbilicError(a.surface + ": " + e.what());
  } catch (const ps::StudyError& e) {
    throw ps::StudyError(a.surface + ": " + e.what());
  }
  ticker.step("writing " + a.json);
  nlohmann::json systems = {{"S_u", system_json(st.S_u, "ridges")},
                            {"S_p", system_json(st.S_p, "delta_P2_sign")},
                            {"S_b", system_json(st.S_b, "side")}};
  nlohmann::json seconds = {{"ridge_curve", st.ridge_seconds},
                            {"S_u", st.S_u.seconds},
                            {"S_p", st.S_p.seconds},
                            {"S_b", st.S_b.seconds}};
  if (st.S_c.computed) {
    systems["S_c"] = system_json(st.S_c, nullptr);
    seconds["S_c"] = st.S_c.seconds;
  }
  const ps::Domain& d = surface.domain;
  nlohmann::json out = {{"surface", a.surface},
                        {"kind", polysurf_cli::kind_name(surface.kind)},
                        {"domain", {d.u0.str(), d.u1.str(), d.v0.str(), d.v1.str()}},
                        {"width", width->str()},
                        {"systems", std::move(systems)},
                        {"seconds", std::move(seconds)}};
  polysurf_cli::write_json(a.json, out);
  ticker.step("");
  for (auto [name, s] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
    if (s->computed)
      std::printf("%s: %ld complex, %ld real, %ld in the domain%s, %.2f s\n", name, s->complex_solutions,
                  s->real_solutions, s->in_domain,
                  s->on_sides ? (" (+" + std::to_string(s->on_sides) + " on its sides u = u0, u1: border points)").c_str() : "",
                  s->seconds);
  std::printf("-> %s\n", a.json.c_str());
}

}  // namespace

void register_polysurf_study_command(CLI::App* polysurf) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* c = polysurf->add_subcommand(
      "study",
      "Study points of the ridge curve (thesis §7.3.2, §7.7.3, Table 7.1): umbilics S_u, purple points S_p "
      "(a = b = a' = b' = 0 minus the umbilics), critical points S_c (P = P_u = 0 minus both), border points S_b "
      "(P on u = u0 and u = u1); distinct complex, real and in-domain solutions, certified boxes");
  c->footer("Each box contains exactly one solution of its system (exact elimination: modular subresultants with "
            "certified bounds, gcds, Descartes isolation; Arb balls for u). The study fibres are the lines v = const.");
  c->add_option("SURFACE", a->surface, "Surface file (examples/*.surf)")->check(polysurf_cli::surface_file())->required();
  c->add_option("--json", a->json, "Output JSON: systems {S_u, S_p, S_c, S_b} {complex, real, in_domain, points}, seconds")
      ->check(cli_checks::output({".json"}))
      ->required();
  c->add_option("--width", a->width, "Largest box width in u and in v (exact decimal or fraction, > 0)")
      ->check(polysurf_cli::box_width())
      ->capture_default_str();
  c->add_flag("--no-critical", a->no_critical, "Skip S_c (the largest system)");
  c->add_option("--threads", a->threads, "Threads for the modular subresultants (0: all cores)")
      ->check(polysurf_cli::threads())
      ->capture_default_str();
  c->callback([a] { run_study(*a); });
}
