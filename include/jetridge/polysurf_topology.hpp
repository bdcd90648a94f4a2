// jetridge/polysurf_topology.hpp — the certified topology graph G of a real plane curve
// f(u, v) = 0 in a box D, steps 2-5 of Pouget's thesis §7.7 (§7.7.4-7.7.7, Fig. 7.2, 7.4),
// and its use on the ridge curve P = 0 with the study points of polysurf_study.hpp.
//
// Fibres are the lines v = const. Input: f square-free, the domain D = [u0,u1] x [v0,v1], and
// every point of D where the fibres are not transverse to the curve (critical points
// f = f_u = 0, singular points) or where the curve meets the sides u = u0, u = u1, each in a
// box with the number of half-branches it carries ("study boxes"). Then:
//   regularize_box      a box of each point (around it when the point can be refined, else
//                       shrunk) that the curve meets exactly as many times as it has branches,
//                       on the top and bottom sides only (exact roots); points whose fibres do
//                       not separate share one strip, their boxes side by side;
//   study_fibre         the regular points of the strip of each study box: simple roots of the
//                       box's bottom and top rational fibres outside the box, matched in order
//                       (no critical point in the strip but the box's, so every other arc
//                       crosses the strip from bottom to top);
//   intermediate_fibre  the roots of f(u, delta) for a rational delta between two strips,
//                       and on the sides v = v0, v = v1 of D;
//   connect_fibres      between consecutive fibres the arcs cannot cross, so the k-th
//                       half-branch leaving one fibre upward is the k-th arriving at the next.
// Every count is exact (FLINT, Descartes), every box certified (exact rationals; Arb balls
// only to exclude parts of a box when shrinking it). Edge colours come from a caller's
// certified sign on the edge's end on a rational fibre (Sign_ridge for ridges).
//
// Typical use:
//   Surface s = read_surface_file("examples/bezier44_height.surf");
//   RidgeCurve r = ridge_curve(s);
//   StudyPoints st = study_points(s);
//   RidgeGraph g = ridge_topology(r, s.domain, st);   // 8 umbilics, 17 purple, 19 critical
//   degree_violations(g).empty();                    // the degree rules of the vertex kinds
#pragma once

#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_study.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jetridge::polysurf {

// Input the algorithm does not handle (a non-generic curve, two study points that neither
// separate in v nor fit side by side in one strip, a study box that does not regularize): the
// message says which.
struct TopologyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class VertexKind { umbilic1, umbilic3, purple, critical, border, regular };
const char* to_string(VertexKind k);  // "umbilic-1", "umbilic-3", "purple", "critical", "border", "regular"
int expected_degree(VertexKind k);    // 2, 6, 4, 2, 1, 2

enum class EdgeColor { none, blue, red };  // none: no colouring asked, or undecided
const char* to_string(EdgeColor c);        // "none", "blue", "red"

struct GraphVertex {
  Box box;                // closed, certified to contain the curve point the vertex stands for
  Rational u, v;          // the box's midpoint: the vertex's position in drawings
  VertexKind kind = VertexKind::regular;
  int fibre = -1;         // index in RidgeGraph::fibres
  int below = 0, above = 0;  // half-branches leaving downward / upward (inside D)
};

struct GraphEdge {
  int a = -1, b = -1;  // a on the lower fibre
  EdgeColor color = EdgeColor::none;
};

struct GraphFibre {
  Rational v0, v1;              // a rational fibre has v0 == v1; a study fibre is its box's strip
  bool study = false;
  std::vector<int> vertices;    // by increasing u
};

struct TopologySeconds {
  double regularize = 0, study_fibres = 0, intermediate_fibres = 0, connect = 0;
};

struct RidgeGraph {
  std::vector<GraphVertex> vertices;
  std::vector<GraphEdge> edges;
  std::vector<GraphFibre> fibres;  // by increasing v
  TopologySeconds seconds;
  long box_refinements = 0;        // rounds of regularize_box over all boxes
  bool fibres_along_u = false;     // fibres u = const (exchange_parameters), else v = const
};

// One study box: a point of the curve where the fibre is not transverse (umbilic1/3, purple,
// critical: all solutions of f = f_u = 0), or where the curve meets the side u = u0 or u = u1
// (border; box.u0 == D.u0 or box.u1 == D.u1 says which side). The box holds exactly that one
// such point; it is shrunk as needed. `refine`, when given, returns a box of the same point at
// most `width` wide in u and v (StudyPoint::refine): regularization then chooses flat boxes
// around the point itself instead of excluding parts of the box (which stalls near a
// nearly horizontal branch). Without it (curves given by hand) boxes are shrunk by exclusion.
struct StudyBox {
  Box box;
  VertexKind kind = VertexKind::critical;
  std::function<Box(const Rational& width)> refine = nullptr;
};

// Colour of the curve in a box on a rational fibre holding exactly one curve point;
// EdgeColor::none when undecided (the box is then shrunk and asked again).
using EdgeColoring = std::function<EdgeColor(const Box&)>;

struct TopologyOptions {
  int max_rounds = 48;  // regularize_box: rounds of shrinking per box before giving up
  std::function<void(std::string_view step)> progress;
  // Checked inside every step (the exact roots of each fibre, each box's refinement).
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double memory_bytes = 0;  // resident-size limit checked as the steps run (0: none)
};

// Thrown when the deadline passes or the memory limit is reached: `stage` is the step it
// stopped in, `partial` what was certified until then (vertices of the fibres done, no edges),
// `memory` which limit.
struct TopologyTimeout : std::runtime_error {
  TopologyTimeout(std::string stage_name, RidgeGraph partial_graph, std::string message = {}, bool memory_limit = false);
  std::string stage;
  RidgeGraph partial;
  bool memory = false;
};

// Steps 2-5 on any square-free integer curve f. Throws TopologyError, TopologyTimeout.
RidgeGraph curve_topology(const ZPoly& f, const Box& domain, std::vector<StudyBox> study,
                          const TopologyOptions& options = {}, const EdgeColoring& coloring = {});

// The study boxes of the ridge curve: S_u (3-ridge: umbilic3, 1-ridge: umbilic1), S_p
// (purple), S_c (critical), S_b (border). Throws TopologyError when a system was not computed,
// an umbilic is unclassified, or a purple or critical point fails the genericity conditions of
// §7.3.1 (delta(P2) > 0 at purple points, P_v != 0 at critical points).
std::vector<StudyBox> ridge_study_boxes(const StudyPoints& st, const Domain& domain);
// G of the ridge curve P = 0 in the surface's domain, edges coloured by Sign_ridge.
RidgeGraph ridge_topology(const RidgeCurve& r, const Domain& domain, const StudyPoints& st,
                          const TopologyOptions& options = {});

Box to_box(const Domain& d);

// The other choice of fibres. The surface with its parameters exchanged, Phi'(u, v) =
// Phi(v, u) on the transposed domain (a parametric surface): the same surface, whose fibres
// v = const are the original's u = const. Its normal is reversed, so its blue ridges are the
// original's red ones (docs/conventions.md).
Surface with_parameters_exchanged(const Surface& s);
// G (or the study points) of the exchanged surface back in the surface's own (u, v): every
// box and position transposed, edge colours exchanged. The graph's fibres are then the lines
// u = const (RidgeGraph::fibres_along_u).
void exchange_parameters(RidgeGraph& g);
void exchange_parameters(StudyPoints& st);

// The whole certified topology of a surface, as `jetridge polysurf topology` and Python's
// jetridge.polysurf.topology compute it: P, the study points, then G. Fibres v = const first;
// when the study points or the graph cannot be computed in them for a reason another
// projection removes (a pair not in generic position in u, a curve component along a fibre,
// a branch along a study point's fibre, study points that neither separate nor share a strip),
// the fibres u = const (with_parameters_exchanged), the result transposed back into the
// surface's own (u, v). Only §7.3.1's properties of the surface are refused: SurfaceError,
// UmbilicError, StudyError, TopologyError (with the property, the point and what to do; when
// both fibre choices fail, a TopologyError with both reasons). A limit (deadline, memory,
// std::bad_alloc) does not throw: the result says where it stopped and keeps what was certified.
struct SurfaceTopologyOptions {
  Rational width{1, 1000000};  // study boxes at most this wide (StudyOptions::width)
  int threads = 1;             // the study points' modular subresultants (0: all cores)
  std::optional<std::chrono::steady_clock::time_point> deadline;  // checked inside every stage
  double memory_bytes = 0;     // 0: none
  std::function<void(std::string_view step)> progress;
};

struct SurfaceTopology {
  StudyPoints study;         // in the surface's own (u, v); valid when has_study
  RidgeGraph graph;          // complete, or the partial graph of a stop in the graph's fibres (has_graph)
  bool complete = false, has_study = false, has_graph = false;
  // When stopped: "time limit", "memory limit" or "out of memory"; the stage; when it stopped
  // ("during S_p: solve on fibres 4", "before the study points"); the memory limit's message.
  std::string stopped_reason, stopped_stage, stopped_when, stopped_message;
  std::string fibres_choice;  // empty for v = const; else why the fibres v = const failed
  std::vector<std::pair<std::string, double>> seconds;  // wall time by stage, "total" included
};

SurfaceTopology surface_topology(const Surface& surface, const SurfaceTopologyOptions& options = {});

// The vertices whose degree is not expected_degree(kind), one line each ("" none).
std::vector<std::string> degree_violations(const RidgeGraph& g);
// Number of connected components of G.
int connected_components(const RidgeGraph& g);
// Number of vertices of each kind, indexed by VertexKind.
std::vector<int> count_kinds(const RidgeGraph& g);

}  // namespace jetridge::polysurf
