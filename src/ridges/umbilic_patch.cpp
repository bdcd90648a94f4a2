// Umbilic patches (§5.4.2, "Finding patches around triangles"): a topological
// disk of triangles grown around a triangle by increasing centroid distance.
#include "ridges/umbilic_detail.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <omp.h>

namespace jetridge::detail {

bool usable_monge(const MongeForm& m) {
  if (m.flags & monge_flag::failed) return false;
  return std::isfinite(m.k1) && std::isfinite(m.k2) && std::isfinite(m.d1[0]) && std::isfinite(m.d1[1]) &&
         std::isfinite(m.d1[2]) && std::isfinite(m.n[0]) && std::isfinite(m.n[1]) && std::isfinite(m.n[2]);
}

namespace {

// Distance from the origin to the segment [a, b] of the plane.
double segment_distance(const double a[2], const double b[2]) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], l = dx * dx + dy * dy;
  const double t = l > 0 ? std::clamp(-(a[0] * dx + a[1] * dy) / l, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + t * dx, a[1] + t * dy);
}

// The traceless part of the shape operator at the vertices of f, in the
// tangent frame (e1, e2) of the face: (k1 - k2)(cos 2a, sin 2a), a the angle of
// d1 projected (independent of the orientation of d1); the distance from 0 to
// the triangle they span, which is the least norm of its linear interpolation.
double interpolated_zero_distance(const MeshView& mesh, std::span<const MongeForm> monge, index_t f) {
  double n[3], e1[3], e2[3], w[3][2];
  face_frame(mesh, monge, f, n, e1, e2);
  for (int i = 0; i < 3; ++i) {
    const MongeForm& m = monge[mesh.triangles[3 * static_cast<std::size_t>(f) + i]];
    const double c = m.d1[0] * e1[0] + m.d1[1] * e1[1] + m.d1[2] * e1[2];
    const double s = m.d1[0] * e2[0] + m.d1[1] * e2[1] + m.d1[2] * e2[2];
    const double l = c * c + s * s, g = m.k1 - m.k2;
    if (!(l > 0)) return std::numeric_limits<double>::quiet_NaN();
    w[i][0] = g * (c * c - s * s) / l;
    w[i][1] = g * 2 * c * s / l;
  }
  auto cross = [&](int a, int b) { return w[a][0] * w[b][1] - w[a][1] * w[b][0]; };
  const double s0 = cross(0, 1), s1 = cross(1, 2), s2 = cross(2, 0);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0;
  return std::min({segment_distance(w[0], w[1]), segment_distance(w[1], w[2]), segment_distance(w[2], w[0])});
}

}  // namespace

UmbilicFaceData umbilic_face_data(const MeshView& mesh, std::span<const MongeForm> monge, int threads,
                                  UmbilicCriterion criterion) {
  const std::size_t nf = mesh.num_faces();
  UmbilicFaceData d;
  d.centroid.resize(3 * nf);
  d.gap.resize(nf);
  const bool interpolated = criterion == UmbilicCriterion::interpolated_zero;
  if (interpolated) d.zero_distance.resize(nf);
  const auto& tri = mesh.triangles;
  const auto& pos = mesh.positions;
  // k1 - k2 per vertex (NaN when unusable), read once from the large Monge forms:
  // each vertex is in about six faces.
  const long nv = static_cast<long>(mesh.num_vertices());
  std::vector<double> vertex_gap(static_cast<std::size_t>(nv));
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
  for (long v = 0; v < nv; ++v) {
    const MongeForm& m = monge[v];
    vertex_gap[v] = usable_monge(m) ? m.k1 - m.k2 : std::numeric_limits<double>::quiet_NaN();
  }
  const long n = static_cast<long>(nf);
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
  for (long f = 0; f < n; ++f) {
    double g = 0;
    for (int k = 0; k < 3; ++k) d.centroid[3 * f + k] = 0;
    for (int i = 0; i < 3; ++i) {
      const index_t v = tri[3 * f + i];
      for (int k = 0; k < 3; ++k) d.centroid[3 * f + k] += pos[3 * static_cast<std::size_t>(v) + k] / 3;
      g += vertex_gap[v];  // NaN stays NaN
    }
    d.gap[f] = g / 3;
    if (interpolated)
      d.zero_distance[f] =
          d.gap[f] == d.gap[f] ? interpolated_zero_distance(mesh, monge, static_cast<index_t>(f)) : d.gap[f];
  }
  return d;
}

namespace {
inline double squared_distance(const double* a, const double* b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}
}  // namespace

PatchGrower::PatchGrower(const MeshView& mesh, const EdgeTopology& topo, std::span<const double> centroid)
    : mesh_(mesh), topo_(&topo), centroid_(centroid) {
  face_state_.assign(mesh.num_faces(), 0);
  edge_stamp_.assign(topo.num_edges(), 0);
  vertex_stamp_.assign(mesh.num_vertices(), 0);
  heap_.reserve(64);
  faces_.reserve(64);
  boundary_.reserve(64);
}

// P u f is a disk, for P a disk and f outside it, when f meets P
//  - along exactly one edge, by manifold adjacency, and its third vertex is
//    not on P (else P u f is pinched there), or
//  - along exactly two edges, both by manifold adjacency: their common vertex
//    w then has both its boundary edges of P on f, so its link closes into a
//    cycle (w becomes interior), and the third edge is not on P (else the two
//    other vertices would get a second boundary edge between them).
// An edge of f already on P but non-manifold (f would be a third face on it)
// is refused: non-manifold edges act as boundary and are never glued.
bool PatchGrower::keeps_disk(index_t f) const {
  int shared = 0, side = -1;
  for (int i = 0; i < 3; ++i) {
    const index_t e = topo_->face_edges[3 * static_cast<std::size_t>(f) + i];
    if (edge_stamp_[e] != stamp_) continue;
    const index_t g = topo_->opposite_face(f, i);
    if (g < 0 || !in_patch(g)) return false;
    ++shared;
    side = i;
  }
  if (shared == 2) return true;
  if (shared != 1) return false;
  const index_t w = mesh_.triangles[3 * static_cast<std::size_t>(f) + (side + 2) % 3];
  return vertex_stamp_[w] != stamp_;
}

void PatchGrower::add(index_t f) {
  face_state_[f] = 2 * stamp_ + 1;
  faces_.push_back(f);
  const std::size_t f3 = 3 * static_cast<std::size_t>(f);
  for (int i = 0; i < 3; ++i) {
    edge_stamp_[topo_->face_edges[f3 + i]] = stamp_;
    vertex_stamp_[mesh_.triangles[f3 + i]] = stamp_;
  }
  const double* c = &centroid_[3 * static_cast<std::size_t>(centre_)];
  for (int i = 0; i < 3; ++i) {
    const index_t g = topo_->opposite_face(f, i);
    if (g < 0 || in_patch(g) || queued(g)) continue;
    const double* cg = &centroid_[3 * static_cast<std::size_t>(g)];
    const double grade = squared_distance(cg, c);  // the order of the distances
    face_state_[g] = 2 * stamp_;
    heap_.emplace_back(grade, g);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
}

bool PatchGrower::grow(index_t t, double size, const UmbilicFaceData* rank) {
  if (++stamp_ >= (1u << 31)) {  // 2 stamp + 1 would wrap: clear every stamp once
    for (auto* v : {&face_state_, &edge_stamp_, &vertex_stamp_}) std::fill(v->begin(), v->end(), 0u);
    stamp_ = 1;
  }
  faces_.clear();
  heap_.clear();
  centre_ = t;
  // The grades of the 1-ring (the triangles across t's edges), computed once: the
  // largest sets the limit, the nearest is the shortcut's, all are queued by add(t).
  const double* c = &centroid_[3 * static_cast<std::size_t>(t)];
  index_t ring_face[3];
  double ring_grade[3], ring = 0;
  for (int i = 0; i < 3; ++i) {
    const index_t g = topo_->opposite_face(t, i);
    ring_face[i] = g;
    ring_grade[i] = g < 0 ? 0 : squared_distance(&centroid_[3 * static_cast<std::size_t>(g)], c);
    if (g >= 0) ring = std::max(ring, ring_grade[i]);
  }
  const double limit = size * size * ring;  // grades are squared distances
  if (rank && size >= 1) {
    // Shortcut, same outcome: the nearest triangle across an edge of t is the
    // first to pop, within the limit, and always keeps the disk (one shared
    // edge, third vertex off t); if it beats t, growth would stop right there.
    index_t first = -1;
    double best = 0;
    for (int i = 0; i < 3; ++i) {
      const index_t g = ring_face[i];
      if (g < 0) continue;
      const double d = ring_grade[i];
      if (first < 0 || d < best || (d == best && g < first)) first = g, best = d;
    }
    if (first >= 0) {
      const index_t* a = &mesh_.triangles[3 * static_cast<std::size_t>(t)];
      const index_t* b = &mesh_.triangles[3 * static_cast<std::size_t>(first)];
      int off = 0;
      for (int i = 0; i < 3; ++i) off += b[i] != a[0] && b[i] != a[1] && b[i] != a[2];
      if (off == 1 && rank->beats(first, t)) {
        faces_.push_back(t);
        return false;
      }
    }
  }
  add(t);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [grade, g] = heap_.back();
    heap_.pop_back();
    face_state_[g] = 2 * stamp_ - 1;  // no longer queued: a later neighbour may queue it again
    if (grade > limit) break;
    if (!keeps_disk(g)) continue;
    if (rank && rank->beats(g, t)) return false;
    add(g);
  }
  return true;
}

// The boundary edges (those with one face in the patch) are few: they are
// chained by search, without per-vertex arrays.
bool PatchGrower::contour(std::vector<index_t>& cycle) {
  cycle.clear();
  boundary_.clear();
  for (const index_t f : faces_) {
    const std::size_t f3 = 3 * static_cast<std::size_t>(f);
    for (int i = 0; i < 3; ++i) {
      const index_t g = topo_->opposite_face(f, i);
      if (g >= 0 && in_patch(g)) continue;
      boundary_.push_back({mesh_.triangles[f3 + i], mesh_.triangles[f3 + (i + 1) % 3]});
    }
  }
  const std::size_t m = boundary_.size();
  if (m < 3) return false;
  // Each boundary vertex on exactly two boundary edges (else pinched).
  for (std::size_t i = 0; i < m; ++i)
    for (const index_t v : boundary_[i]) {
      int count = 0;
      for (const auto& e : boundary_) count += (e[0] == v) + (e[1] == v);
      if (count != 2) return false;
    }
  // Chain them: swap the edge continuing the walk into place.
  cycle.push_back(boundary_[0][0]);
  index_t cur = boundary_[0][1];
  for (std::size_t i = 1; i < m; ++i) {
    std::size_t j = i;
    while (j < m && boundary_[j][0] != cur && boundary_[j][1] != cur) ++j;
    if (j == m) return false;
    std::swap(boundary_[i], boundary_[j]);
    cycle.push_back(cur);
    cur = boundary_[i][0] == cur ? boundary_[i][1] : boundary_[i][0];
  }
  return cur == cycle.front();  // one cycle through all the boundary edges
}

long euler_characteristic(const MeshView& mesh, std::span<const index_t> faces) {
  std::vector<index_t> vertices;
  std::vector<std::pair<index_t, index_t>> edges;
  for (const index_t f : faces) {
    const index_t* v = &mesh.triangles[3 * static_cast<std::size_t>(f)];
    for (int i = 0; i < 3; ++i) {
      vertices.push_back(v[i]);
      edges.emplace_back(std::min(v[i], v[(i + 1) % 3]), std::max(v[i], v[(i + 1) % 3]));
    }
  }
  std::sort(vertices.begin(), vertices.end());
  std::sort(edges.begin(), edges.end());
  const long V = std::unique(vertices.begin(), vertices.end()) - vertices.begin();
  const long E = std::unique(edges.begin(), edges.end()) - edges.begin();
  return V - E + static_cast<long>(faces.size());
}

}  // namespace jetridge::detail
