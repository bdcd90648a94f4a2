// The certified topology's JSON, SVG and OBJ (polysurf_io.hpp).
#include <jetridge/polysurf_io.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace jetridge::polysurf {

namespace {

using json = nlohmann::json;

json interval(const Rational& lo, const Rational& hi) {
  const auto [l, h] = enclosing_doubles(lo, hi);
  return json::array({l, h});
}

const char* kind_name(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::height: return "height";
    case SurfaceKind::parametric: return "parametric";
    case SurfaceKind::bezier: return "bezier";
  }
  return "?";
}

// with_points: the certified boxes too (a run stopped by a limit keeps them).
json system_json(const StudySystem& s, bool with_points) {
  json out = {{"computed", s.computed},
              {"complex", s.complex_solutions},
              {"real", s.real_solutions},
              {"in_domain", s.in_domain},
              {"on_sides", s.on_sides},
              {"complex_before_localization", s.complex_before_localization}};
  if (with_points && s.computed) {
    json pts = json::array();
    for (const StudyPoint& p : s.points)
      pts.push_back({{"box", {{"u", interval(p.box.u0, p.box.u1)},
                              {"v", interval(p.box.v0, p.box.v1)},
                              {"u_exact", {p.box.u0.str(), p.box.u1.str()}},
                              {"v_exact", {p.box.v0.str(), p.box.v1.str()}}}},
                     {"kind", p.kind}});
    out["points"] = std::move(pts);
  }
  return out;
}

void add_graph(json& out, const RidgeGraph& g) {
  json vs = json::array(), es = json::array();
  for (const GraphVertex& x : g.vertices)
    vs.push_back({{"u", x.u.to_double()},
                  {"v", x.v.to_double()},
                  {"kind", to_string(x.kind)},
                  {"box", {{"u", interval(x.box.u0, x.box.u1)},
                           {"v", interval(x.box.v0, x.box.v1)},
                           {"u_exact", {x.box.u0.str(), x.box.u1.str()}},
                           {"v_exact", {x.box.v0.str(), x.box.v1.str()}}}},
                  {"below", x.below},
                  {"above", x.above}});
  for (const GraphEdge& e : g.edges) es.push_back({{"a", e.a}, {"b", e.b}, {"color", to_string(e.color)}});
  const std::vector<int> n = count_kinds(g);
  json counts;
  for (int k = 0; k < 6; ++k) counts[to_string(static_cast<VertexKind>(k))] = n[k];
  counts["edges"] = g.edges.size();
  counts["components"] = connected_components(g);
  counts["fibres"] = g.fibres.size();
  out["fibres"] = g.fibres_along_u ? "u = const" : "v = const";
  out["vertices"] = std::move(vs);
  out["edges"] = std::move(es);
  out["counts"] = std::move(counts);
  out["degree_violations"] = degree_violations(g);
}

}  // namespace

TopologyDocument topology_document(const SurfaceTopology& t, const std::string& surface) {
  TopologyDocument doc;
  doc.surface = surface;
  doc.study = t.has_study ? &t.study : nullptr;
  doc.graph = t.has_graph ? &t.graph : nullptr;
  doc.complete = t.complete;
  doc.stopped_before = t.stopped_stage;
  doc.stopped_reason = t.stopped_reason;
  doc.fibres_note = t.fibres_choice.empty() ? "" : "u = const (with the fibres v = const: " + t.fibres_choice + ")";
  doc.seconds = t.seconds;
  return doc;
}

std::string topology_json(const Surface& surface, const TopologyDocument& doc) {
  const Domain& d = surface.domain;
  json out = {{"surface", doc.surface},
              {"kind", kind_name(surface.kind)},
              {"domain", {d.u0.str(), d.u1.str(), d.v0.str(), d.v1.str()}}};
  json missing = json::array();
  const bool points = !doc.complete;
  if (doc.study) {
    const StudyPoints& st = *doc.study;
    out["systems"] = {{"S_u", system_json(st.S_u, points)}, {"S_p", system_json(st.S_p, points)},
                      {"S_c", system_json(st.S_c, points)}, {"S_b", system_json(st.S_b, points)}};
    for (const auto& [name, sys] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
      if (!sys->computed) missing.push_back(name);
  } else {
    missing = json::array({"S_u", "S_p", "S_c", "S_b"});
  }
  out["complete"] = doc.complete;
  if (!doc.fibres_note.empty()) out["fibres_choice"] = doc.fibres_note;
  if (!doc.complete) {
    out["stopped_before"] = doc.stopped_before;
    out["stopped"] = {{"reason", doc.stopped_reason.empty() ? "time limit" : doc.stopped_reason},
                      {"stage", doc.stopped_before}};
    missing.push_back(doc.graph ? "edges" : "graph");
    out["missing"] = std::move(missing);
  }
  if (doc.graph) {
    add_graph(out, *doc.graph);
    if (doc.complete) out["box_refinements"] = doc.graph->box_refinements;
  }
  json seconds = json::object();
  for (const auto& [stage, s] : doc.seconds) seconds[stage] = s;
  out["seconds"] = std::move(seconds);
  return out.dump(2) + "\n";
}

std::string graph_svg(const RidgeGraph& g, const Domain& d) {
  const double size = 800, margin = 20;
  const double u0 = d.u0.to_double(), du = d.u1.to_double() - u0, v0 = d.v0.to_double(), dv = d.v1.to_double() - v0;
  const double s = size / std::max(du, dv);
  auto X = [&](const Rational& u) { return margin + (u.to_double() - u0) * s; };
  auto Y = [&](const Rational& v) { return margin + (dv - (v.to_double() - v0)) * s; };
  std::ostringstream o;
  o.precision(7);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << du * s + 2 * margin << "\" height=\"" << dv * s + 2 * margin
    << "\">\n<title>Certified topology of the ridge curve (jetridge polysurf topology)</title>\n"
    << "<rect x=\"" << margin << "\" y=\"" << margin << "\" width=\"" << du * s << "\" height=\"" << dv * s
    << "\" fill=\"white\" stroke=\"black\" stroke-width=\"1\"/>\n<g stroke-width=\"1.5\" stroke-linecap=\"round\">\n";
  for (const GraphEdge& e : g.edges) {
    const GraphVertex &a = g.vertices[e.a], &b = g.vertices[e.b];
    const char* c = e.color == EdgeColor::blue ? "#1f4fd8" : e.color == EdgeColor::red ? "#d8261f" : "#888888";
    o << "<line x1=\"" << X(a.u) << "\" y1=\"" << Y(a.v) << "\" x2=\"" << X(b.u) << "\" y2=\"" << Y(b.v) << "\" stroke=\"" << c
      << "\"/>\n";
  }
  o << "</g>\n<g stroke=\"black\" stroke-width=\"0.8\">\n";
  for (const GraphVertex& x : g.vertices) {
    const char* fill = nullptr;
    double r = 5;
    switch (x.kind) {
      case VertexKind::umbilic3: fill = "#22b14c"; break;
      case VertexKind::umbilic1: fill = "#ffd700"; break;
      case VertexKind::purple: fill = "#ff69b4"; r = 4; break;
      case VertexKind::critical: fill = "black"; r = 3; break;
      default: break;
    }
    if (fill)
      o << "<circle cx=\"" << X(x.u) << "\" cy=\"" << Y(x.v) << "\" r=\"" << r << "\" fill=\"" << fill << "\"><title>"
        << to_string(x.kind) << "</title></circle>\n";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

std::string graph_obj(const RidgeGraph& g, const Surface& surface) {
  std::ostringstream o;
  o.precision(17);
  o << "# jetridge polysurf topology: the graph G lifted onto the surface (vertices Phi(u, v), edges l)\n";
  for (const GraphVertex& x : g.vertices)
    o << "v " << surface.x.evaluate(x.u, x.v).to_double() << " " << surface.y.evaluate(x.u, x.v).to_double() << " "
      << surface.z.evaluate(x.u, x.v).to_double() << "\n";
  for (const GraphEdge& e : g.edges) o << "l " << e.a + 1 << " " << e.b + 1 << "\n";
  return o.str();
}

}  // namespace jetridge::polysurf
