// jetridge polysurf topology SURFACE --json GRAPH.json [--svg GRAPH.svg] [--obj LIFTED.obj]
// [--time-limit SECONDS] [--threads T]: the certified topology graph G of the ridge curve P = 0
// in the surface's domain (thesis §7.7, Fig. 7.4; polysurf_topology.hpp), from the study
// points of polysurf_study.hpp.
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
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

nlohmann::json interval(const ps::Rational& lo, const ps::Rational& hi) {
  const auto [l, h] = ps::enclosing_doubles(lo, hi);
  return nlohmann::json::array({l, h});
}

nlohmann::json system_json(const ps::StudySystem& s) {
  return {{"computed", s.computed}, {"complex", s.complex_solutions}, {"real", s.real_solutions}, {"in_domain", s.in_domain}, {"on_sides", s.on_sides}, {"complex_before_localization", s.complex_before_localization}};
}

nlohmann::json graph_json(const ps::RidgeGraph& g) {
  nlohmann::json vs = nlohmann::json::array(), es = nlohmann::json::array();
  for (const ps::GraphVertex& x : g.vertices)
    vs.push_back({{"u", x.u.to_double()},
                  {"v", x.v.to_double()},
                  {"kind", ps::to_string(x.kind)},
                  {"box", {{"u", interval(x.box.u0, x.box.u1)},
                           {"v", interval(x.box.v0, x.box.v1)},
                           {"u_exact", {x.box.u0.str(), x.box.u1.str()}},
                           {"v_exact", {x.box.v0.str(), x.box.v1.str()}}}},
                  {"below", x.below},
                  {"above", x.above}});
  for (const ps::GraphEdge& e : g.edges) es.push_back({{"a", e.a}, {"b", e.b}, {"color", ps::to_string(e.color)}});
  const std::vector<int> n = ps::count_kinds(g);
  nlohmann::json counts;
  for (int k = 0; k < 6; ++k) counts[ps::to_string(static_cast<ps::VertexKind>(k))] = n[k];
  counts["edges"] = g.edges.size();
  counts["components"] = ps::connected_components(g);
  counts["fibres"] = g.fibres.size();
  return {{"vertices", std::move(vs)},
          {"edges", std::move(es)},
          {"counts", std::move(counts)},
          {"degree_violations", ps::degree_violations(g)}};
}

// G over the domain as in Fig. 7.4: u to the right, v upward.
std::string graph_svg(const ps::RidgeGraph& g, const ps::Domain& d) {
  const double size = 800, margin = 20;
  const double u0 = d.u0.to_double(), du = d.u1.to_double() - u0, v0 = d.v0.to_double(), dv = d.v1.to_double() - v0;
  const double s = size / std::max(du, dv);
  auto X = [&](const ps::Rational& u) { return margin + (u.to_double() - u0) * s; };
  auto Y = [&](const ps::Rational& v) { return margin + (dv - (v.to_double() - v0)) * s; };
  std::ostringstream o;
  o.precision(7);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << du * s + 2 * margin << "\" height=\"" << dv * s + 2 * margin
    << "\">\n<title>Certified topology of the ridge curve (jetridge polysurf topology)</title>\n"
    << "<rect x=\"" << margin << "\" y=\"" << margin << "\" width=\"" << du * s << "\" height=\"" << dv * s
    << "\" fill=\"white\" stroke=\"black\" stroke-width=\"1\"/>\n<g stroke-width=\"1.5\" stroke-linecap=\"round\">\n";
  for (const ps::GraphEdge& e : g.edges) {
    const ps::GraphVertex &a = g.vertices[e.a], &b = g.vertices[e.b];
    const char* c = e.color == ps::EdgeColor::blue ? "#1f4fd8" : e.color == ps::EdgeColor::red ? "#d8261f" : "#888888";
    o << "<line x1=\"" << X(a.u) << "\" y1=\"" << Y(a.v) << "\" x2=\"" << X(b.u) << "\" y2=\"" << Y(b.v) << "\" stroke=\"" << c
      << "\"/>\n";
  }
  o << "</g>\n<g stroke=\"black\" stroke-width=\"0.8\">\n";
  for (const ps::GraphVertex& x : g.vertices) {
    const char* fill = nullptr;
    double r = 5;
    switch (x.kind) {
      case ps::VertexKind::umbilic3: fill = "#22b14c"; break;
      case ps::VertexKind::umbilic1: fill = "#ffd700"; break;
      case ps::VertexKind::purple: fill = "#ff69b4"; r = 4; break;
      case ps::VertexKind::critical: fill = "black"; r = 3; break;
      default: break;
    }
    if (fill)
      o << "<circle cx=\"" << X(x.u) << "\" cy=\"" << Y(x.v) << "\" r=\"" << r << "\" fill=\"" << fill << "\"><title>"
        << ps::to_string(x.kind) << "</title></circle>\n";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

// The graph lifted onto the surface: each vertex at Phi(u, v) of its midpoint, edges as lines.
std::string lifted_obj(const ps::RidgeGraph& g, const ps::Surface& surface) {
  std::ostringstream o;
  o.precision(17);
  o << "# jetridge polysurf topology: the graph G lifted onto the surface (vertices Phi(u, v), edges l)\n";
  for (const ps::GraphVertex& x : g.vertices)
    o << "v " << surface.x.evaluate(x.u, x.v).to_double() << " " << surface.y.evaluate(x.u, x.v).to_double() << " "
      << surface.z.evaluate(x.u, x.v).to_double() << "\n";
  for (const ps::GraphEdge& e : g.edges) o << "l " << e.a + 1 << " " << e.b + 1 << "\n";
  return o.str();
}

void run_topology(const TopologyArgs& a) {
  if (a.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  const Clock::time_point start = Clock::now();
  const std::optional<Clock::time_point> deadline = polysurf_cli::parse_time_limit(a.time_limit, start);
  polysurf_cli::StepTicker ticker;
  ticker.step("reading " + a.surface);
  const ps::Surface surface = polysurf_cli::read_surface(a.surface);
  const ps::Domain& d = surface.domain;
  nlohmann::json out = {{"surface", a.surface},
                        {"kind", polysurf_cli::kind_name(surface.kind)},
                        {"domain", {d.u0.str(), d.u1.str(), d.v0.str(), d.v1.str()}}};
  nlohmann::json seconds;
  auto stop = [&](const std::string& before, const ps::RidgeGraph* partial) {
    out["complete"] = false;
    out["stopped_before"] = before;
    if (partial) out.update(graph_json(*partial));
    seconds["total"] = since(start);
    out["seconds"] = seconds;
    polysurf_cli::write_json(a.json, out);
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
    seconds["ridge_curve"] = since(t);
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
  out["systems"] = {{"S_u", system_json(st.S_u)}, {"S_p", system_json(st.S_p)}, {"S_c", system_json(st.S_c)},
                    {"S_b", system_json(st.S_b)}};
  for (const auto& [name, s] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
    seconds[name] = s->seconds;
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
  seconds["regularize"] = g.seconds.regularize;
  seconds["study_fibres"] = g.seconds.study_fibres;
  seconds["intermediate_fibres"] = g.seconds.intermediate_fibres;
  seconds["connect"] = g.seconds.connect;
  seconds["total"] = since(start);
  out["complete"] = true;
  out.update(graph_json(g));
  out["box_refinements"] = g.box_refinements;
  out["seconds"] = seconds;
  ticker.step("writing the outputs");
  // Every output is built before any is written; each is written atomically.
  const std::string svg = a.svg.empty() ? "" : graph_svg(g, d), obj = a.obj.empty() ? "" : lifted_obj(g, surface);
  polysurf_cli::write_json(a.json, out);
  if (!a.svg.empty()) jetridge::write_file_atomic(a.svg, svg);
  if (!a.obj.empty()) jetridge::write_file_atomic(a.obj, obj);
  ticker.step("");
  const std::vector<int> n = ps::count_kinds(g);
  std::printf("G: %zu vertices (%d umbilic-3, %d umbilic-1, %d purple, %d critical, %d border), %zu edges, %d components, %.2f s\n",
              g.vertices.size(), n[int(ps::VertexKind::umbilic3)], n[int(ps::VertexKind::umbilic1)],
              n[int(ps::VertexKind::purple)], n[int(ps::VertexKind::critical)], n[int(ps::VertexKind::border)],
              g.edges.size(), ps::connected_components(g), since(start));
  for (const std::string& v : ps::degree_violations(g)) std::fprintf(stderr, "jetridge polysurf topology: warning: %s\n", v.c_str());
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
  c->add_option("SURFACE", a->surface, "Surface file (examples/*.surf)")->required();
  c->add_option("--json", a->json, "Output JSON (the graph, the systems' counts, seconds)")->required();
  c->add_option("--svg", a->svg, "Output SVG: G over the domain (blue/red edges; 3-ridge umbilics green, 1-ridge "
                                 "yellow, purple points pink, critical points black)");
  c->add_option("--obj", a->obj, "Output OBJ: G lifted onto the surface (v lines, l lines)");
  c->add_option("--time-limit", a->time_limit,
                "Stop cleanly after this many seconds, greater than 0 and at most 1e7 (checked between stages); "
                "default none");
  c->add_option("--threads", a->threads, "Threads for the study points' modular subresultants")->capture_default_str();
  c->callback([a] { run_topology(*a); });
}
