// Step 5 (thesis §7.7.7, Fig. 7.2): connections between consecutive fibres.
//
// Between two consecutive fibres the curve has no critical point and does not meet the sides
// of D, so its arcs are monotone in v and pairwise disjoint: listed by increasing u, the k-th
// half-branch leaving the lower fibre upward is the k-th arriving at the upper fibre. Every
// edge has one end on a rational fibre (intermediate fibres alternate with study fibres), and
// that end's certified colour is the edge's (the thesis's rule).
#include "topology/topology_detail.hpp"

#include <string>

namespace jetridge::polysurf::topology {

namespace {

// Halves the u-interval of a root of f(u, v) (v rational, lo < hi; an end may be
// another root, not both).
void halve(const ZPoly& f, Box& box) {
  const Rational v = box.v0, m = (box.u0 + box.u1) / Rational(2);
  const int sm = f.sign_at(m, v);
  if (sm == 0) {
    box.u0 = box.u1 = m;
  } else if (const int s0 = f.sign_at(box.u0, v); s0 != 0 ? sm == s0 : sm != f.sign_at(box.u1, v)) {
    box.u0 = m;
  } else {
    box.u1 = m;
  }
}

EdgeColor colour_of(const ZPoly& f, GraphVertex& x, const EdgeColoring& coloring) {
  for (int round = 0; round < 64; ++round) {
    const EdgeColor c = coloring(x.box);
    if (c != EdgeColor::none || x.box.u0 == x.box.u1) return c;
    halve(f, x.box);  // still one curve point in the box: a smaller box is still certified
  }
  return EdgeColor::none;
}

}  // namespace

RidgeGraph connect_fibres(const ZPoly& f, std::vector<FibrePoints> fibres, const EdgeColoring& coloring) {
  RidgeGraph g;
  const Rational two(2);
  for (std::size_t k = 0; k < fibres.size(); ++k) {
    GraphFibre gf;
    gf.v0 = fibres[k].v0;
    gf.v1 = fibres[k].v1;
    gf.study = fibres[k].study;
    for (FibrePoint& p : fibres[k].points) {
      GraphVertex x;
      x.u = (p.box.u0 + p.box.u1) / two;
      x.v = (p.box.v0 + p.box.v1) / two;
      x.box = std::move(p.box);
      x.kind = p.kind;
      x.fibre = static_cast<int>(k);
      x.below = p.below;
      x.above = p.above;
      gf.vertices.push_back(static_cast<int>(g.vertices.size()));
      g.vertices.push_back(std::move(x));
    }
    g.fibres.push_back(std::move(gf));
  }
  for (std::size_t k = 0; k + 1 < g.fibres.size(); ++k) {
    std::vector<int> up, down;
    for (int i : g.fibres[k].vertices) up.insert(up.end(), g.vertices[i].above, i);
    for (int i : g.fibres[k + 1].vertices) down.insert(down.end(), g.vertices[i].below, i);
    if (up.size() != down.size())
      throw TopologyError("between the fibres v ~ " + std::to_string(g.fibres[k].v1.to_double()) + " and v ~ " +
                          std::to_string(g.fibres[k + 1].v0.to_double()) + ": " + std::to_string(up.size()) +
                          " branches leave upward, " + std::to_string(down.size()) + " arrive (a study point is missing)");
    for (std::size_t j = 0; j < up.size(); ++j) g.edges.push_back(GraphEdge{up[j], down[j], EdgeColor::none});
  }
  if (coloring) {
    std::vector<int> colour(g.vertices.size(), -1);
    for (GraphEdge& e : g.edges) {
      const int end = g.fibres[g.vertices[e.a].fibre].study ? e.b : e.a;
      if (colour[end] < 0) {
        GraphVertex& x = g.vertices[end];
        colour[end] = static_cast<int>(colour_of(f, x, coloring));
        x.u = (x.box.u0 + x.box.u1) / two;
      }
      e.color = static_cast<EdgeColor>(colour[end]);
    }
  }
  return g;
}

}  // namespace jetridge::polysurf::topology
