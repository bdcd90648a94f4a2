// curve_topology: steps 2-5 of thesis §7.7 in order (polysurf_topology.hpp), the ridge-curve
// wrapper, and the checks of the graph.
#include "topology/topology_detail.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace jetridge::polysurf {

using namespace topology;

const char* to_string(VertexKind k) {
  switch (k) {
    case VertexKind::umbilic1: return "umbilic-1";
    case VertexKind::umbilic3: return "umbilic-3";
    case VertexKind::purple: return "purple";
    case VertexKind::critical: return "critical";
    case VertexKind::border: return "border";
    case VertexKind::regular: return "regular";
  }
  return "?";
}

int expected_degree(VertexKind k) {
  switch (k) {
    case VertexKind::umbilic3: return 6;
    case VertexKind::purple: return 4;
    case VertexKind::border: return 1;
    default: return 2;
  }
}

const char* to_string(EdgeColor c) { return c == EdgeColor::blue ? "blue" : c == EdgeColor::red ? "red" : "none"; }

TopologyTimeout::TopologyTimeout(std::string stage_name, RidgeGraph partial_graph)
    : std::runtime_error("time limit reached before " + stage_name), stage(std::move(stage_name)),
      partial(std::move(partial_graph)) {}

Box to_box(const Domain& d) { return Box{d.u0, d.u1, d.v0, d.v1}; }

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What is certified so far, as vertices without edges.
RidgeGraph partial_graph(const std::vector<FibrePoints>& fibres) {
  return connect_fibres(ZPoly(), [&] {
    std::vector<FibrePoints> f = fibres;
    for (FibrePoints& x : f)
      for (FibrePoint& p : x.points) p.below = p.above = 0;
    return f;
  }(), {});
}

}  // namespace

RidgeGraph curve_topology(const ZPoly& f, const Box& d, std::vector<StudyBox> study, const TopologyOptions& options,
                          const EdgeColoring& coloring) {
  if (f.is_zero()) throw TopologyError("the curve polynomial is zero");
  if (!(d.u0 < d.u1 && d.v0 < d.v1)) throw TopologyError("empty domain");
  for (const Rational* u : {&d.u0, &d.u1})
    for (const Rational* v : {&d.v0, &d.v1})
      if (f.sign_at(*u, *v) == 0)
        throw TopologyError("the curve passes through the corner (" + u->str() + ", " + v->str() + ") of D (not generic)");
  auto step = [&](const char* name, const std::vector<FibrePoints>& done) {
    if (options.deadline && Clock::now() > *options.deadline) throw TopologyTimeout(name, partial_graph(done));
    if (options.progress) options.progress(name);
  };
  TopologySeconds sec;
  long rounds = 0;

  // Step 2: regular boxes, then pairwise disjoint strips (one study point per fibre).
  step("regularizing the study boxes", {});
  Clock::time_point t = Clock::now();
  std::vector<RegularBox> boxes;
  boxes.reserve(study.size());
  const auto others = [&](const StudyBox* self) {
    std::vector<StudyBox> o;
    for (const RegularBox& rb : boxes)
      if (&rb.study != self) o.push_back(rb.study);
    for (std::size_t k = boxes.size(); k < study.size(); ++k) o.push_back(study[k]);
    return o;
  };
  for (std::size_t i = 0; i < study.size(); ++i) {
    std::vector<StudyBox> o = others(nullptr);
    o.erase(o.begin() + static_cast<long>(i));  // o[i] is study[i] itself
    boxes.push_back(regularize_box(f, d, study[i], options.max_rounds, false, o));
    rounds += boxes.back().rounds;
  }
  for (int pass = 0;; ++pass) {
    std::sort(boxes.begin(), boxes.end(), [](const RegularBox& a, const RegularBox& b) { return a.study.box.v0 < b.study.box.v0; });
    bool separated = true;
    for (std::size_t i = 0; i + 1 < boxes.size(); ++i)
      if (!(boxes[i].study.box.v1 < boxes[i + 1].study.box.v0)) {
        separated = false;
        if (pass >= 40)
          throw TopologyError(std::string("two study points (") + to_string(boxes[i].study.kind) + ", " +
                              to_string(boxes[i + 1].study.kind) + ") near v = " +
                              std::to_string(boxes[i].study.box.v0.to_double()) +
                              " do not separate in v (one fibre: not handled)");
        for (std::size_t j : {i, i + 1}) {
          boxes[j] = regularize_box(f, d, boxes[j].study, options.max_rounds, true, others(&boxes[j].study));
          rounds += boxes[j].rounds;
        }
      }
    if (separated) break;
  }
  sec.regularize = since(t);

  // Step 3: the study fibres.
  std::vector<FibrePoints> study_fibres;
  {
    std::vector<FibrePoints> done;
    for (const RegularBox& rb : boxes) {
      FibrePoints fp;
      fp.v0 = rb.study.box.v0;
      fp.v1 = rb.study.box.v1;
      fp.study = true;
      fp.points.push_back(FibrePoint{rb.study.box, rb.study.kind, rb.below, rb.above});
      done.push_back(std::move(fp));
    }
    step("regular points of the study fibres", done);
  }
  t = Clock::now();
  for (const RegularBox& rb : boxes) study_fibres.push_back(study_fibre(f, d, rb));
  sec.study_fibres = since(t);

  // Step 4: rational fibres between the strips, and the sides v = v0, v = v1.
  step("intermediate fibres", study_fibres);
  t = Clock::now();
  std::vector<FibrePoints> fibres;
  fibres.push_back(intermediate_fibre(f, d, d.v0));
  for (std::size_t i = 0; i < study_fibres.size(); ++i) {
    if (i > 0) fibres.push_back(intermediate_fibre(f, d, dyadic_between(fibres.back().v1, study_fibres[i].v0)));
    fibres.push_back(std::move(study_fibres[i]));
  }
  fibres.push_back(intermediate_fibre(f, d, d.v1));
  sec.intermediate_fibres = since(t);

  // Step 5.
  step("connecting the fibres", fibres);
  t = Clock::now();
  RidgeGraph g = connect_fibres(f, std::move(fibres), coloring);
  sec.connect = since(t);
  g.seconds = sec;
  g.box_refinements = rounds;
  return g;
}

std::vector<StudyBox> ridge_study_boxes(const StudyPoints& st, const Domain& domain) {
  std::vector<StudyBox> out;
  for (const auto& [name, sys] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
    if (!sys->computed) throw TopologyError(std::string("the study points ") + name + " were not computed");
  for (const StudyPoint& p : st.S_u.points) {
    if (p.kind != 1 && p.kind != 3) throw TopologyError("an umbilic with an undecided number of ridges");
    out.push_back(StudyBox{p.box, p.kind == 3 ? VertexKind::umbilic3 : VertexKind::umbilic1, p.refine});
  }
  for (const StudyPoint& p : st.S_p.points) out.push_back(StudyBox{p.box, VertexKind::purple, p.refine});
  for (const StudyPoint& p : st.S_c.points) out.push_back(StudyBox{p.box, VertexKind::critical, p.refine});
  for (const StudyPoint& p : st.S_b.points) {
    // A box on the side, into D: [u0, u0 + w] (or [u1 - w, u1]), w its size (at least its height).
    Box b = p.box;
    Rational w = std::max(b.u1 - b.u0, b.v1 - b.v0);
    if (w.is_zero()) w = (domain.u1 - domain.u0) / Rational(1 << 20);
    const Rational half = (domain.u1 - domain.u0) / Rational(2);
    if (half < w) w = half;
    if (p.kind == 0) {
      b.u0 = domain.u0;
      b.u1 = domain.u0 + w;
    } else {
      b.u1 = domain.u1;
      b.u0 = domain.u1 - w;
    }
    out.push_back(StudyBox{std::move(b), VertexKind::border, {}});
  }
  return out;
}

RidgeGraph ridge_topology(const RidgeCurve& r, const Domain& domain, const StudyPoints& st, const TopologyOptions& options) {
  const PairSign sign(r.a, r.b, r.ap, r.bp);
  const EdgeColoring coloring = [&](const Box& b) {
    const RidgeSign s = sign.on(b);
    return s == RidgeSign::blue ? EdgeColor::blue : s == RidgeSign::red ? EdgeColor::red : EdgeColor::none;
  };
  return curve_topology(r.P, to_box(domain), ridge_study_boxes(st, domain), options, coloring);
}

std::vector<std::string> degree_violations(const RidgeGraph& g) {
  std::vector<int> degree(g.vertices.size(), 0);
  for (const GraphEdge& e : g.edges) {
    ++degree[e.a];
    ++degree[e.b];
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const GraphVertex& x = g.vertices[i];
    if (degree[i] != expected_degree(x.kind))
      out.push_back("vertex " + std::to_string(i) + " (" + to_string(x.kind) + " at " + std::to_string(x.u.to_double()) +
                    ", " + std::to_string(x.v.to_double()) + "): degree " + std::to_string(degree[i]) + ", expected " +
                    std::to_string(expected_degree(x.kind)));
  }
  return out;
}

int connected_components(const RidgeGraph& g) {
  std::vector<int> parent(g.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  int n = static_cast<int>(g.vertices.size());
  for (const GraphEdge& e : g.edges) {
    const int a = find(e.a), b = find(e.b);
    if (a != b) {
      parent[a] = b;
      --n;
    }
  }
  return n;
}

std::vector<int> count_kinds(const RidgeGraph& g) {
  std::vector<int> n(6, 0);
  for (const GraphVertex& x : g.vertices) ++n[static_cast<int>(x.kind)];
  return n;
}

}  // namespace jetridge::polysurf
