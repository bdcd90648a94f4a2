// Jets at the vertices of a mesh: rings, fit, Monge form, in parallel (§4.6).
#include <jetridge/differential_quantities.hpp>

#include <omp.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

namespace jetridge {

NeighborhoodRule resolved_neighborhood(const EstimateOptions& options) {
  NeighborhoodRule rule = options.neighborhood;
  const int m = jet_size(std::clamp(options.jet.degree, 1, max_jet_degree));
  if (rule.kind == NeighborhoodRule::Kind::rings && rule.rings > 0) return rule;
  if (rule.kind == NeighborhoodRule::Kind::radius && rule.radius > 0) return rule;
  if (rule.kind != NeighborhoodRule::Kind::rings && rule.kind != NeighborhoodRule::Kind::radius && rule.count > 0)
    return rule;
  if (options.jet.scheme == FitScheme::interpolation) return {NeighborhoodRule::Kind::exactly, m, 0};
  return {NeighborhoodRule::Kind::at_least, m, 0};
}

EstimateOptions resolve_scale(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                              ScaleChoice* choice) {
  EstimateOptions o = options;
  if (!options.automatic_scale && !(options.relative_radius > 0)) return o;
  ScaleOptions so = options.scale;
  so.threads = options.threads;
  ScaleChoice c;
  if (options.automatic_scale) {
    c = choose_scale(mesh, adjacency, options.jet, so);
    if (!(c.radius > 0)) {  // exact data, or too few vertices to measure: the default rule
      o.automatic_scale = false;
      if (choice) *choice = c;
      return o;
    }
  } else {
    c.mean_edge = mean_edge_length(adjacency, mesh.positions);
    c.radius = options.relative_radius * c.mean_edge;
  }
  o.neighborhood = {NeighborhoodRule::Kind::radius, 0, 0, c.radius};
  o.automatic_scale = false;
  o.relative_radius = 0;
  if (choice) *choice = c;
  return o;
}

int default_point_cloud_k(const JetOptions& jet) {
  const int m = jet_size(std::clamp(jet.degree, 1, max_jet_degree));
  return jet.scheme == FitScheme::interpolation ? m : 2 * m;
}

namespace {

// Boundary vertices: a vertex of a closed manifold fan has as many faces as neighbours.
bool mark_boundary(const MeshView& mesh, const Csr& adjacency, std::vector<unsigned char>& boundary) {
  const std::size_t nv = mesh.num_vertices();
  std::vector<index_t> faces_at(nv, 0);
  for (index_t t : mesh.triangles) ++faces_at[t];
  boundary.assign(nv, 0);
  bool closed = true;
  for (std::size_t v = 0; v < nv; ++v) {
    const index_t deg = adjacency.offsets[v + 1] - adjacency.offsets[v];
    if (deg > 0 && faces_at[v] < deg) boundary[v] = 1, closed = false;
  }
  return closed;
}

// Outward reference normals: area-weighted vertex normals, all flipped when
// the mesh is closed and its volume negative (or as the options say, for a part).
// Also marks boundary vertices.
void orientation_references(const MeshView& mesh, const Csr& adjacency, EstimateOptions::Orientation orientation,
                            std::vector<double>& normals, std::vector<unsigned char>& boundary) {
  // In units of the model (a power of 2): edge products neither overflow at 1e300 nor underflow at 1e-300.
  const double unit = unit_scale(mesh.positions);
  normals = vertex_normals(mesh, unit);
  const bool closed = mark_boundary(mesh, adjacency, boundary);
  using O = EstimateOptions::Orientation;
  const bool flip = orientation == O::from_mesh ? closed && signed_volume(mesh, unit) < 0 : orientation == O::flipped;
  if (flip)
    for (double& x : normals) x = -x;
}

}  // namespace

bool reference_normals_flipped(const MeshView& mesh, const Csr& adjacency) {
  std::vector<unsigned char> boundary;
  return mark_boundary(mesh, adjacency, boundary) && signed_volume(mesh, unit_scale(mesh.positions)) < 0;
}

namespace {

// A copy of the mesh renumbered in breadth-first order (see mesh.hpp): the
// fitting loop then walks rings whose rows and positions sit close in memory.
struct LocalCopy {
  std::vector<index_t> order, rank;  // order[new] = old, rank[old] = new
  std::vector<double> positions, normals;
  std::vector<unsigned char> boundary;
  Csr adjacency;
};

// Renumber only when neighbours are numbered far apart: on a grid or an
// already local mesh the copy costs more than it saves.
constexpr double renumber_gap = 1024;

LocalCopy local_copy(const MeshView& mesh, const Csr& adjacency, const std::vector<double>& normals,
                     const std::vector<unsigned char>& boundary, int threads) {
  LocalCopy c;
  c.order = breadth_first_order(adjacency);
  c.rank = inverse_permutation(c.order, threads);
  c.adjacency = permuted_adjacency(adjacency, c.order, c.rank, threads);
  const std::size_t nv = c.order.size();
  c.positions.resize(3 * nv);
  c.normals.resize(3 * nv);
  c.boundary.resize(nv);
#pragma omp parallel for schedule(static, 1024) num_threads(threads)
  for (std::size_t i = 0; i < nv; ++i) {
    const std::size_t v = c.order[i];
    for (int k = 0; k < 3; ++k) {
      c.positions[3 * i + k] = mesh.positions[3 * v + k];
      c.normals[3 * i + k] = normals[3 * v + k];
    }
    c.boundary[i] = boundary[v];
  }
  return c;
}

}  // namespace

void estimate_mesh(const MeshView& mesh, const Csr& adjacency, std::span<const index_t> vertices,
                   const EstimateOptions& options, std::span<MongeForm> out) {
  const std::size_t nv = mesh.num_vertices();
  const std::size_t count = vertices.empty() ? nv : vertices.size();
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  std::vector<double> normals;
  std::vector<unsigned char> boundary;
  orientation_references(mesh, adjacency, options.orientation, normals, boundary);

  // The arrays the loop reads: the caller's, or a renumbered copy.
  LocalCopy copy;
  using R = EstimateOptions::Renumber;
  const bool renumbered = options.renumber == R::always ||
                          (options.renumber == R::automatic && count > 4096 && mean_index_gap(adjacency) > renumber_gap);
  if (renumbered) copy = local_copy(mesh, adjacency, normals, boundary, threads);
  const Csr& adj = renumbered ? copy.adjacency : adjacency;
  const std::span<const double> positions = renumbered ? std::span<const double>(copy.positions) : mesh.positions;
  const std::vector<double>& ref_normals = renumbered ? copy.normals : normals;
  const std::vector<unsigned char>& on_boundary = renumbered ? copy.boundary : boundary;

  const NeighborhoodRule rule = resolved_neighborhood(options);
  const int m = jet_size(std::clamp(options.jet.degree, 1, max_jet_degree));
  // When the rule gives fewer points than the degree needs, points are added (§4.6.2).
  const NeighborhoodRule enough = options.jet.scheme == FitScheme::interpolation
                                      ? NeighborhoodRule{NeighborhoodRule::Kind::exactly, m, 0}
                                      : NeighborhoodRule{NeighborhoodRule::Kind::at_least, m, 0};
  std::atomic<std::size_t> done{0};
  const std::size_t chunk = 256;

#pragma omp parallel num_threads(threads)
  {
    RingCollector rings(nv, renumbered ? std::span<const index_t>(copy.order) : std::span<const index_t>());
    JetFitter fitter(options.jet);
    std::vector<index_t> nb;
    std::vector<double> pts;
    nb.reserve(256);
    pts.reserve(768);
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < count; ++i) {
      // Whole mesh: walk the new numbering in order, write at the old index.
      std::size_t slot = i;
      index_t v;
      if (vertices.empty()) {
        v = static_cast<index_t>(i);
        if (renumbered) slot = copy.order[i];
      } else {
        v = renumbered ? copy.rank[vertices[i]] : vertices[i];
      }
      MongeForm& f = out[slot];
      if (adj.offsets[v + 1] == adj.offsets[v]) {
        set_nan(f);
        f.flags = monge_flag::isolated | monge_flag::failed;
        continue;
      }
      std::uint32_t extra = on_boundary[v] ? std::uint32_t{monge_flag::boundary} : 0u;
      rings.collect(adj, positions, v, rule, nb);
      if (nb.size() < static_cast<std::size_t>(m)) {
        const std::size_t before = nb.size();
        rings.collect(adj, positions, v, enough, nb);
        if (nb.size() > before) extra |= monge_flag::points_added;
      }
      pts.resize(3 * nb.size());
      for (std::size_t j = 0; j < nb.size(); ++j)
        for (int k = 0; k < 3; ++k) pts[3 * j + k] = positions[3 * nb[j] + k];
      const double* ref = &ref_normals[3 * v];
      const bool has_ref = ref[0] != 0 || ref[1] != 0 || ref[2] != 0;
      fitter.fit(pts, has_ref ? ref : nullptr, f);
      f.flags |= extra;
      if (options.progress && (i % chunk) == chunk - 1) {
        const std::size_t d = done.fetch_add(chunk) + chunk;
        if (omp_get_thread_num() == 0) options.progress(std::min(d, count), count);
      }
    }
  }
  if (options.progress) options.progress(count, count);
}

void apply_radius_option(const std::string& text, EstimateOptions& o) {
  const std::string what = "--radius " + text + ": expected a positive length R, Rx (R mean edge lengths, e.g. 3x), auto or off";
  if (text == "auto") {
    o.automatic_scale = true;
    return;
  }
  if (text == "off") return;
  const bool relative = !text.empty() && (text.back() == 'x' || text.back() == 'X');
  const std::string num = relative ? text.substr(0, text.size() - 1) : text;
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(num, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != num.size() || !std::isfinite(value) || !(value > 0)) throw std::invalid_argument(what);
  if (relative && value > 64) throw std::invalid_argument("--radius " + text + ": at most 64x mean edge lengths");
  if (!relative && value > 1e300) throw std::invalid_argument("--radius " + text + ": at most 1e300 (model units)");
  if (relative) o.relative_radius = value;
  else o.neighborhood = {NeighborhoodRule::Kind::radius, 0, 0, value};
}

EstimateOptions estimate_mesh_at_scale(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                                       std::span<MongeForm> out, ScaleChoice* scale) {
  ScaleChoice c;
  EstimateOptions used;
  if (options.automatic_scale) {
    used = resolve_scale(mesh, adjacency, options, &c);
  } else {
    ScaleOptions so = options.scale;
    so.threads = options.threads;
    so.samples = 400;
    c = choose_scale(mesh, adjacency, options.jet, so);
    used = resolve_scale(mesh, adjacency, options);
  }
  used.progress = options.progress;
  if (used.parts > 1) estimate_by_parts(mesh, adjacency, used, out);
  else estimate_mesh(mesh, adjacency, {}, used, out);
  used.progress = nullptr;
  if (scale) *scale = c;
  return used;
}

std::vector<MongeForm> estimate_mesh(const TriMesh& mesh, const EstimateOptions& options) {
  const Csr adjacency = vertex_adjacency(mesh.triangles, mesh.num_vertices(), options.threads);
  std::vector<MongeForm> out(mesh.num_vertices());
  const EstimateOptions resolved = resolve_scale(view(mesh), adjacency, options);
  if (resolved.parts > 1) estimate_by_parts(view(mesh), adjacency, resolved, out);
  else estimate_mesh(view(mesh), adjacency, {}, resolved, out);
  return out;
}

}  // namespace jetridge
