// curve_topology: steps 2-5 of thesis §7.7 in order (polysurf_topology.hpp), the ridge-curve
// wrapper, and the checks of the graph.
#include "topology/topology_detail.hpp"

#include "polysurf/budget.hpp"

#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>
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

TopologyTimeout::TopologyTimeout(std::string stage_name, RidgeGraph partial_graph, std::string message, bool memory_limit)
    : std::runtime_error(message.empty() ? "time limit reached before " + stage_name : message),
      stage(std::move(stage_name)), partial(std::move(partial_graph)), memory(memory_limit) {}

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

namespace {

RidgeGraph curve_topology_into(const ZPoly& f, const Box& d, std::vector<StudyBox> study, const TopologyOptions& options,
                               const EdgeColoring& coloring, detail::Budget& budget, std::vector<FibrePoints>& done) {
  if (f.is_zero()) throw TopologyError("the curve polynomial is zero");
  if (!(d.u0 < d.u1 && d.v0 < d.v1)) throw TopologyError("empty domain");
  // A corner on the curve is a vertex of the side fibre v = v0 or v1 (intermediate_fibre), when
  // the curve crosses it transversally to both sides; tangent to a side there is not generic.
  const ZPoly fu = f.du(), fv = f.dv();
  for (const Rational* u : {&d.u0, &d.u1})
    for (const Rational* v : {&d.v0, &d.v1})
      if (f.sign_at(*u, *v) == 0 && (fu.sign_at(*u, *v) == 0 || fv.sign_at(*u, *v) == 0))
        throw TopologyError("the curve passes through the corner (" + u->str() + ", " + v->str() +
                            ") of D tangent to a side or singular (not generic)");
  // Each step records the fibres certified so far (what a limit reached keeps).
  auto step = [&](const char* name, const std::vector<FibrePoints>& certified) {
    done = certified;
    budget.step(name);
  };
  TopologySeconds sec;
  long rounds = 0;

  // Step 2: regular boxes, then pairwise disjoint strips: one study point each, or several side
  // by side in one strip when their fibres do not separate (the same v).
  step("regularizing the study boxes", {});
  Clock::time_point t = Clock::now();
  struct Strip {
    std::vector<RegularBox> boxes;  // by increasing u, one v-range
    int forced = 0;                 // times shrunk in v to separate it from a neighbour
  };
  std::vector<Strip> strips;
  strips.reserve(study.size());
  const auto others = [&](const Strip* a, const Strip* b, std::size_t from) {
    std::vector<StudyBox> o;
    for (const Strip& s : strips)
      if (&s != a && &s != b)
        for (const RegularBox& rb : s.boxes) o.push_back(rb.study);
    for (std::size_t k = from; k < study.size(); ++k) o.push_back(study[k]);
    return o;
  };
  for (std::size_t i = 0; i < study.size(); ++i) {
    strips.push_back(Strip{{regularize_box(f, d, study[i], options.max_rounds, false, others(nullptr, nullptr, i + 1))}, 0});
    rounds += strips.back().boxes.back().rounds;
  }
  const auto v0_of = [](const Strip& s) { return s.boxes.front().study.box.v0; };
  // Strips a and b (overlapping) as one: every box stretched to the hull of their v-ranges.
  const auto merge = [&](Strip& a, Strip& b) {
    std::vector<RegularBox> all = a.boxes;
    all.insert(all.end(), b.boxes.begin(), b.boxes.end());
    std::sort(all.begin(), all.end(), [](const RegularBox& x, const RegularBox& y) { return x.study.box.u0 < y.study.box.u0; });
    Rational lo = all[0].study.box.v0, hi = all[0].study.box.v1;
    for (std::size_t k = 0; k < all.size(); ++k) {
      const Box& x = all[k].study.box;
      if (k > 0 && !(all[k - 1].study.box.u1 < x.u0)) return false;
      lo = std::min(lo, x.v0);
      hi = std::max(hi, x.v1);
    }
    const std::vector<StudyBox> rest = others(&a, &b, study.size());
    for (RegularBox& rb : all) {
      if (!stretch_to_strip(f, d, rb, lo, hi)) return false;
      for (const StudyBox& o : rest)
        if (!(rb.study.box.u1 < o.box.u0 || o.box.u1 < rb.study.box.u0 || rb.study.box.v1 < o.box.v0 ||
              o.box.v1 < rb.study.box.v0))
          return false;
    }
    a.boxes = std::move(all);
    a.forced = std::max(a.forced, b.forced);
    return true;
  };
  for (bool separated = false; !separated;) {
    std::sort(strips.begin(), strips.end(), [&](const Strip& a, const Strip& b) { return v0_of(a) < v0_of(b); });
    separated = true;
    for (std::size_t i = 0; i + 1 < strips.size() && separated; ++i) {
      Strip &a = strips[i], &b = strips[i + 1];
      if (a.boxes.front().study.box.v1 < v0_of(b)) continue;
      separated = false;  // rescan after each change
      const int forced = std::max(a.forced, b.forced);
      if (forced >= 4 && merge(a, b)) {
        strips.erase(strips.begin() + static_cast<long>(i) + 1);
        continue;
      }
      if (forced >= 40)
        throw TopologyError(std::string("two study points (") + to_string(a.boxes.front().study.kind) + ", " +
                            to_string(b.boxes.front().study.kind) + ") near v = " + std::to_string(v0_of(a).to_double()) +
                            " neither separate in v nor fit side by side in one strip");
      // Flatter boxes, each its own strip again.
      std::vector<RegularBox> flat;
      for (Strip* s : {&a, &b})
        for (const RegularBox& rb : s->boxes) {
          flat.push_back(regularize_box(f, d, rb.study, options.max_rounds, true, [&] {
            std::vector<StudyBox> o = others(&a, &b, study.size());
            for (Strip* s2 : {&a, &b})
              for (const RegularBox& x : s2->boxes)
                if (&x != &rb) o.push_back(x.study);
            return o;
          }()));
          rounds += flat.back().rounds;
        }
      strips.erase(strips.begin() + static_cast<long>(i), strips.begin() + static_cast<long>(i) + 2);
      for (RegularBox& rb : flat) strips.push_back(Strip{{std::move(rb)}, forced + 1});
    }
  }
  sec.regularize = since(t);

  // Step 3: the study fibres.
  std::vector<FibrePoints> study_fibres;
  {
    std::vector<FibrePoints> done;
    for (const Strip& s : strips) {
      FibrePoints fp;
      fp.v0 = v0_of(s);
      fp.v1 = s.boxes.front().study.box.v1;
      fp.study = true;
      for (const RegularBox& rb : s.boxes) fp.points.push_back(FibrePoint{rb.study.box, rb.study.kind, rb.below, rb.above});
      done.push_back(std::move(fp));
    }
    step("regular points of the study fibres", done);
  }
  t = Clock::now();
  for (const Strip& s : strips) study_fibres.push_back(study_fibre(f, d, s.boxes));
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

}  // namespace

RidgeGraph curve_topology(const ZPoly& f, const Box& d, std::vector<StudyBox> study, const TopologyOptions& options,
                          const EdgeColoring& coloring) {
  detail::install_throwing_allocators();
  detail::Budget budget(options.deadline.value_or(Clock::time_point::max()), options.memory_bytes, options.progress);
  const detail::BudgetScope scope(&budget);
  std::vector<FibrePoints> done;
  try {
    return curve_topology_into(f, d, std::move(study), options, coloring, budget, done);
  } catch (const detail::LimitReached& e) {
    throw TopologyTimeout(e.stage, partial_graph(done), e.what(), e.memory);
  }
}

std::vector<StudyBox> ridge_study_boxes(const StudyPoints& st, const Domain& domain) {
  std::vector<StudyBox> out;
  for (const auto& [name, sys] : {std::pair{"S_u", &st.S_u}, {"S_p", &st.S_p}, {"S_c", &st.S_c}, {"S_b", &st.S_b}})
    if (!sys->computed) throw TopologyError(std::string("the study points ") + name + " were not computed");
  // The genericity conditions of §7.3.1 that the branch counts rely on: delta(P3) != 0 at an
  // umbilic (1 or 3 branches; the cubic part nonzero: multiplicity 3), a purple point is a
  // crossing (delta(P2) > 0: two real branches, not an isolated point; multiplicity 2), a
  // critical point is not singular (P_v != 0: no other real singular point in D).
  const std::string advice =
      ": the method of chapter 7 cannot follow the ridges through such a point; perturb the surface's coefficients "
      "slightly or choose a domain without it";
  const auto at = [](const StudyPoint& p) {
    return " near (" + std::to_string(p.box.u0.to_double()) + ", " + std::to_string(p.box.v0.to_double()) + ")";
  };
  for (const StudyPoint& p : st.S_u.points) {
    if (p.kind != 1 && p.kind != 3)
      throw TopologyError("an umbilic" + at(p) + " with an undecided number of ridges: delta(P3) not certified nonzero "
                          "(not generic, §7.3.1)" + advice);
    out.push_back(StudyBox{p.box, p.kind == 3 ? VertexKind::umbilic3 : VertexKind::umbilic1, p.refine});
  }
  for (const StudyPoint& p : st.S_p.points) {
    if (p.kind != 1)
      throw TopologyError("a purple point" + at(p) + " where delta(P2) is not certified positive (not generic, §7.3.1)" + advice);
    out.push_back(StudyBox{p.box, VertexKind::purple, p.refine});
  }
  for (const StudyPoint& p : st.S_c.points) {
    if (p.kind == 0)
      throw TopologyError("a critical point" + at(p) +
                          " where P_v is not certified nonzero: a singular point of P that is neither an umbilic nor a "
                          "purple point (not generic, §7.3.1)" + advice);
    out.push_back(StudyBox{p.box, VertexKind::critical, p.refine});
  }
  for (const StudyPoint& p : st.S_b.points) {
    // A border point at a corner is a vertex of the side fibre v = v0 or v1 (intermediate_fibre).
    if (p.box.v0 == p.box.v1 && (p.box.v0 == domain.v0 || p.box.v0 == domain.v1)) continue;
    // A box on the side, into D: [u0, u0 + w] (or [u1 - w, u1]), w its size (at least its height).
    Box b = p.box;
    Rational w = std::max(b.u1 - b.u0, b.v1 - b.v0);
    if (w.is_zero()) w = (domain.u1 - domain.u0) / Rational(1 << 20);
    const Rational half = (domain.u1 - domain.u0) / Rational(2);
    if (half < w) w = half;
    if (b.v0 == b.v1) {  // an exact (rational) root: a box of height w around it, inside D
      const Rational v = b.v0, m = w / Rational(2);
      b.v0 = std::max(domain.v0, v - m);
      b.v1 = std::min(domain.v1, v + m);
    }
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
  // Edge ends on a rational fibre are segments of it, coloured fibre by fibre (connect_fibres
  // takes the ends of one fibre together): the restriction to the last fibre is kept.
  auto fibre = std::make_shared<std::optional<PairSign::OnFibre>>();
  const EdgeColoring coloring = [&sign, fibre](const Box& b) {
    RidgeSign s;
    if (b.v0 == b.v1 && b.u0 < b.u1) {
      if (!*fibre || (*fibre)->v() != b.v0) *fibre = sign.on_fibre(b.v0);
      s = (*fibre)->on(b.u0, b.u1);
    } else {
      s = sign.on(b);
    }
    return s == RidgeSign::blue ? EdgeColor::blue : s == RidgeSign::red ? EdgeColor::red : EdgeColor::none;
  };
  return curve_topology(r.P, to_box(domain), ridge_study_boxes(st, domain), options, coloring);
}

Surface with_parameters_exchanged(const Surface& s) {
  Surface t;
  t.kind = SurfaceKind::parametric;
  t.domain = Domain{s.domain.v0, s.domain.v1, s.domain.u0, s.domain.u1};
  const slong swap[2] = {var_v, var_u};  // u -> v, v -> u
  for (const auto& [from, to] : {std::pair{&s.x, &t.x}, {&s.y, &t.y}, {&s.z, &t.z}})
    fmpq_mpoly_compose_fmpq_mpoly_gen(to->get(), from->get(), swap, qctx(), qctx());
  return t;
}

namespace {
Box transposed(const Box& b) { return Box{b.v0, b.v1, b.u0, b.u1}; }
}  // namespace

void exchange_parameters(RidgeGraph& g) {
  for (GraphVertex& x : g.vertices) {
    x.box = transposed(x.box);
    std::swap(x.u, x.v);
  }
  for (GraphEdge& e : g.edges)
    e.color = e.color == EdgeColor::blue ? EdgeColor::red : e.color == EdgeColor::red ? EdgeColor::blue : e.color;
  g.fibres_along_u = !g.fibres_along_u;
}

void exchange_parameters(StudyPoints& st) {
  for (StudySystem* s : {&st.S_u, &st.S_p, &st.S_c, &st.S_b})
    for (StudyPoint& p : s->points) {
      p.box = transposed(p.box);
      if (p.refine) p.refine = [f = std::move(p.refine)](const Rational& w) { return transposed(f(w)); };
    }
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
