// Stage (b) of GenericRidges: ridge segments in triangles outside the umbilic
// patches, and their type (§5.4.4).
#include "ridges/ridge_detail.hpp"

#include <functional>

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace jetridge::ridge_detail {

namespace {

inline void sub(const double* a, const double* b, double* r) { r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2]; }
inline void cross(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1], r[1] = a[2] * b[0] - a[0] * b[2], r[2] = a[0] * b[1] - a[1] * b[0];
}
inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Third-order rule (§5.4.4, Fig. 5.11): at each vertex, the sign of b for the
// principal vector pointing towards the segment [r1 r2]; the sign found at two
// vertices or more decides. Positive: k increases towards the ridge, a maximum.
// Blue maximum of k1 = elliptic; red maximum of k2 = hyperbolic (§3.4).
RidgeType triangle_rule(const MeshView& mesh, std::span<const MongeForm> monge, const index_t* tri,
                        const double* r1, const double* r2, const ColorView& c) {
  const double* p0 = &mesh.positions[3 * tri[0]];
  double e1[3], e2[3], n[3], s[3], w[3];
  sub(&mesh.positions[3 * tri[1]], p0, e1);
  sub(&mesh.positions[3 * tri[2]], p0, e2);
  cross(e1, e2, n);
  sub(r2, r1, s);
  cross(n, s, w);  // in the triangle's plane, across the segment
  int votes = 0;
  for (int i = 0; i < 3; ++i) {
    const MongeForm& m = monge[tri[i]];
    double rel[3];
    sub(&mesh.positions[3 * tri[i]], r1, rel);
    const double side = dot(w, rel);           // which side of the segment the vertex is on
    const double along = dot(c.dir(m), w);     // how its principal vector points across
    const double toward = c.b(m) * along * -side;  // b for the vector pointing to the segment
    votes += toward > 0 ? 1 : (toward < 0 ? -1 : 0);
  }
  const bool maximum = votes > 0;
  return (c.color == RidgeColor::blue) == maximum ? RidgeType::elliptic : RidgeType::hyperbolic;
}

}  // namespace

void Pieces::reserve(std::size_t pieces, std::size_t segments) {
  from.reserve(pieces), to.reserve(pieces), seg_begin.reserve(pieces + 1);
  types.reserve(segments), faces.reserve(segments), inner.reserve(segments - std::min(segments, pieces));
}

void Pieces::append(const Pieces& o) {
  const index_t segs = static_cast<index_t>(types.size());
  from.insert(from.end(), o.from.begin(), o.from.end());
  to.insert(to.end(), o.to.begin(), o.to.end());
  for (std::size_t i = 1; i < o.seg_begin.size(); ++i) seg_begin.push_back(segs + o.seg_begin[i]);
  types.insert(types.end(), o.types.begin(), o.types.end());
  faces.insert(faces.end(), o.faces.begin(), o.faces.end());
  inner.insert(inner.end(), o.inner.begin(), o.inner.end());
}

void triangle_pieces(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                     std::span<const index_t> patch_of_face, const Crossings& crossings, RidgeColor color, int tag,
                     int threads, Pieces& pieces, std::size_t& odd_triangles) {
  const ColorView c{color};
  const std::size_t nf = mesh.num_faces();
  threads = std::max(1, threads);
  // A crossing is in two triangles and a piece joins two crossings: about one piece per crossing.
  const std::size_t expect = crossings.edge.size() / static_cast<std::size_t>(threads) + 64;
  std::vector<Pieces> local(threads > 1 ? threads : 0);
  std::size_t odd = 0;
#pragma omp parallel num_threads(threads) reduction(+ : odd)
  {
    Pieces& mine = threads > 1 ? local[omp_get_thread_num()] : pieces;
    mine.reserve(mine.size() + expect, mine.types.size() + expect + expect / 8);
#pragma omp for schedule(static)
    for (std::size_t f = 0; f < nf; ++f) {
      if (!patch_of_face.empty() && patch_of_face[f] >= 0) continue;
      index_t hit[3];
      int count = 0;
      for (int i = 0; i < 3; ++i) {
        const index_t x = crossings.of_edge[topo.face_edges[3 * f + i]];
        if (x >= 0) hit[count++] = x;
      }
      if (count == 0) continue;
      if (count != 2) {  // not a compliant triangle: a ridge cannot end here (§5.3.2)
        ++odd;
        continue;
      }
      const index_t face = static_cast<index_t>(f);
      const RidgePoint& a = crossings.point[hit[0]];
      const RidgePoint& b = crossings.point[hit[1]];
      if (tag == 4 && std::isfinite(a.P) && std::isfinite(b.P)) {
        // Sign of P1 / P2 at the ends (negative: elliptic); a sign change is a turning point.
        const RidgeType ta = a.P < 0 ? RidgeType::elliptic : RidgeType::hyperbolic;
        const RidgeType tb = b.P < 0 ? RidgeType::elliptic : RidgeType::hyperbolic;
        mine.start(hit[0], hit[1], ta, face);
        if (ta != tb) {
          const double t = a.P / (a.P - b.P);
          RidgePoint turn;
          for (int k = 0; k < 3; ++k) turn.x[k] = (1 - t) * a.x[k] + t * b.x[k];
          turn.face = face;
          turn.k1 = (1 - t) * a.k1 + t * b.k1;
          turn.k2 = (1 - t) * a.k2 + t * b.k2;
          turn.P = 0;
          turn.slope = (1 - t) * a.slope + t * b.slope;
          mine.extend(turn, tb, face);
        }
      } else {
        mine.start(hit[0], hit[1], triangle_rule(mesh, monge, &mesh.triangles[3 * f], a.x, b.x, c), face);
      }
      mine.finish();
    }
  }
  odd_triangles += odd;
  if (threads > 1) {  // static schedule: thread blocks are in face order
    std::size_t np = pieces.size(), ns = pieces.types.size();
    for (const Pieces& l : local) np += l.size(), ns += l.types.size();
    pieces.reserve(np, ns);
    for (const Pieces& l : local) pieces.append(l);
  }
}

std::vector<std::array<double, 3>> purple_points(const MeshView& mesh, std::span<const RidgeLine> lines,
                                                 std::span<const index_t> patch_of_face) {
  return purple_points(
      lines, [&](index_t f) { return patch_of_face.empty() || patch_of_face[f] < 0; },
      [&](index_t f, const double* (&corner)[3]) {
        for (int c = 0; c < 3; ++c) corner[c] = &mesh.positions[3 * static_cast<std::size_t>(mesh.triangles[3 * static_cast<std::size_t>(f) + c])];
      });
}

std::vector<std::array<double, 3>> purple_points(std::span<const RidgeLine> lines,
                                                 const std::function<bool(index_t)>& outside_patches,
                                                 const std::function<void(index_t, const double* (&)[3])>& corners) {
  // Segments by face (a face holds at most a few), then blue against red in each.
  struct Seg {
    const double* a;
    const double* b;
    RidgeColor color;
  };
  // The segments outside the patches sorted by face, line order kept within a face;
  // only faces holding segments of both colours can hold a purple point.
  std::vector<std::pair<index_t, Seg>> segs;
  for (const RidgeLine& l : lines)
    for (std::size_t i = 0; i + 1 < l.num_points(); ++i) {
      const index_t f = l.segment_faces[i];
      if (f >= 0 && outside_patches(f)) segs.push_back({f, {&l.points[3 * i], &l.points[3 * i + 3], l.color}});
    }
  std::stable_sort(segs.begin(), segs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < segs.size();) {
    std::size_t j = i;
    unsigned colours = 0;
    while (j < segs.size() && segs[j].first == segs[i].first) colours |= segs[j].second.color == RidgeColor::blue ? 1 : 2, ++j;
    if (colours != 3) {
      i = j;
      continue;
    }
    const index_t f = segs[i].first;
    const double* corner[3];
    corners(f, corner);
    // Work in the triangle's plane: coordinates along two of its edges.
    const double* o = corner[0];
    double u[3], v[3];
    sub(corner[1], o, u);
    sub(corner[2], o, v);
    const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), det = uu * vv - uv * uv;
    auto plane = [&](const double* x, double& a, double& c) {
      double d[3];
      sub(x, o, d);
      const double du = dot(d, u), dv = dot(d, v);
      a = (vv * du - uv * dv) / det;
      c = (uu * dv - uv * du) / det;
    };
    for (std::size_t p = i; p < j && det > 0; ++p)
      for (std::size_t q = i; q < j; ++q) {
        const Seg &sb = segs[p].second, &sr = segs[q].second;
        if (sb.color != RidgeColor::blue || sr.color != RidgeColor::red) continue;
        double a0, c0, a1, c1, a2, c2, a3, c3;
        plane(sb.a, a0, c0), plane(sb.b, a1, c1), plane(sr.a, a2, c2), plane(sr.b, a3, c3);
        const double dxb = a1 - a0, dyb = c1 - c0, dxr = a3 - a2, dyr = c3 - c2;
        const double den = dxb * dyr - dyb * dxr;
        if (den == 0) continue;
        const double s = ((a2 - a0) * dyr - (c2 - c0) * dxr) / den;
        const double w = ((a2 - a0) * dyb - (c2 - c0) * dxb) / den;
        if (s < 0 || s > 1 || w < 0 || w > 1) continue;
        std::array<double, 3> x;
        for (int k = 0; k < 3; ++k) x[k] = sb.a[k] + s * (sb.b[k] - sb.a[k]);
        out.push_back(x);
      }
    i = j;
  }
  return out;
}

}  // namespace jetridge::ridge_detail
