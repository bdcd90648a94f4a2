// find_umbilics (§5.4.2): a disk-shaped patch per triangle, kept where the
// triangle's k1 - k2 is the least of its patch and the index of d1 along the
// patch contour is +-1/2; overlapping patches resolved so that patches are
// disjoint (D1); classification from the centre's Monge cubic.
#include "ridges/umbilic_detail.hpp"

#include <algorithm>
#include <unordered_map>
#include <cmath>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace jetridge {

std::vector<Umbilic> find_umbilics(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                                   const RidgeOptions& options, std::vector<index_t>& patch_of_face) {
  return detail::find_umbilics(mesh, topo, monge, options, detail::UmbilicCriterion::mean_gap, patch_of_face);
}

std::vector<Umbilic> detail::find_umbilics(const MeshView& mesh, const EdgeTopology& topo,
                                           std::span<const MongeForm> monge, const RidgeOptions& options,
                                           UmbilicCriterion criterion, std::vector<index_t>& patch_of_face) {
  const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices();
  if (monge.size() != nv)
    throw std::invalid_argument("find_umbilics: " + std::to_string(monge.size()) + " Monge forms for " +
                                std::to_string(nv) + " vertices");
  if (topo.face_edges.size() != 3 * nf) throw std::invalid_argument("find_umbilics: edge topology of another mesh");
  if (!(options.umbilic_patch > 0) || !std::isfinite(options.umbilic_patch))
    throw std::invalid_argument("find_umbilics: the umbilic patch size must be positive");
  patch_of_face.assign(nf, -1);
  if (nf == 0) return {};
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const detail::UmbilicFaceData data = detail::umbilic_face_data(mesh, monge, threads, criterion);
  return disjoint_umbilics(umbilic_candidates(mesh, topo, monge, options, data), patch_of_face);
}

std::vector<detail::UmbilicCandidate> detail::umbilic_candidates(const MeshView& mesh, const EdgeTopology& topo,
                                                                 std::span<const MongeForm> monge,
                                                                 const RidgeOptions& options,
                                                                 const UmbilicFaceData& data,
                                                                 std::span<const index_t> faces,
                                                                 std::span<const unsigned char> complete,
                                                                 bool* reached_outside) {
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const long n = static_cast<long>(faces.empty() ? mesh.num_faces() : faces.size());
  std::vector<std::vector<UmbilicCandidate>> found(static_cast<std::size_t>(threads));
  bool outside = false;
#pragma omp parallel num_threads(threads) reduction(|| : outside)
  {
    detail::PatchGrower grower(mesh, topo, data.centroid);
    std::vector<index_t> cycle;
    cycle.reserve(64);
    auto& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 512)
    for (long i = 0; i < n; ++i) {
      const index_t t = faces.empty() ? static_cast<index_t>(i) : faces[static_cast<std::size_t>(i)];
      if (!(data.key(t) == data.key(t))) continue;
      // Step 1-2: the patch, abandoned as soon as a triangle of smaller k1 - k2 joins.
      const bool grown = grower.grow(t, options.umbilic_patch, &data);
      if (!complete.empty()) {
        // What the growth read (the patch's faces and the faces around them) is the
        // whole mesh's when the patch's vertices are complete.
        for (const index_t f : grower.faces())
          for (int c = 0; c < 3; ++c) outside = outside || !complete[mesh.triangles[3 * static_cast<std::size_t>(f) + c]];
      }
      if (!grown) continue;
      // Step 3: the index along the contour, on the tangent plane of the centre.
      if (!grower.contour(cycle)) continue;
      double nrm[3], e1[3], e2[3];
      detail::face_frame(mesh, monge, t, nrm, e1, e2);
      const double index = detail::contour_index(mesh.positions, monge, cycle, nrm);
      if (!std::isfinite(index)) continue;
      const double half = std::round(2 * index) / 2;
      if (std::abs(half) != 0.5) continue;
      UmbilicCandidate c;
      Umbilic& u = c.umbilic;
      u.triangle = t;
      u.index = half;
      u.k1_minus_k2 = data.gap[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) u.position[k] = data.centroid[3 * static_cast<std::size_t>(t) + k];
      u.patch = grower.faces();
      const detail::UmbilicClass cls = detail::classify_umbilic(detail::mean_cubic(mesh, monge, t, e1, e2), half);
      u.kind = cls.kind;
      u.ridges = cls.ridges;
      u.symmetric = cls.symmetric;
      c.key = data.key(t);
      mine.push_back(std::move(c));
    }
  }
  if (reached_outside) *reached_outside = outside;
  std::vector<UmbilicCandidate> all;
  for (auto& v : found)
    for (auto& c : v) all.push_back(std::move(c));
  return all;
}

namespace {
// D1: patches disjoint. Candidates by increasing k1 - k2 (the ranking of the
// criterion, then the triangle): one is kept when none of its triangles belongs
// to a patch already kept, so of overlapping patches the one of smaller k1 - k2
// wins. The umbilics come in that order.
template <class Taken, class Mark>
std::vector<Umbilic> keep_disjoint(std::vector<detail::UmbilicCandidate>& all, Taken taken, Mark mark) {
  std::sort(all.begin(), all.end(), detail::candidate_beats);
  std::vector<Umbilic> out;
  for (detail::UmbilicCandidate& c : all) {
    const std::vector<index_t>& pf = c.umbilic.patch;
    if (std::any_of(pf.begin(), pf.end(), taken)) continue;
    const index_t id = static_cast<index_t>(out.size());
    for (const index_t f : pf) mark(f, id);
    out.push_back(std::move(c.umbilic));
  }
  return out;
}
}  // namespace

std::vector<Umbilic> detail::disjoint_umbilics(std::vector<UmbilicCandidate>&& all, std::vector<index_t>& patch_of_face) {
  return keep_disjoint(
      all, [&](index_t f) { return patch_of_face[f] >= 0; }, [&](index_t f, index_t id) { patch_of_face[f] = id; });
}

std::vector<Umbilic> detail::disjoint_umbilics(std::vector<UmbilicCandidate>&& all,
                                               std::vector<std::pair<index_t, index_t>>& face_patch) {
  std::unordered_map<index_t, index_t> of;
  std::vector<Umbilic> out = keep_disjoint(
      all, [&](index_t f) { return of.count(f) > 0; }, [&](index_t f, index_t id) { of.emplace(f, id); });
  face_patch.assign(of.begin(), of.end());
  std::sort(face_patch.begin(), face_patch.end());
  return out;
}

}  // namespace jetridge
