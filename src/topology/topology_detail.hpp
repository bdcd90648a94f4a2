// Internal to the topology layer: exact restrictions of f to rational fibres and sides, root
// counts on intervals, and the steps of curve_topology (one file each, named after the
// thesis's steps). Parts of a study box are excluded with polysurf's CentredForm.
#pragma once

#include <jetridge/polysurf_roots.hpp>
#include <jetridge/polysurf_topology.hpp>

#include "polysurf/subresultants.hpp"

#include <flint/fmpz_poly.h>

#include <vector>

namespace jetridge::polysurf::topology {

// An owning fmpz_poly (the polysurf layer's).
using detail::XPoly;

// Restrictions to rational fibres and sides: ZPoly::restrict_to (same roots, same signs).

// The distinct roots of the restriction on the closed [lo, hi]; TopologyError if the
// restriction vanishes identically (the curve contains that line: not generic).
std::vector<RealRoot> fibre_roots(const ZPoly& f, int var, const Rational& q, const Rational& lo, const Rational& hi);

// Step 2 (§7.7.4). One regularized study box: the crossings of the curve with its top and
// bottom sides (none on the left and right sides but the border point's own side).
struct RegularBox {
  StudyBox study;
  int below = 0, above = 0;
  int rounds = 0;
};
// Shrinks the box until the curve crosses its border exactly expected_degree(kind) times, on
// the top and bottom sides only, with the box strictly inside D in v. `force_v` shrinks it in
// v at least once (to separate it from another box). `others`: the other study points (their
// boxes, refined when they can be); a box widened around a refinable point stays disjoint
// from them. Throws TopologyError after max_rounds.
RegularBox regularize_box(const ZPoly& f, const Box& domain, const StudyBox& sb, int max_rounds,
                          bool force_v = false, const std::vector<StudyBox>& others = {});

// One fibre of G before the connections: its points by increasing u.
struct FibrePoint {
  Box box;
  VertexKind kind = VertexKind::regular;
  int below = 1, above = 1;
};
struct FibrePoints {
  Rational v0, v1;
  bool study = false;
  std::vector<FibrePoint> points;
};

// Two study points whose strips do not separate (the same fibre) share one strip [a, b]: each
// regular box stretched to it, true (rb updated, counts exact) when it is still regular. The
// caller checks that the stretched box meets no other study point's box.
bool stretch_to_strip(const ZPoly& f, const Box& domain, RegularBox& rb, const Rational& a, const Rational& b);

// Step 3 (§7.7.5): the study boxes of one strip (one, or several side by side: the same v-range,
// disjoint in u, by increasing u) with the regular points of the strip.
FibrePoints study_fibre(const ZPoly& f, const Box& domain, const std::vector<RegularBox>& strip);

// Step 4 (§7.7.6): the points of the rational fibre v = delta (regular, or border on the sides
// v = v0 and v = v1 of D), coloured later.
FibrePoints intermediate_fibre(const ZPoly& f, const Box& domain, const Rational& delta);

// The simplest dyadic number strictly between lo < hi.
Rational dyadic_between(const Rational& lo, const Rational& hi);

// Step 5 (§7.7.7): vertices and edges from the fibres (by increasing v), colours from
// `coloring` at each edge's end on a rational fibre (its box shrunk while undecided).
RidgeGraph connect_fibres(const ZPoly& f, std::vector<FibrePoints> fibres, const EdgeColoring& coloring);

}  // namespace jetridge::polysurf::topology
