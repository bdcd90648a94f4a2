// Internals of the umbilic detection (§5.4.2): disk-shaped patches, the index
// of d1 along their contour, and the third-order classification of §3.3.1 and
// §3.4.4. Private to src/ridges and the tests.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/monge_form.hpp>
#include <jetridge/ridges.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace jetridge::detail {

// ---------------------------------------------------------------- per face
// How the triangles are ranked for "k1 - k2 is minimal at t among the patch".
enum class UmbilicCriterion : std::uint8_t {
  // §5.4.2: the arithmetic mean of k1 - k2 at the vertices (find_umbilics).
  mean_gap,
  // The distance to 0 of the traceless part of the shape operator, linearly
  // interpolated over the triangle (0 when the triangle holds a zero of that
  // piecewise-linear field), then the mean. Not in the thesis: the mean is
  // biased where k1 - k2 grows much faster in one direction than in the other
  // (its minimum then lies along the valley, up to 3 edges from the umbilic).
  interpolated_zero,
};

// Triangle quantities shared by all threads: centroid, the arithmetic mean of
// k1 - k2 over its vertices and, for interpolated_zero, the distance of the
// interpolated field to 0 (both NaN when a vertex's Monge form is unusable).
// The ranking key is the gap (mean_gap) or that distance; triangle a beats b
// when (key, gap, index) of a is lexicographically smaller.
struct UmbilicFaceData {
  std::vector<double> centroid;  // 3 per face
  std::vector<double> gap;       // mean k1 - k2
  std::vector<double> zero_distance;  // empty for mean_gap
  double key(index_t f) const { return zero_distance.empty() ? gap[f] : zero_distance[f]; }
  bool beats(index_t a, index_t b) const {
    const double ka = key(a), kb = key(b);
    if (!(ka == ka)) return true;
    if (ka != kb) return ka < kb;
    return gap[a] < gap[b] || (gap[a] == gap[b] && a < b);
  }
};

// A vertex whose Monge form can be used: not failed, finite k1, k2, d1, n.
bool usable_monge(const MongeForm& m);

UmbilicFaceData umbilic_face_data(const MeshView& mesh, std::span<const MongeForm> monge, int threads,
                                  UmbilicCriterion criterion = UmbilicCriterion::mean_gap);

// find_umbilics with a choice of criterion (the public one uses mean_gap).
std::vector<Umbilic> find_umbilics(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                                   const RidgeOptions& options, UmbilicCriterion criterion,
                                   std::vector<index_t>& patch_of_face);

// A triangle whose patch passes steps 1-3 of §5.4.2, as the umbilic it would be
// (position, index, gap, classification, patch with the centre first), and its ranking key.
struct UmbilicCandidate {
  Umbilic umbilic;
  double key = 0;
};
// Candidates beat each other like their triangles (UmbilicFaceData::beats).
inline bool candidate_beats(const UmbilicCandidate& a, const UmbilicCandidate& b) {
  if (a.key != b.key) return a.key < b.key;
  const double ga = a.umbilic.k1_minus_k2, gb = b.umbilic.k1_minus_k2;
  return ga < gb || (ga == gb && a.umbilic.triangle < b.umbilic.triangle);
}
// The candidates among `faces` (every face when empty), in no particular order.
// With `complete` (per vertex) given, `reached_outside` tells whether a patch
// grew onto a vertex not complete (a part whose halo is too shallow, parts.hpp).
std::vector<UmbilicCandidate> umbilic_candidates(const MeshView& mesh, const EdgeTopology& topo,
                                                 std::span<const MongeForm> monge, const RidgeOptions& options,
                                                 const UmbilicFaceData& data, std::span<const index_t> faces = {},
                                                 std::span<const unsigned char> complete = {},
                                                 bool* reached_outside = nullptr);
// D1: the candidates by increasing rank, each kept when none of its triangles is
// in a patch kept already; patch_of_face (sized, -1 where free) gets their ids.
std::vector<Umbilic> disjoint_umbilics(std::vector<UmbilicCandidate>&& candidates, std::vector<index_t>& patch_of_face);
// The same with the patches' faces as (face, umbilic) pairs sorted by face, for meshes held by parts.
std::vector<Umbilic> disjoint_umbilics(std::vector<UmbilicCandidate>&& candidates,
                                       std::vector<std::pair<index_t, index_t>>& face_patch);

// ---------------------------------------------------------------- patches
// Grows the patch of one triangle at a time as a topological disk (§5.4.2).
// One per thread: its visit stamps (faces, edges, vertices) and queue are
// sized once, so growing a patch allocates nothing once warm.
class PatchGrower {
 public:
  // `centroid` (3 per face, e.g. UmbilicFaceData::centroid) must outlive the grower.
  PatchGrower(const MeshView& mesh, const EdgeTopology& topo, std::span<const double> centroid);
  PatchGrower(const MeshView&, const EdgeTopology&, std::vector<double>&&) = delete;  // would dangle

  // The patch of t: triangles incident to the patch by one or two manifold
  // edges are queued by the distance of their centroid to t's; the nearest is
  // added when the union stays a disk; growth stops when the nearest is
  // farther than `size` times the largest distance to t's edge neighbours.
  // With `rank` given, growth is abandoned (false) as soon as a triangle that
  // beats t (UmbilicFaceData::beats; a NaN key beats all) would join: t is
  // then not the minimum of k1 - k2 of its patch. faces() is the patch, t
  // first, in order of addition.
  bool grow(index_t t, double size, const UmbilicFaceData* rank = nullptr);
  const std::vector<index_t>& faces() const { return faces_; }

  // The boundary vertices of the last patch in cyclic order (either way
  // round). False if the boundary is not one simple cycle (never for a patch
  // grown by grow()).
  bool contour(std::vector<index_t>& cycle);

 private:
  // face_state_[f]: 2 stamp + 1 in the patch, 2 stamp queued, anything else neither.
  bool in_patch(index_t f) const { return face_state_[f] == 2 * stamp_ + 1; }
  bool queued(index_t f) const { return face_state_[f] == 2 * stamp_; }
  void add(index_t f);
  bool keeps_disk(index_t f) const;

  MeshView mesh_;
  const EdgeTopology* topo_;
  std::span<const double> centroid_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> face_state_, edge_stamp_, vertex_stamp_;
  std::vector<std::pair<double, index_t>> heap_;
  std::vector<index_t> faces_;
  std::vector<std::array<index_t, 2>> boundary_;  // contour scratch
  index_t centre_ = -1;
};

// Euler characteristic V - E + F of a set of faces (1 for a disk).
long euler_characteristic(const MeshView& mesh, std::span<const index_t> faces);

// ---------------------------------------------------------------- index
// The index of d1 along the closed contour (§5.4.2 step 3): consecutive d1
// oriented by the acute rule, projected on the plane of normal n, signed angle
// deviations summed, counter-clockwise around n (the sense of the cycle is
// read off the signed area of its projection). Returns total / 2pi: a
// multiple of 1/2 up to rounding. NaN if a vertex is unusable.
double contour_index(std::span<const double> positions, std::span<const MongeForm> monge,
                     std::span<const index_t> cycle, const double n[3]);

// ---------------------------------------------------------------- triangle indices
// The index of d1 on every triangle from a discrete connection (umbilic_regions.cpp):
// twice_index[f] is 2 x the index (0, +-1, rarely +-2); resolved[f] is 0 when a
// vertex of f is on the boundary, non-manifold or unusable. On a closed
// manifold mesh whose vertices are all usable, twice_sum = 2 chi exactly.
struct TriangleIndices {
  std::vector<signed char> twice_index;
  std::vector<unsigned char> resolved;
  long twice_sum = 0;
  std::size_t unresolved = 0;
};
TriangleIndices triangle_indices(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                                 int threads);

// Umbilics as the singular triangles that the data resolve (umbilic_regions.cpp):
// singular triangles closer than options.resolution (default 2 mean edge
// lengths), or joined through triangles whose mean k1 - k2 is below
// options.gap_noise, form a group that keeps only its total index; a group of
// total +-m/2 gives m umbilics at its triangles of that sign with the least
// k1 - k2. Patches as in the thesis, grown to cover the group, disjoint.
struct UmbilicRegionStats {
  long twice_sum = 0;                // 2 x the sum of the triangle indices
  std::size_t unresolved = 0;        // triangles without an index (boundary, unusable vertices)
  std::size_t singular_triangles = 0;
  std::size_t groups = 0, cancelled_groups = 0;  // groups, and those of total index 0
  double resolution = 0;
  double largest_region_share = 0;   // of the triangles, in one region where k1 - k2 is within the noise
};
std::vector<Umbilic> find_umbilic_regions(const MeshView& mesh, const EdgeTopology& topo,
                                          std::span<const MongeForm> monge, const RidgeOptions& options,
                                          std::vector<index_t>& patch_of_face, UmbilicRegionStats& stats);

// ---------------------------------------------------------------- cubics
// A Monge cubic b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3 (eq. 3.1, Def. 1).
using Cubic = std::array<double, 4>;

// delta(C) = 4 (b1^2 - b0 b2)(b2^2 - b1 b3) - (b0 b3 - b1 b2)^2 (Def. 1): > 0 for 3 real factor lines.
double cubic_discriminant(const Cubic& b);
// The Jacobian cubic J_C of eq. 3.8: B0 = b1, B1 = (2 b2 - b0)/3, B2 = -(2 b1 - b3)/3, B3 = -b2.
Cubic jacobian_cubic(const Cubic& b);
// S = (b0 - b2) b2 - b1 (b1 - b3) (§3.3.1): < 0 star, > 0 lemon or monstar.
double cubic_S(const Cubic& b);
// T = b0^2 + b3^2 + 3 (b0 b2 + b1 b3) (§3.4.4): < 0 symmetric 3-ridge umbilic.
double cubic_T(const Cubic& b);
// C(a X + b Y, c X + d Y) as a cubic in (X, Y).
Cubic substitute(const Cubic& b, double a, double bb, double c, double d);

// The mean Monge cubic of the vertices of face f in the tangent frame (e1, e2)
// of normal n (e1 x e2 = n): each vertex's cubic rewritten in that frame (so
// the orientation of its d1 no longer matters: the frames agree as the acute
// rule would make them, and rotated frames are accounted for), then averaged.
// NaN entries when a vertex has no third order.
Cubic mean_cubic(const MeshView& mesh, std::span<const MongeForm> monge, index_t f, const double e1[3],
                 const double e2[3]);

// Unit mean normal of the vertices of f and a tangent frame (e1, e2, n) direct.
void face_frame(const MeshView& mesh, std::span<const MongeForm> monge, index_t f, double n[3], double e1[3],
                double e2[3]);

// The classification of Thm. 3 and 6: kind from the index and U = delta(J_C),
// 1 or 3 ridges from delta(C), symmetry from T.
struct UmbilicClass {
  UmbilicKind kind = UmbilicKind::lemon;
  int ridges = 1;
  bool symmetric = false;
  double D = 0, U = 0, S = 0, T = 0;  // the invariants (NaN without third order)
};
UmbilicClass classify_umbilic(const Cubic& b, double index);

}  // namespace jetridge::detail
