// Umbilics that survive noise: the index of the principal direction field d1
// on every triangle, from a discrete connection, so that on a closed mesh the
// indices sum to the Euler characteristic exactly (Poincaré–Hopf, §3.3.1);
// then the singular triangles that the data cannot resolve — closer than the
// resolution, or joined through triangles where k1 - k2 is within the noise —
// are taken together, and a group keeps only its total index.
//
// The connection (vertex tangent spaces with rescaled angles): at an interior
// vertex v the corner angles a_c of its fan are scaled by s_v = 2 pi / sum a_c,
// so its edges get intrinsic angles phi(v -> w) in [0, 2 pi). Moving a
// direction of angle t at v along the edge to w gives t - phi(v->w) + phi(w->v) + pi
// at w. d1 at v has an intrinsic angle theta_v (mod pi: a line). On edge vw the
// field turns by delta = theta_w - (theta_v + transport), reduced mod pi to
// (-pi/2, pi/2] (the acute rule, Def. 14). Around triangle f the transports
// compose to a rotation by hol_f = sum of s_v a_c over its corners - pi, and the
// index is (sum of the deltas + hol_f) / 2 pi, a multiple of 1/2. Each delta is
// computed once per edge and enters its two triangles with opposite signs, and
// the hol_f sum to 2 pi V - pi F = 2 pi chi, so the indices sum to chi.
#include "ridges/umbilic_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <omp.h>

namespace jetridge::detail {

namespace {

constexpr double pi = std::numbers::pi;

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross3(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// x reduced mod pi into (-pi/2, pi/2].
inline double reduce_half_turn(double x) {
  double r = std::remainder(x, pi);
  if (r <= -pi / 2) r += pi;
  return r;
}

}  // namespace

TriangleIndices triangle_indices(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                                 int threads) {
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  const auto& tri = mesh.triangles;
  const auto& pos = mesh.positions;
  TriangleIndices out;
  out.twice_index.assign(nf, 0);
  out.resolved.assign(nf, 0);

  // Corner angles, and the fans: next[c] is the corner after c counter-clockwise
  // around its vertex (across the side from the vertex to its previous one).
  std::vector<double> alpha(3 * nf);
  std::vector<index_t> next(3 * nf, -1);
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
  for (long f = 0; f < static_cast<long>(nf); ++f)
    for (int i = 0; i < 3; ++i) {
      const double* p = &pos[3 * static_cast<std::size_t>(tri[3 * f + i])];
      const double* a = &pos[3 * static_cast<std::size_t>(tri[3 * f + (i + 1) % 3])];
      const double* b = &pos[3 * static_cast<std::size_t>(tri[3 * f + (i + 2) % 3])];
      const double u[3] = {a[0] - p[0], a[1] - p[1], a[2] - p[2]}, w[3] = {b[0] - p[0], b[1] - p[1], b[2] - p[2]};
      double c[3];
      cross3(u, w, c);
      alpha[3 * f + i] = std::atan2(std::sqrt(dot3(c, c)), dot3(u, w));
      const index_t g = topo.opposite_face(static_cast<index_t>(f), (i + 2) % 3);
      if (g < 0) continue;
      const index_t v = tri[3 * f + i];
      for (int j = 0; j < 3; ++j)
        if (tri[3 * static_cast<std::size_t>(g) + j] == v) next[3 * f + i] = static_cast<index_t>(3 * g + j);
    }
  // One corner per vertex to start its fan from, and how many corners it has.
  std::vector<index_t> first(nv, -1), corners(nv, 0);
  for (std::size_t c = 0; c < 3 * nf; ++c) {
    const index_t v = tri[c];
    ++corners[v];
    if (first[v] < 0) first[v] = static_cast<index_t>(c);
  }
  // Interior vertices: the fan closes through all its corners. Phi[c] is the
  // intrinsic angle of corner c's first side (towards the next vertex).
  std::vector<double> phi(3 * nf, 0), scale(nv, 0), theta(nv, 0);
  std::vector<unsigned char> regular(nv, 0);
#pragma omp parallel for schedule(static, 2048) num_threads(threads)
  for (long v = 0; v < static_cast<long>(nv); ++v) {
    const index_t c0 = first[v];
    if (c0 < 0) continue;
    double total = 0;
    index_t c = c0;
    int count = 0;
    do {
      total += alpha[c];
      c = next[c];
      ++count;
    } while (c >= 0 && c != c0 && count <= corners[v]);
    if (c != c0 || count != corners[v] || !(total > 0)) continue;
    const double s = 2 * pi / total;
    scale[v] = s;
    double acc = 0;
    c = c0;
    do {
      phi[c] = acc;
      acc += s * alpha[c];
      c = next[c];
    } while (c != c0);
    const MongeForm& m = monge[v];
    if (!usable_monge(m)) continue;
    // theta_v: the wedge of the fan holding d1 (or -d1) projected on its face.
    const double* p = &pos[3 * v];
    double best = -2, fallback = 0;
    bool found = false;
    c = c0;
    do {
      const std::size_t f = static_cast<std::size_t>(c) / 3, i = static_cast<std::size_t>(c) % 3;
      const double* a = &pos[3 * static_cast<std::size_t>(tri[3 * f + (i + 1) % 3])];
      const double* b = &pos[3 * static_cast<std::size_t>(tri[3 * f + (i + 2) % 3])];
      const double u[3] = {a[0] - p[0], a[1] - p[1], a[2] - p[2]}, w[3] = {b[0] - p[0], b[1] - p[1], b[2] - p[2]};
      double n[3];
      cross3(u, w, n);
      const double nn = dot3(n, n);
      if (nn > 0) {
        for (double sign : {1.0, -1.0}) {
          double t[3];
          const double dn = dot3(m.d1, n) / nn;
          for (int k = 0; k < 3; ++k) t[k] = sign * (m.d1[k] - dn * n[k]);
          double x1[3], x2[3];
          cross3(u, t, x1);
          cross3(t, w, x2);
          const double lu = std::sqrt(dot3(u, u)), lt = std::sqrt(dot3(t, t));
          if (!(lt > 0)) continue;
          if (dot3(x1, n) >= 0 && dot3(x2, n) >= 0) {
            const double beta = std::atan2(std::sqrt(dot3(x1, x1)), dot3(u, t));
            theta[v] = phi[c] + s * std::min(beta, alpha[c]);
            found = true;
            break;
          }
          // Closest wedge, should the projections not cover the circle.
          const double cosine = dot3(u, t) / (lu * lt);
          if (cosine > best) best = cosine, fallback = phi[c];
        }
      }
      if (found) break;
      c = next[c];
    } while (c != c0);
    if (!found) theta[v] = fallback;
    regular[v] = 1;
  }

  // The vertices next to the boundary (or to a non-manifold or unusable vertex)
  // are fitted on one-sided neighbourhoods: the field there is not trusted
  // either, so their triangles get no index.
  {
    std::vector<unsigned char> near(nv, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      const index_t* v = &tri[3 * f];
      if (regular[v[0]] && regular[v[1]] && regular[v[2]]) continue;
      for (int i = 0; i < 3; ++i) near[v[i]] = 1;
    }
    for (std::size_t v = 0; v < nv; ++v)
      if (near[v]) regular[v] = 0;
  }

  // The intrinsic angle at p of the side p -> q of face f.
  auto side_angle = [&](std::size_t f, index_t p, index_t q) {
    for (int i = 0; i < 3; ++i) {
      if (tri[3 * f + i] != p) continue;
      const std::size_t c = 3 * f + static_cast<std::size_t>(i);
      return tri[3 * f + (i + 1) % 3] == q ? phi[c] : phi[c] + scale[p] * alpha[c];
    }
    return 0.0;
  };
  // The turning of the field on every edge, from its first vertex to its second.
  const std::size_t ne = topo.num_edges();
  std::vector<double> delta(ne, 0);
  std::vector<unsigned char> edge_ok(ne, 0);
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
  for (long e = 0; e < static_cast<long>(ne); ++e) {
    const index_t p = topo.edge_vertices[2 * e], q = topo.edge_vertices[2 * e + 1];
    const index_t f = topo.edge_faces[2 * e];
    if (!regular[p] || !regular[q] || f < 0 || topo.non_manifold[e]) continue;
    const double transport = side_angle(static_cast<std::size_t>(f), q, p) - side_angle(static_cast<std::size_t>(f), p, q) + pi;
    delta[e] = reduce_half_turn(theta[q] - theta[p] - transport);
    edge_ok[e] = 1;
  }
  long sum = 0, unresolved = 0;
#pragma omp parallel for schedule(static, 4096) num_threads(threads) reduction(+ : sum, unresolved)
  for (long f = 0; f < static_cast<long>(nf); ++f) {
    double total = -pi;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const index_t p = tri[3 * f + i];  // side i runs from p to the next corner
      const index_t e = topo.face_edges[3 * f + i];
      if (!edge_ok[e]) {
        ok = false;
        break;
      }
      // The edge's delta runs from its smaller vertex to its larger one.
      total += topo.edge_vertices[2 * e] == p ? delta[e] : -delta[e];
      total += scale[p] * alpha[3 * f + i];
    }
    if (!ok) {
      ++unresolved;
      continue;
    }
    const long twice = std::lround(total / pi);
    out.twice_index[f] = static_cast<signed char>(std::clamp(twice, -127L, 127L));
    out.resolved[f] = 1;
    sum += twice;
  }
  out.twice_sum = sum;
  out.unresolved = static_cast<std::size_t>(unresolved);
  return out;
}

}  // namespace jetridge::detail

namespace jetridge::detail {

namespace {

struct UnionFind {
  std::vector<index_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  index_t find(index_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(index_t a, index_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

double squared_distance(const double* a, const double* b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

}  // namespace

std::vector<Umbilic> find_umbilic_regions(const MeshView& mesh, const EdgeTopology& topo,
                                          std::span<const MongeForm> monge, const RidgeOptions& options,
                                          std::vector<index_t>& patch_of_face, UmbilicRegionStats& stats) {
  const std::size_t nf = mesh.num_faces();
  patch_of_face.assign(nf, -1);
  stats = {};
  if (nf == 0) return {};
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const TriangleIndices ti = triangle_indices(mesh, topo, monge, threads);
  stats.twice_sum = ti.twice_sum;
  stats.unresolved = ti.unresolved;
  const UmbilicFaceData data = umbilic_face_data(mesh, monge, threads);

  std::vector<index_t> singular;
  for (std::size_t f = 0; f < nf; ++f)
    if (ti.twice_index[f] != 0) singular.push_back(static_cast<index_t>(f));
  stats.singular_triangles = singular.size();
  const std::size_t ns = singular.size();
  UnionFind groups(ns);
  std::vector<index_t> slot(nf, -1);
  for (std::size_t i = 0; i < ns; ++i) slot[singular[i]] = static_cast<index_t>(i);

  // Singular triangles closer than the resolution: swept in order of x.
  double resolution = options.resolution;
  if (!(resolution > 0)) {
    double sum = 0;  // 2 mean edge lengths, over the edges of the topology
    for (std::size_t e = 0; e < topo.num_edges(); ++e)
      sum += std::sqrt(squared_distance(&mesh.positions[3 * static_cast<std::size_t>(topo.edge_vertices[2 * e])],
                                        &mesh.positions[3 * static_cast<std::size_t>(topo.edge_vertices[2 * e + 1])]));
    resolution = topo.num_edges() ? 2 * sum / static_cast<double>(topo.num_edges()) : 0;
  }
  stats.resolution = resolution;
  {
    std::vector<index_t> by_x(ns);
    std::iota(by_x.begin(), by_x.end(), 0);
    auto cx = [&](index_t i) { return data.centroid[3 * static_cast<std::size_t>(singular[i])]; };
    std::sort(by_x.begin(), by_x.end(), [&](index_t a, index_t b) { return cx(a) < cx(b); });
    const double r2 = resolution * resolution;
    for (std::size_t a = 0; a < ns; ++a)
      for (std::size_t b = a + 1; b < ns && cx(by_x[b]) - cx(by_x[a]) <= resolution; ++b)
        if (squared_distance(&data.centroid[3 * static_cast<std::size_t>(singular[by_x[a]])],
                             &data.centroid[3 * static_cast<std::size_t>(singular[by_x[b]])]) <= r2)
          groups.unite(by_x[a], by_x[b]);
  }
  // Singular triangles joined through triangles whose k1 - k2 is within the noise:
  // there d1 is not known, so only the index around the whole region is.
  if (options.gap_noise > 0) {
    std::vector<index_t> region(nf, -1), queue;
    std::size_t largest = 0;
    for (std::size_t s = 0; s < ns; ++s) {
      const index_t f0 = singular[s];
      if (region[f0] >= 0) continue;
      queue.assign(1, f0);
      region[f0] = f0;
      for (std::size_t h = 0; h < queue.size(); ++h) {
        const index_t f = queue[h];
        if (slot[f] >= 0) groups.unite(static_cast<index_t>(s), slot[f]);
        for (int i = 0; i < 3; ++i) {
          const index_t g = topo.opposite_face(f, i);
          if (g < 0 || region[g] >= 0) continue;
          if (!(slot[g] >= 0 || data.gap[g] < options.gap_noise)) continue;
          region[g] = f0;
          queue.push_back(g);
        }
      }
      largest = std::max(largest, queue.size());
    }
    stats.largest_region_share = static_cast<double>(largest) / static_cast<double>(nf);
  }

  // Each group keeps its total index: as many umbilics of that sign, at its
  // triangles of that sign where k1 - k2 is least.
  std::vector<long> total(ns, 0);
  for (std::size_t i = 0; i < ns; ++i) total[groups.find(static_cast<index_t>(i))] += ti.twice_index[singular[i]];
  std::vector<std::vector<index_t>> members(ns);
  for (std::size_t i = 0; i < ns; ++i) members[groups.find(static_cast<index_t>(i))].push_back(singular[i]);
  struct Pick {
    index_t triangle;
    int twice;
    index_t group;
  };
  std::vector<Pick> picks;
  for (std::size_t g = 0; g < ns; ++g) {
    if (members[g].empty()) continue;
    ++stats.groups;
    if (total[g] == 0) {
      ++stats.cancelled_groups;
      continue;
    }
    auto& m = members[g];
    std::sort(m.begin(), m.end(), [&](index_t a, index_t b) { return data.beats(a, b); });
    long left = total[g];
    for (const index_t f : m) {
      const int t = ti.twice_index[f];
      if (left == 0) break;
      if ((t > 0) != (left > 0)) continue;
      const int take = static_cast<int>(std::min<long>(std::abs(t), std::abs(left))) * (left > 0 ? 1 : -1);
      picks.push_back({f, take, static_cast<index_t>(g)});
      left -= take;
    }
  }
  std::sort(picks.begin(), picks.end(), [&](const Pick& a, const Pick& b) { return data.beats(a.triangle, b.triangle); });

  // Patches (for the ridges' step (c)): the thesis's size, grown to cover the
  // group, shrunk while it would overlap a patch already kept (D1).
  std::vector<Umbilic> out;
  PatchGrower grower(mesh, topo, data.centroid);
  for (const Pick& p : picks) {
    const double* c = &data.centroid[3 * static_cast<std::size_t>(p.triangle)];
    double ring = 0;
    for (int i = 0; i < 3; ++i) {
      const index_t g = topo.opposite_face(p.triangle, i);
      if (g >= 0) ring = std::max(ring, std::sqrt(squared_distance(c, &data.centroid[3 * static_cast<std::size_t>(g)])));
    }
    double reach = 0;
    for (const index_t f : members[p.group])
      reach = std::max(reach, std::sqrt(squared_distance(c, &data.centroid[3 * static_cast<std::size_t>(f)])));
    double size = options.umbilic_patch;
    if (ring > 0) size = std::max(size, reach / ring + 1);
    const index_t id = static_cast<index_t>(out.size());
    std::vector<index_t> faces;
    if (patch_of_face[p.triangle] < 0) {
      for (int attempt = 0; attempt < 12; ++attempt) {
        grower.grow(p.triangle, size, nullptr);
        const auto& pf = grower.faces();
        if (std::none_of(pf.begin(), pf.end(), [&](index_t f) { return patch_of_face[f] >= 0; })) {
          faces = pf;
          break;
        }
        size *= 0.75;
        if (size < 0.5) break;
      }
      if (faces.empty()) faces.assign(1, p.triangle);
    }
    for (const index_t f : faces) patch_of_face[f] = id;
    Umbilic u;
    u.triangle = p.triangle;
    u.index = 0.5 * p.twice;
    u.k1_minus_k2 = data.gap[static_cast<std::size_t>(p.triangle)];
    for (int k = 0; k < 3; ++k) u.position[k] = c[k];
    u.patch = std::move(faces);
    double nrm[3], e1[3], e2[3];
    face_frame(mesh, monge, p.triangle, nrm, e1, e2);
    const UmbilicClass cls = classify_umbilic(mean_cubic(mesh, monge, p.triangle, e1, e2), u.index);
    u.kind = cls.kind;
    u.ridges = cls.ridges;
    u.symmetric = cls.symmetric;
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace jetridge::detail
