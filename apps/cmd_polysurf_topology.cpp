// jetridge polysurf topology SURFACE --json GRAPH.json [--svg GRAPH.svg] [--obj LIFTED.obj]
// [--time-limit SECONDS] [--threads T]: the certified topology graph G of the ridge curve P = 0
// in the surface's domain (thesis §7.7, Fig. 7.4; polysurf_topology.hpp), from the study
// points of polysurf_study.hpp.
#include "commands.hpp"
#include "memory.hpp"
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
  std::string memory;      // empty: the default share of the available memory
  int threads = 1;
};

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void run_topology(const TopologyArgs& a) {
  if (a.threads < 0) throw std::invalid_argument("--threads must be 0 (all cores) or more");
  const Clock::time_point start = Clock::now();
  const std::optional<Clock::time_point> deadline = polysurf_cli::parse_time_limit(a.time_limit, start);
  ps::SurfaceTopologyOptions o;
  o.threads = a.threads;
  o.deadline = deadline;
  o.memory_bytes = cli_memory::parse_limit(a.memory);
  polysurf_cli::StepTicker ticker;
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  o.progress = [&](std::string_view name) { ticker.step(name); };
  // The library tries the fibres v = const, then u = const; only §7.3.1's properties of the
  // surface are refused (the messages get the file's name).
  ps::SurfaceTopology t;
  try {
    t = ps::surface_topology(surface, o);
  } catch (const ps::SurfaceError& e) {
    throw ps::SurfaceError(a.surface + ": " + e.what());
  } catch (const ps::UmbilicError& e) {
    throw ps::UmbilicError(a.surface + ": " + e.what());
  } catch (const ps::StudyError& e) {
    throw ps::StudyError(a.surface + ": " + e.what());
  } catch (const ps::TopologyError& e) {
    throw ps::TopologyError(a.surface + ": " + e.what());
  }
  const ps::TopologyDocument doc = ps::topology_document(t, a.surface);
  if (!t.complete) {
    // Stopped by a limit: GRAPH.json has what was certified ("complete": false, "stopped",
    // "missing"), the command exits 1 with the reason.
    jetridge::write_file_atomic(a.json, ps::topology_json(surface, doc));
    ticker.step("");
    const std::string message = t.stopped_reason == "time limit"
                                    ? "time limit of " + a.time_limit + " s reached " + t.stopped_when
                                : t.stopped_reason == "memory limit" ? t.stopped_message
                                                                     : t.stopped_reason + " " + t.stopped_when;
    throw std::runtime_error(a.surface + ": " + message + "; " + a.json + " has what was certified (\"complete\": false)");
  }
  const ps::RidgeGraph& g = t.graph;
  ticker.step("writing the outputs");
  // Every output is built before any is written; each is written atomically.
  const std::string json = ps::topology_json(surface, doc);
  const std::string svg = a.svg.empty() ? "" : ps::graph_svg(g, surface.domain),
                    obj = a.obj.empty() ? "" : ps::graph_obj(g, surface);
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
      "With --time-limit and --memory the limits are checked inside every stage; when one is reached the command stops "
      "with an error and GRAPH.json holds what was certified (the study points of the systems computed), with "
      "\"complete\": false, \"stopped\" and \"missing\".");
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
                "Stop cleanly after this many seconds, greater than 0 and at most 1e7 (checked inside every stage); "
                "default none")
      ->check(polysurf_cli::time_limit());
  c->add_option("--memory", a->memory,
                "Memory limit, e.g. 800M, 1G (at least 64M): a step whose estimate (degrees x coefficient bits) "
                "would not fit is refused, and the resident size is checked as it runs; default three quarters of "
                "the available memory")
      ->check(cli_checks::format("SIZE", [](const std::string& s) { cli_memory::parse_limit(s); }));
  c->add_option("--threads", a->threads, "Threads for the study points' modular subresultants (0: all cores)")
      ->check(polysurf_cli::threads())
      ->capture_default_str();
  c->callback([a] { run_topology(*a); });
}
