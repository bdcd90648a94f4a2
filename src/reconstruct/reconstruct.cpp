// The reconstructed surface made usable by ch. 5: faces oriented consistently
// per component (outward when closed, else with the cloud's normals), Monge
// forms turned to agree with them, and the point-cloud ridge pipeline.
#include <jetridge/reconstruct.hpp>

#include "reconstruct/advancing_front.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace jetridge {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// +1 when face f runs from u to v (u at some corner i, v at corner i + 1), -1 when from v to u.
int direction(const index_t* f, index_t u, index_t v) {
  for (int i = 0; i < 3; ++i)
    if (f[i] == u) return f[(i + 1) % 3] == v ? 1 : -1;
  return 0;
}

// Orients the faces: breadth-first over each component across manifold edges,
// each face made to run against its parent along their common edge; then the
// component's sign from its volume (closed) or the normals' vote (open). Then
// removes the folded faces and counts the boundary and non-manifold edges.
void orient_faces(Reconstruction& r, std::span<const double> normals) {
  TriMesh& m = r.mesh;
  const std::size_t nf = m.num_faces();
  const EdgeTopology topo = edge_topology(view(m));
  std::vector<signed char> sign(nf, 0);  // +1 keep, -1 reverse; 0 not reached yet
  std::vector<index_t> queue;
  queue.reserve(nf);
  std::vector<index_t> component_start;  // into queue: the faces of component c are queue[start[c] .. start[c+1])
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (sign[seed]) continue;
    component_start.push_back(static_cast<index_t>(queue.size()));
    sign[seed] = 1;
    queue.push_back(static_cast<index_t>(seed));
    for (std::size_t head = component_start.back(); head < queue.size(); ++head) {
      const index_t f = queue[head];
      const index_t* tf = &m.triangles[3 * static_cast<std::size_t>(f)];
      for (int i = 0; i < 3; ++i) {
        const index_t g = topo.opposite_face(f, i);
        if (g < 0 || sign[g]) continue;
        const index_t u = tf[i], v = tf[(i + 1) % 3];
        // Against f's effective direction along u-v.
        sign[g] = static_cast<signed char>(-sign[f] * direction(tf, u, v) * direction(&m.triangles[3 * static_cast<std::size_t>(g)], u, v));
        queue.push_back(g);
      }
    }
  }
  component_start.push_back(static_cast<index_t>(queue.size()));
  r.components = component_start.size() - 1;

  // A component is closed when every side of every face sees a face across
  // (non-manifold edges count as boundary there).
  auto open_face = [&](index_t f) {
    for (int i = 0; i < 3; ++i)
      if (topo.opposite_face(f, i) < 0) return true;
    return false;
  };
  const bool with_normals = normals.size() == m.positions.size();
  std::vector<signed char> agrees(nf, 1);  // per face: +1 when its component's faces agree with the normals

  const double* p = m.positions.data();
  for (std::size_t c = 0; c + 1 < component_start.size(); ++c) {
    bool closed = true;
    double volume = 0, vote = 0;
    for (index_t q = component_start[c]; q < component_start[c + 1]; ++q) {
      const index_t f = queue[q];
      closed = closed && !open_face(f);
      const index_t* t = &m.triangles[3 * static_cast<std::size_t>(f)];
      const double *a = p + 3 * t[0], *b = p + 3 * t[1], *d = p + 3 * t[2];
      // Area-weighted normal of the face as it will be after orientation.
      double u[3], w[3];
      for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], w[k] = d[k] - a[k];
      const double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      volume += sign[f] * (a[0] * nrm[0] + a[1] * nrm[1] + a[2] * nrm[2]) / 6;
      if (normals.size() == m.positions.size())
        for (int j = 0; j < 3; ++j) {
          const double* nv = &normals[3 * static_cast<std::size_t>(t[j])];
          if (std::isfinite(nv[0] + nv[1] + nv[2])) vote += sign[f] * (nrm[0] * nv[0] + nrm[1] * nv[1] + nrm[2] * nv[2]);
        }
    }
    r.closed_components += closed;
    const double decide = closed ? volume : vote;
    if (decide < 0) vote = -vote;
    for (index_t q = component_start[c]; q < component_start[c + 1]; ++q) {
      if (decide < 0) sign[queue[q]] = static_cast<signed char>(-sign[queue[q]]);
      agrees[queue[q]] = vote < 0 ? -1 : 1;  // a closed component with inward normals: they are all to be turned
    }
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (sign[f] < 0) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);

  // Folded faces: against the (component-signed) normals at two or three corners.
  if (with_normals) {
    std::size_t kept = 0;
    for (std::size_t f = 0; f < nf; ++f) {
      const index_t* t = &m.triangles[3 * f];
      const double *a = p + 3 * t[0], *b = p + 3 * t[1], *d = p + 3 * t[2];
      double u[3], w[3];
      for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], w[k] = d[k] - a[k];
      const double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      int against = 0;
      for (int j = 0; j < 3; ++j) {
        const double* nv = &normals[3 * static_cast<std::size_t>(t[j])];
        against += agrees[f] * (nrm[0] * nv[0] + nrm[1] * nv[1] + nrm[2] * nv[2]) < 0;
      }
      if (against >= 2) continue;
      for (int j = 0; j < 3; ++j) m.triangles[3 * kept + j] = t[j];
      ++kept;
    }
    r.folded_faces = nf - kept;
    m.triangles.resize(3 * kept);
  }
  const MeshDiagnostics diagnostics = diagnose(view(m));
  r.boundary_edges = diagnostics.boundary_edges;
  r.non_manifold_edges = diagnostics.non_manifold_edges;
}

}  // namespace

Reconstruction reconstruct_surface(std::span<const double> positions, std::span<const double> normals,
                                   const ReconstructionOptions& options) {
  if (positions.size() % 3 != 0) throw std::invalid_argument("surface reconstruction: positions must be 3 per point");
  if (!normals.empty() && normals.size() != positions.size())
    throw std::invalid_argument("surface reconstruction: normals must be empty or 3 per point");
  const std::size_t n = positions.size() / 3;
  if (n < 4) throw std::invalid_argument("surface reconstruction: the point cloud has " + std::to_string(n) + " points, at least 4 are needed");
  for (double x : positions)
    if (!std::isfinite(x)) throw std::invalid_argument("surface reconstruction: a coordinate is not finite");
  const auto t = Clock::now();
  Reconstruction r;
  r.mesh.positions.assign(positions.begin(), positions.end());
  r.mesh.triangles = detail::advancing_front_faces(positions, options);
  orient_faces(r, normals);
  r.on_surface.assign(n, 0);
  for (index_t v : r.mesh.triangles) r.on_surface[v] = 1;
  r.points_used = static_cast<std::size_t>(std::count(r.on_surface.begin(), r.on_surface.end(), 1));
  r.seconds = seconds_since(t);
  return r;
}

void flip_monge_form(MongeForm& m) {
  // (x', y', z') = (y, x, -z) in the frame (d2, d1, -n), still direct.
  double d1[3], d2[3];
  for (int k = 0; k < 3; ++k) d1[k] = m.d2[k], d2[k] = m.d1[k], m.n[k] = -m.n[k];
  const double k1 = -m.k2, k2 = -m.k1;
  const double b[4] = {-m.b[3], -m.b[2], -m.b[1], -m.b[0]};
  const double c[5] = {-m.c[4], -m.c[3], -m.c[2], -m.c[1], -m.c[0]};
  // jetridge's choice of d1: its component of largest magnitude positive; the
  // half turn (x', y') -> (-x', -y') reverses the odd coefficients only.
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d1[k]) > std::abs(d1[big])) big = k;
  const double s = d1[big] < 0 ? -1 : 1;
  for (int k = 0; k < 3; ++k) m.d1[k] = s * d1[k], m.d2[k] = s * d2[k];
  m.k1 = k1, m.k2 = k2;
  for (int i = 0; i < 4; ++i) m.b[i] = s * b[i];
  for (int i = 0; i < 5; ++i) m.c[i] = c[i];
  std::swap(m.P1, m.P2);
}

void orient_to_surface(Reconstruction& r, std::span<MongeForm> monge) {
  if (monge.size() != r.mesh.num_vertices())
    throw std::invalid_argument("orient_to_surface: one Monge form per point is needed");
  const std::vector<double> vn = vertex_normals(view(r.mesh));
  std::size_t flipped = 0;
  for (std::size_t i = 0; i < monge.size(); ++i) {
    MongeForm& m = monge[i];
    if (!r.on_surface[i]) {
      m.flags |= monge_flag::isolated;
      continue;
    }
    const double d = m.n[0] * vn[3 * i] + m.n[1] * vn[3 * i + 1] + m.n[2] * vn[3 * i + 2];
    if (!std::isfinite(d) || d == 0) continue;
    if (d < 0) flip_monge_form(m), ++flipped;
    m.flags &= ~static_cast<std::uint32_t>(monge_flag::unoriented);  // oriented by the surface now
  }
  r.normals_flipped = flipped;
}

Reconstruction surface_for_ridges(const PointCloud& cloud, std::span<MongeForm> monge,
                                  const ReconstructionOptions& options) {
  if (monge.size() != cloud.num_points())
    throw std::invalid_argument("surface_for_ridges: one Monge form per point is needed");
  const auto t = Clock::now();
  std::vector<double> normals(3 * monge.size());
  for (std::size_t i = 0; i < monge.size(); ++i)
    for (int k = 0; k < 3; ++k) normals[3 * i + k] = monge[i].n[k];
  Reconstruction r = reconstruct_surface(cloud.positions, normals, options);
  orient_to_surface(r, monge);
  r.seconds = seconds_since(t);
  return r;
}

PointCloudRidges extract_ridges_point_cloud(const PointCloud& cloud, const EstimateOptions& fit,
                                            const RidgeOptions& ridges, const ReconstructionOptions& options) {
  PointCloudRidges out;
  const auto t = Clock::now();
  out.monge = estimate_point_cloud(cloud, fit);
  out.jets_seconds = seconds_since(t);
  out.surface = surface_for_ridges(cloud, out.monge, options);
  out.fit_used = refit_on_surface(out.surface.mesh, fit, out.monge, &out.scale);
  out.report = extract_ridges(view(out.surface.mesh), out.monge, noise_aware(ridges, out.scale, out.fit_used));
  return out;
}

EstimateOptions refit_on_surface(const TriMesh& surface, const EstimateOptions& fit, std::span<MongeForm> monge,
                                 ScaleChoice* scale) {
  if (!fit.automatic_scale) return fit;
  const Csr adjacency = vertex_adjacency(surface.triangles, surface.num_vertices(), fit.threads);
  ScaleChoice c;
  const EstimateOptions used = resolve_scale(view(surface), adjacency, fit, &c);
  if (scale) *scale = c;
  if (used.neighborhood.kind != NeighborhoodRule::Kind::radius) return fit;
  estimate_mesh(view(surface), adjacency, {}, used, monge);
  return used;
}

}  // namespace jetridge
