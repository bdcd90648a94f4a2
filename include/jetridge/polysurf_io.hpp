// jetridge/polysurf_io.hpp — the exact layers' outputs, written by the library so that the
// command line and the Python package give the same files: the exact umbilics' JSON; the
// certified topology's JSON document (systems' counts, graph vertices with their certified
// boxes, edges, counts by kind), its graph over the domain as SVG (Fig. 7.4) and lifted onto
// the surface as OBJ. (The umbilics' writer is in src/polysurf/, the topology's in src/topology/.)
#pragma once

#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <string>
#include <utility>
#include <vector>

namespace jetridge::polysurf {

// JSON (keys sorted, indented by 2, a final newline): surface (its file as given), kind, domain,
// width, complex, real, in_domain, umbilics [{u_box, v_box (outward-rounded doubles), u, v (box
// centres), ridges (1, 3 or null when not certified), u_box_exact, v_box_exact}], method,
// resultant_degree, eliminant_degree, seconds.
std::string umbilics_json(const UmbilicSet& set, const Surface& surface, const std::string& source,
                          const Rational& width);

// What a topology run produced.
struct TopologyDocument {
  std::string surface;                 // the surface's file as given
  const StudyPoints* study = nullptr;  // the systems' counts, when computed
  const RidgeGraph* graph = nullptr;   // the graph, complete or partial (time limit), when there is one
  bool complete = false;
  std::string stopped_before;          // the stage a limit stopped, when not complete
  std::string stopped_reason;          // "time limit", "memory limit" or "out of memory"
  std::string fibres_note;             // why the fibres are u = const, when they are
  std::vector<std::pair<std::string, double>> seconds;  // wall time by stage, "total" included
};

// The document of a surface_topology run (complete or stopped), pointing into `t`.
TopologyDocument topology_document(const SurfaceTopology& t, const std::string& surface);

// JSON (keys sorted, indented by 2, a final newline): surface, kind, domain (exact), systems
// {S_u, S_p, S_c, S_b: computed, complex, real, in_domain, on_sides, complex_before_localization},
// complete, stopped_before, stopped {reason, stage} and missing (the systems not computed, "graph" or
// "edges") when not complete, the points of each computed system when not complete, vertices [{u, v, kind, box {u, v (outward-rounded doubles), u_exact,
// v_exact}, below, above}], edges [{a, b, color}], counts {by kind, edges, components, fibres},
// degree_violations, box_refinements (complete runs), seconds.
std::string topology_json(const Surface& surface, const TopologyDocument& doc);
// G over the domain, u to the right and v upward, 800 pixels on the longer side: edges in their
// colours, umbilics (3-ridge green, 1-ridge gold), purple and critical points as discs.
std::string graph_svg(const RidgeGraph& g, const Domain& domain);
// G lifted onto the surface: each vertex at Phi of its box's midpoint ("v x y z"), edges "l a b".
std::string graph_obj(const RidgeGraph& g, const Surface& surface);

}  // namespace jetridge::polysurf
