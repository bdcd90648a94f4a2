// find_umbilics (§5.4.2): a disk-shaped patch per triangle, kept where the
// triangle's k1 - k2 is the least of its patch and the index of d1 along the
// patch contour is +-1/2; overlapping patches resolved so that patches are
// disjoint (D1); classification from the centre's Monge cubic.
#include "ridges/umbilic_detail.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace jetridge {

namespace {

struct Candidate {
  index_t triangle;
  double index;
  int thread;
  std::size_t begin, count;  // its faces in that thread's list
};

}  // namespace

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
  std::vector<std::vector<Candidate>> found(static_cast<std::size_t>(threads));
  std::vector<std::vector<index_t>> faces(static_cast<std::size_t>(threads));
  const long n = static_cast<long>(nf);

#pragma omp parallel num_threads(threads)
  {
    const int me = omp_get_thread_num();
    detail::PatchGrower grower(mesh, topo, data.centroid);
    std::vector<index_t> cycle;
    cycle.reserve(64);
    auto& mine = found[static_cast<std::size_t>(me)];
    auto& my_faces = faces[static_cast<std::size_t>(me)];
#pragma omp for schedule(dynamic, 512)
    for (long t = 0; t < n; ++t) {
      if (!(data.key(static_cast<index_t>(t)) == data.key(static_cast<index_t>(t)))) continue;
      // Step 1-2: the patch, abandoned as soon as a triangle of smaller k1 - k2 joins.
      if (!grower.grow(static_cast<index_t>(t), options.umbilic_patch, &data)) continue;
      // Step 3: the index along the contour, on the tangent plane of the centre.
      if (!grower.contour(cycle)) continue;
      double nrm[3], e1[3], e2[3];
      detail::face_frame(mesh, monge, static_cast<index_t>(t), nrm, e1, e2);
      const double index = detail::contour_index(mesh.positions, monge, cycle, nrm);
      if (!std::isfinite(index)) continue;
      const double half = std::round(2 * index) / 2;
      if (std::abs(half) != 0.5) continue;
      const auto& pf = grower.faces();
      mine.push_back({static_cast<index_t>(t), half, me, my_faces.size(), pf.size()});
      my_faces.insert(my_faces.end(), pf.begin(), pf.end());
    }
  }

  // D1: patches disjoint. Candidates by increasing k1 - k2 (the ranking of
  // the criterion, then the triangle): one is kept when none of its triangles
  // belongs to a patch already kept, so of overlapping patches the one of
  // smaller k1 - k2 wins. The umbilics come in that order.
  std::vector<Candidate> all;
  for (const auto& v : found) all.insert(all.end(), v.begin(), v.end());
  std::sort(all.begin(), all.end(),
            [&](const Candidate& a, const Candidate& b) { return data.beats(a.triangle, b.triangle); });
  std::vector<Umbilic> out;
  for (const Candidate& c : all) {
    const index_t* pf = faces[static_cast<std::size_t>(c.thread)].data() + c.begin;
    if (std::any_of(pf, pf + c.count, [&](index_t f) { return patch_of_face[f] >= 0; })) continue;
    const index_t id = static_cast<index_t>(out.size());
    for (std::size_t i = 0; i < c.count; ++i) patch_of_face[pf[i]] = id;
    Umbilic u;
    u.triangle = c.triangle;
    u.index = c.index;
    u.k1_minus_k2 = data.gap[static_cast<std::size_t>(c.triangle)];
    for (int k = 0; k < 3; ++k) u.position[k] = data.centroid[3 * static_cast<std::size_t>(c.triangle) + k];
    u.patch.assign(pf, pf + c.count);
    double nrm[3], e1[3], e2[3];
    detail::face_frame(mesh, monge, c.triangle, nrm, e1, e2);
    const detail::UmbilicClass cls = detail::classify_umbilic(detail::mean_cubic(mesh, monge, c.triangle, e1, e2), c.index);
    u.kind = cls.kind;
    u.ridges = cls.ridges;
    u.symmetric = cls.symmetric;
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace jetridge
