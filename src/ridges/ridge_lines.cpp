// Ridge lines from pieces: chaining, measures (§5.5), turning points, filters.
#include "ridges/ridge_detail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jetridge::ridge_detail {

namespace {

struct Chain {
  std::vector<RidgePoint> points;
  std::vector<RidgeType> types;  // one per segment
  std::vector<index_t> faces;    // one per segment
  std::array<index_t, 2> umbilics{-1, -1};
  bool closed = false;
};

// The point standing for umbilic u, with the quantities of its neighbour on
// the line (k1 - k2 vanishes at the umbilic: its own values would make the
// sharpness integrand blow up).
RidgePoint umbilic_point(const Umbilic& u, const RidgePoint& neighbour) {
  RidgePoint p = neighbour;
  for (int k = 0; k < 3; ++k) p.x[k] = u.position[k];
  p.face = u.triangle;
  return p;
}

// Crest (§5.5): an elliptic ridge of the principal curvature of larger absolute value.
bool crest_segment(RidgeColor color, RidgeType type, const RidgePoint& a, const RidgePoint& b) {
  if (type != RidgeType::elliptic) return false;
  const double mean = 0.5 * (a.k1 + a.k2 + b.k1 + b.k2);  // |k1| >= |k2| iff k1 + k2 >= 0 (k1 >= k2)
  return color == RidgeColor::blue ? mean >= 0 : mean <= 0;
}

// significance_scale: the fit radius over the spread of b due to noise (0: none).
RidgeLine make_line(const Chain& c, RidgeColor color, double model_size, double significance_scale,
                    std::vector<std::array<double, 3>>& turning_points) {
  RidgeLine l;
  l.color = color;
  l.closed = c.closed;
  l.umbilics = c.umbilics;
  l.segment_types = c.types;
  l.segment_faces = c.faces;
  const std::size_t np = c.points.size();
  l.points.reserve(3 * np);
  l.point_faces.reserve(np);
  for (const RidgePoint& p : c.points) {
    l.points.insert(l.points.end(), p.x, p.x + 3);
    l.point_faces.push_back(p.face);
  }
  const double size2 = model_size * model_size;
  bool all_crest = !c.types.empty();
  for (std::size_t i = 0; i + 1 < np; ++i) {
    const RidgePoint &a = c.points[i], &b = c.points[i + 1];
    const double len = std::sqrt((a.x[0] - b.x[0]) * (a.x[0] - b.x[0]) + (a.x[1] - b.x[1]) * (a.x[1] - b.x[1]) +
                                 (a.x[2] - b.x[2]) * (a.x[2] - b.x[2]));
    l.length += len;
    const double ka = color == RidgeColor::blue ? a.k1 : a.k2, kb = color == RidgeColor::blue ? b.k1 : b.k2;
    l.strength += 0.5 * len * (std::abs(ka) + std::abs(kb));
    // k'' along the curvature line is P / (k1 - k2) at a ridge point (Observation 8).
    const double sa = std::abs(a.P / (a.k1 - a.k2)), sb = std::abs(b.P / (b.k1 - b.k2));
    if (std::isfinite(sa) && std::isfinite(sb)) l.sharpness += 0.5 * len * (sa + sb) * size2;
    all_crest &= crest_segment(color, c.types[i], a, b);
    if (i > 0 && c.types[i] != c.types[i - 1]) turning_points.push_back({a.x[0], a.x[1], a.x[2]});
  }
  if (c.closed && c.types.size() > 1 && c.types.front() != c.types.back())
    turning_points.push_back({c.points[0].x[0], c.points[0].x[1], c.points[0].x[2]});
  l.crest = all_crest;
  l.significance = std::numeric_limits<double>::infinity();
  if (significance_scale > 0 && np > 0) {
    std::vector<double> s;
    s.reserve(np);
    for (const RidgePoint& p : c.points) s.push_back(p.slope * significance_scale);
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(np / 2), s.end());
    l.significance = s[np / 2];
  }
  l.type = c.types.empty() ? RidgeType::elliptic : c.types[0];
  for (RidgeType t : c.types)
    if (t != l.type) l.type = RidgeType::mixed;
  return l;
}

// Under noise the elliptic/hyperbolic tag flickers along a line: a run of one
// type shorter than the resolution lies between two turning points the data
// cannot place, so it takes the type of the longer run beside it.
void resolve_types(Chain& c, double resolution) {
  const std::size_t ns = c.types.size();
  if (ns < 2 || !(resolution > 0)) return;
  auto seg_len = [&](std::size_t i) {
    const RidgePoint &a = c.points[i], &b = c.points[i + 1];
    return std::sqrt((a.x[0] - b.x[0]) * (a.x[0] - b.x[0]) + (a.x[1] - b.x[1]) * (a.x[1] - b.x[1]) +
                     (a.x[2] - b.x[2]) * (a.x[2] - b.x[2]));
  };
  for (std::size_t pass = 0; pass < ns; ++pass) {  // one run merged per pass
    // Runs [begin, end) with their lengths.
    std::vector<std::array<std::size_t, 2>> runs;
    std::vector<double> lengths;
    for (std::size_t i = 0; i < ns;) {
      std::size_t j = i;
      double l = 0;
      while (j < ns && c.types[j] == c.types[i]) l += seg_len(j++);
      runs.push_back({i, j});
      lengths.push_back(l);
      i = j;
    }
    if (runs.size() < 2) return;
    // The shortest run below the resolution, merged into its longer neighbour.
    std::size_t best = runs.size();
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (lengths[r] < resolution && (best == runs.size() || lengths[r] < lengths[best])) best = r;
    if (best == runs.size()) return;
    const double left = best > 0 ? lengths[best - 1] : -1, right = best + 1 < runs.size() ? lengths[best + 1] : -1;
    const RidgeType t = left >= right ? c.types[runs[best - 1][0]] : c.types[runs[best + 1][0]];
    for (std::size_t i = runs[best][0]; i < runs[best][1]; ++i) c.types[i] = t;
  }
}

}  // namespace

void assemble_lines(const Crossings& crossings, std::span<const Umbilic> umbilics, const Pieces& pieces,
                    RidgeColor color, double model_size, const RidgeOptions& options, std::vector<RidgeLine>& lines,
                    std::vector<std::array<double, 3>>& turning_points) {
  const index_t n = static_cast<index_t>(crossings.edge.size());
  const std::size_t nodes = static_cast<std::size_t>(n) + umbilics.size();
  const std::size_t np = pieces.size();
  // Node -> pieces (CSR).
  std::vector<index_t> offsets(nodes + 1, 0), incident(2 * np);
  for (std::size_t i = 0; i < np; ++i) ++offsets[pieces.from[i] + 1], ++offsets[pieces.to[i] + 1];
  for (std::size_t i = 0; i < nodes; ++i) offsets[i + 1] += offsets[i];
  {
    std::vector<index_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < np; ++i) {
      incident[fill[pieces.from[i]]++] = static_cast<index_t>(i);
      incident[fill[pieces.to[i]]++] = static_cast<index_t>(i);
    }
  }
  auto degree = [&](index_t v) { return offsets[v + 1] - offsets[v]; };
  auto node_point = [&](index_t v, const RidgePoint& neighbour) {
    return v < n ? crossings.point[v] : umbilic_point(umbilics[v - n], neighbour);
  };
  std::vector<unsigned char> used(np, 0);
  const double scale = options.b_noise > 0 && options.fit_radius > 0 ? options.fit_radius / options.b_noise : 0.0;

  // Walks from node `start` along piece `first`, through nodes of degree 2, into c
  // (whose buffers are reused from line to line).
  Chain c;
  auto walk = [&](index_t start, index_t first) {
    c.points.clear(), c.types.clear(), c.faces.clear();
    c.umbilics = {-1, -1};
    c.closed = false;
    index_t v = start, p = first;
    while (true) {
      used[p] = 1;
      const bool forward = pieces.from[p] == v;
      const index_t w = forward ? pieces.to[p] : pieces.from[p];
      const index_t s0 = pieces.seg_begin[p], ns = pieces.segments(p);
      const RidgePoint* inner = pieces.inner_of(p);  // ns - 1 points
      if (c.points.empty()) {
        const RidgePoint& after_v =
            ns > 1 ? inner[forward ? 0 : ns - 2] : (w < n ? crossings.point[w] : crossings.point[v]);
        c.points.push_back(node_point(v, after_v));
        if (v >= n) c.umbilics[0] = v - n;
      }
      for (index_t k = 0; k < ns; ++k) {
        const index_t s = forward ? s0 + k : s0 + ns - 1 - k;
        c.types.push_back(pieces.types[s]);
        c.faces.push_back(pieces.faces[s]);
        if (k + 1 < ns) c.points.push_back(inner[forward ? k : ns - 2 - k]);
      }
      c.points.push_back(node_point(w, c.points.back()));
      v = w;
      if (v == start) {  // back where it began: closed, or an umbilic's loop (Fig. 3.13)
        if (v >= n) c.umbilics[1] = v - n;
        else c.closed = true;
        break;
      }
      if (v >= n || degree(v) != 2) {
        if (v >= n) c.umbilics[1] = v - n;
        break;
      }
      const index_t a = incident[offsets[v]], b = incident[offsets[v] + 1];
      const index_t next = a == p ? b : a;
      if (used[next]) break;
      p = next;
    }
  };

  Chain run;
  std::vector<std::array<double, 3>> ignored;
  auto emit = [&]() {
    if (scale > 0) resolve_types(c, options.resolution);
    if (!options.crest) {
      lines.push_back(make_line(c, color, model_size, scale, turning_points));
      return;
    }
    // Crest lines only: the runs of crest segments, each its own line.
    std::size_t i = 0;
    const std::size_t ns = c.types.size();
    while (i < ns) {
      while (i < ns && !crest_segment(color, c.types[i], c.points[i], c.points[i + 1])) ++i;
      std::size_t j = i;
      while (j < ns && crest_segment(color, c.types[j], c.points[j], c.points[j + 1])) ++j;
      if (j > i) {
        run.points.assign(c.points.begin() + i, c.points.begin() + j + 1);
        run.types.assign(c.types.begin() + i, c.types.begin() + j);
        run.faces.assign(c.faces.begin() + i, c.faces.begin() + j);
        run.closed = c.closed && i == 0 && j == ns;
        run.umbilics = {i == 0 ? c.umbilics[0] : -1, j == ns ? c.umbilics[1] : -1};
        lines.push_back(make_line(run, color, model_size, scale, ignored));
      }
      i = j;
    }
  };
  // Open lines: from every end (umbilic, or a crossing not of degree 2).
  for (index_t v = 0; v < static_cast<index_t>(nodes); ++v) {
    if (v < n && degree(v) == 2) continue;
    for (index_t i = offsets[v]; i < offsets[v + 1]; ++i)
      if (!used[incident[i]]) walk(v, incident[i]), emit();
  }
  // What is left are closed lines through crossings of degree 2.
  for (std::size_t i = 0; i < np; ++i)
    if (!used[i]) walk(pieces.from[i], static_cast<index_t>(i)), emit();
}

void filter_lines(std::vector<RidgeLine>& lines, const RidgeOptions& options) {
  if (options.b_noise > 0 && options.fit_radius > 0)
    std::erase_if(lines, [&](const RidgeLine& l) {
      return !(l.significance >= options.significance) || !(l.length >= options.resolution);
    });
  if (options.filter == RidgeFilter::none) return;
  std::erase_if(lines, [&](const RidgeLine& l) {
    const double v = options.filter == RidgeFilter::strength ? l.strength : l.sharpness;
    return !(v >= options.threshold);
  });
}

}  // namespace jetridge::ridge_detail
