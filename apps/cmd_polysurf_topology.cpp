// jetridge polysurf topology SURFACE --json GRAPH.json [--svg GRAPH.svg] [--obj LIFTED.obj]
// [--time-limit SECONDS] [--threads T]: the certified topology graph G of the ridge curve P = 0
// in the surface's domain (thesis §7.7, Fig. 7.4; polysurf_topology.hpp), from the study
// points of polysurf_study.hpp.
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_io.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/warnings.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

namespace {

namespace ps = jetridge::polysurf;
using Clock = std::chrono::steady_clock;

struct TopologyArgs {
  std::string surface, json, svg, obj;
  std::string time_limit;  // empty: none
  int threads = 1;
};

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void run_topology(const TopologyArgs& a) {
  if (a.threads < 0) throw std::invalid_argument("--threads must be 0 (all cores) or more");
  const Clock::time_point start = Clock::now();
  const std::optional<Clock::time_point> deadline = polysurf_cli::parse_time_limit(a.time_limit, start);
  polysurf_cli::StepTicker ticker;
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  const ps::Domain& d = surface.domain;
  ps::TopologyDocument doc;
  doc.surface = a.surface;
  // Stopped by the time limit: GRAPH.json has what was certified ("complete": false).
  auto stop = [&](const std::string& before, const ps::RidgeGraph* partial) {
    doc.complete = false;
    doc.stopped_before = before;
    doc.graph = partial;
    doc.seconds.emplace_back("total", since(start));
    jetridge::write_file_atomic(a.json, ps::topology_json(surface, doc));
    ticker.step("");
    throw std::runtime_error("time limit of " + a.time_limit + " s reached before " + before + "; " +
                             a.json + " has what was certified (\"complete\": false)");
  };

  ps::RidgeCurve r;
  ps::StudyPoints st;
  try {
    ps::ComputeOptions co;
    co.progress = ticker.callback();
    Clock::time_point t = Clock::now();
    r = ps::ridge_curve(surface, co);
    doc.seconds.emplace_back("ridge_curve", since(t));
    if (deadline && Clock::now() > *deadline) stop("the study points", nullptr);
    ps::StudyOptions so;
    so.threads = a.threads;
    so.progress = ticker.callback();
    if (deadline) so.deadline = *deadline;  // checked between the systems' stages
    st = ps::study_points(surface, so);
  } catch (const ps::SurfaceError& e) {
    throw ps::SurfaceError(a.surface + ": " + e.what());
  } catch (const ps::UmbilicError& e) {
    throw ps::UmbilicError(a.surface + ": " + e.what());
  } catch (const ps::StudyError& e) {
    throw ps::StudyError(a.surface + ": study points: " + e.what());
  }
  doc.study = &st;
  for (const auto& [name, s] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
    doc.seconds.emplace_back(name, s->seconds);
  // Stopped inside the study points: the systems done so far are in GRAPH.json ("computed").
  if (!st.stopped.empty()) stop("the end of the study points (" + st.stopped + ")", nullptr);
  if (deadline && Clock::now() > *deadline) stop("the topology", nullptr);

  ps::TopologyOptions to;
  to.progress = ticker.callback();
  to.deadline = deadline;
  ps::RidgeGraph g;
  try {
    g = ps::ridge_topology(r, d, st, to);
  } catch (const ps::TopologyTimeout& e) {
    stop(e.stage, &e.partial);
  } catch (const ps::TopologyError& e) {
    throw ps::TopologyError(a.surface + ": topology: " + e.what());
  }
  doc.seconds.insert(doc.seconds.end(), {{"regularize", g.seconds.regularize},
                                         {"study_fibres", g.seconds.study_fibres},
                                         {"intermediate_fibres", g.seconds.intermediate_fibres},
                                         {"connect", g.seconds.connect},
                                         {"total", since(start)}});
  doc.complete = true;
  doc.graph = &g;
  ticker.step("writing the outputs");
  // Every output is built before any is written; each is written atomically.
  const std::string json = ps::topology_json(surface, doc);
  const std::string svg = a.svg.empty() ? "" : ps::graph_svg(g, d), obj = a.obj.empty() ? "" : ps::graph_obj(g, surface);
  jetridge::write_file_atomic(a.json, json);
  if (!a.svg.empty()) jetridge::write_file_atomic(a.svg, svg);
  if (!a.obj.empty()) jetridge::write_file_atomic(a.obj, obj);
  ticker.step("");
  const std::vector<int> n = ps::count_kinds(g);
  std::printf("G: %zu vertices (%d umbilic-3, %d umbilic-1, %d purple, %d critical, %d border), %zu edges, %d components, %.2f s\n",
              g.vertices.size(), n[int(ps::VertexKind::umbilic3)], n[int(ps::VertexKind::umbilic1)],
              n[int(ps::VertexKind::purple)], n[int(ps::VertexKind::critical)], n[int(ps::VertexKind::border)],
              g.edges.size(), ps::connected_components(g), since(start));
  for (const std::string& v : ps::degree_violations(g)) print_warning("polysurf topology", jetridge::warning("graph-degree", v));
  std::printf("-> %s\n", a.json.c_str());
}

}  // namespace

void register_polysurf_topology_command(CLI::App* polysurf) {
  auto a = std::make_shared<TopologyArgs>();
  CLI::App* c = polysurf->add_subcommand(
      "topology",
      "Certified topology of the ridge curve P = 0 in the domain (thesis §7.7, Fig. 7.4): the graph G whose vertices are "
      "the umbilics, purple, critical and border points and the regular points of the study and intermediate fibres "
      "(v = const), its edges blue or red by Sign_ridge; G is isotopic to the curve in D");
  c->footer(
      "Steps: the ridge curve, the study points (polysurf study), regular study boxes (the curve crosses each box's top "
      "and bottom sides exactly once per half-branch), the regular points of each study fibre, rational intermediate "
      "fibres, connections in order. Every count is exact. GRAPH.json: vertices {u, v, kind (umbilic-1, umbilic-3, "
      "purple, critical, border, regular), box {u, v: outward doubles; u_exact, v_exact}, below, above}, edges {a, b, "
      "color}, systems {S_u, S_p, S_c, S_b} {complex, real, in_domain}, counts, degree_violations, seconds per stage. "
      "With --time-limit the clock is checked between stages; when it runs out the command stops with an error and "
      "GRAPH.json holds what was certified, with \"complete\": false.");
  c->add_option("SURFACE", a->surface, "Surface file (examples/*.surf)")->check(polysurf_cli::surface_file())->required();
  c->add_option("--json", a->json, "Output JSON (the graph, the systems' counts, seconds)")
      ->check(cli_checks::output({".json"}))
      ->required();
  c->add_option("--svg", a->svg, "Output SVG: G over the domain (blue/red edges; 3-ridge umbilics green, 1-ridge "
                                 "yellow, purple points pink, critical points black)")
      ->check(cli_checks::output({".svg"}));
  c->add_option("--obj", a->obj, "Output OBJ: G lifted onto the surface (v lines, l lines)")
      ->check(cli_checks::output({".obj"}));
  c->add_option("--time-limit", a->time_limit,
                "Stop cleanly after this many seconds, greater than 0 and at most 1e7 (checked between stages); "
                "default none")
      ->check(polysurf_cli::time_limit());
  c->add_option("--threads", a->threads, "Threads for the study points' modular subresultants (0: all cores)")
      ->check(polysurf_cli::threads())
      ->capture_default_str();
  c->callback([a] { run_topology(*a); });
}
