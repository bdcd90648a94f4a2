// Internal stages of extract_ridges (ch. 5): crossings, segments, patch paths, lines.
#pragma once

#include <jetridge/ridges.hpp>

#include "ridges/umbilic_detail.hpp"

#include <chrono>
#include <functional>
#include <vector>

namespace jetridge::ridge_detail {

// What a colour reads of a vertex's Monge form: blue uses (d1, b0, k1, P1),
// red (d2, b3, k2, P2). b is the derivative of k along the direction.
struct ColorView {
  RidgeColor color;
  const double* dir(const MongeForm& m) const { return color == RidgeColor::blue ? m.d1 : m.d2; }
  double b(const MongeForm& m) const { return color == RidgeColor::blue ? m.b[0] : m.b[3]; }
  double k(const MongeForm& m) const { return color == RidgeColor::blue ? m.k1 : m.k2; }
  double P(const MongeForm& m) const { return color == RidgeColor::blue ? m.P1 : m.P2; }
};

// A point of a ridge line with the quantities interpolated there.
struct RidgePoint {
  double x[3];
  index_t face;   // a face containing the point
  double k1, k2;  // principal curvatures
  double P;       // P1 (blue) or P2 (red); NaN below degree 4
  double slope;   // |b| across the edge it lies on: (|b(p)| + |b(q)|) / |pq|, a lower bound of |grad b|
};

// Quantities interpolated on edge e at fraction t from its first vertex.
RidgePoint point_on_edge(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                         RidgeColor color, index_t e, double t, index_t face);

// Stage (a): crossings of both colours (blue: out[0], red: out[1]) on the edges
// outside or on the boundary of the umbilic patches (§5.4.3, eq. 5.1).
// of_edge[e] is the index of the crossing on edge e, or -1.
struct Crossings {
  std::vector<index_t> of_edge;   // per edge
  std::vector<index_t> edge;      // per crossing
  std::vector<RidgePoint> point;  // per crossing
};
void find_crossings(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                    std::span<const index_t> patch_of_face, int threads, Crossings (&out)[2]);

// The pieces of ridge of one colour, each between two nodes of the ridge graph,
// in flat arrays. Nodes are crossings (0 .. n-1) and umbilics (n + u). Piece i
// has the segments seg_begin[i] .. seg_begin[i+1]-1 (a type and a triangle each)
// and one point fewer strictly inside: inner[seg_begin[i] - i ..].
struct Pieces {
  std::vector<index_t> from, to;        // per piece
  std::vector<index_t> seg_begin{0};    // per piece + 1
  std::vector<RidgeType> types;         // per segment
  std::vector<index_t> faces;           // per segment: the triangle holding it
  std::vector<RidgePoint> inner;        // per segment but the last of each piece

  std::size_t size() const { return from.size(); }
  index_t segments(std::size_t i) const { return seg_begin[i + 1] - seg_begin[i]; }
  const RidgePoint* inner_of(std::size_t i) const { return inner.data() + (seg_begin[i] - static_cast<index_t>(i)); }
  // A piece is written as: its first segment, then (point, segment) pairs.
  void start(index_t a, index_t b, RidgeType type, index_t face) {
    from.push_back(a), to.push_back(b), types.push_back(type), faces.push_back(face);
  }
  void extend(const RidgePoint& p, RidgeType type, index_t face) {
    inner.push_back(p), types.push_back(type), faces.push_back(face);
  }
  void finish() { seg_begin.push_back(static_cast<index_t>(types.size())); }
  void reserve(std::size_t pieces, std::size_t segments);
  void append(const Pieces& other);
};

// Stage (b): one piece per triangle outside the patches with two crossings,
// typed by the triangle rule (tag 3) or the sign of P (tag 4, a turning point
// inserted where P changes sign). Counts the triangles with 1 or 3 crossings.
void triangle_pieces(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                     std::span<const index_t> patch_of_face, const Crossings& crossings, RidgeColor color, int tag,
                     int threads, Pieces& pieces, std::size_t& odd_triangles);

// Stage (c): inside each patch, every crossing on its boundary joined to the
// umbilic by a path of the patch's dual graph (shortest by centroid distance),
// points on the shared edges; hyperbolic (Observation 4). Both colours.
void umbilic_pieces(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                    std::span<const Umbilic> umbilics, std::span<const index_t> patch_of_face,
                    const Crossings (&crossings)[2], Pieces (&pieces)[2]);

// Chains the pieces into lines (open between umbilics / ends, or closed),
// with length, strength, sharpness, crest flag and turning points. With
// options.crest only the crest runs are kept, each as its own line (§5.5).
void assemble_lines(const Crossings& crossings, std::span<const Umbilic> umbilics, const Pieces& pieces,
                    RidgeColor color, double model_size, const RidgeOptions& options, std::vector<RidgeLine>& lines,
                    std::vector<std::array<double, 3>>& turning_points);

// Purple points: a segment of a blue line and one of a red line crossing inside
// one triangle outside the umbilic patches (at an umbilic, ridges change colour).
std::vector<std::array<double, 3>> purple_points(const MeshView& mesh, std::span<const RidgeLine> lines,
                                                 std::span<const index_t> patch_of_face = {});
// The same from what the parts give: whether a face is outside every patch, and its corners.
std::vector<std::array<double, 3>> purple_points(std::span<const RidgeLine> lines,
                                                 const std::function<bool(index_t)>& outside_patches,
                                                 const std::function<void(index_t, const double* (&)[3])>& corners);

// What the consistency warnings count, summed over the mesh or its parts.
struct MeshCounts {
  std::size_t boundary_edges = 0, non_manifold_edges = 0, edges = 0, used_vertices = 0, faces = 0;
  std::size_t usable = 0, flat_gap = 0;  // vertices with a usable Monge form, of them with k1 - k2 within the noise
};
// Boundary and non-manifold edges among `edges` (all when empty).
void count_topology(const MeshView& mesh, const EdgeTopology& topo, std::span<const index_t> edges, MeshCounts& counts);
void count_monge(std::span<const MongeForm> monge, const RidgeOptions& options, double model_size, MeshCounts& counts);
std::size_t used_vertices(const MeshView& mesh);  // referenced by a face
// Poincaré–Hopf on a closed mesh, umbilical surfaces, regions within the noise.
void consistency_warnings(const MeshCounts& counts, const RidgeOptions& options,
                          const detail::UmbilicRegionStats& regions, RidgeReport& report);

// The lines of both colours (assemble_lines, filter_lines), their turning points
// and the umbilics' of report.umbilics; purple points are left to the caller.
void lines_and_points(const Crossings (&crossings)[2], const Pieces (&pieces)[2], const RidgeOptions& options,
                      RidgeReport& report);

// Drops the lines whose strength or sharpness is below the threshold (§5.5).
void filter_lines(std::vector<RidgeLine>& lines, const RidgeOptions& options);

// The report's stage timings: lap("stage") adds the seconds since the previous lap.
class StageTimer {
 public:
  explicit StageTimer(RidgeReport& report) : report_(report), t0_(std::chrono::steady_clock::now()) {}
  void lap(const char* stage) {
    const auto t1 = std::chrono::steady_clock::now();
    report_.timings_s.emplace_back(stage, std::chrono::duration<double>(t1 - t0_).count());
    t0_ = t1;
  }

 private:
  RidgeReport& report_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace jetridge::ridge_detail
