// jetridge/ridges.hpp — ridges and umbilics of a triangle mesh (thesis ch. 5).
//
// Input: a mesh, its CSR adjacency and a Monge form per vertex (from
// estimate_mesh, degree 3 or 4). The pipeline follows GenericRidges (Fig. 5.7)
// with the heuristics of §5.4:
//   1. umbilics (§5.4.2): a disk-shaped umbilic_patch per triangle, kept where
//      k1 - k2 is minimal, index of d1 along its contour by the acute_rule;
//   2. ridge crossings on the edges outside or on the boundary of the patches
//      (§5.4.3, eq. 5.1), joined two by two in triangles outside the patches;
//   3. inside each patch, its 1 or 3 boundary crossings joined to the umbilic
//      by non-crossing polylines on the mesh (step (c));
//   4. segments assembled into ridge lines, tagged elliptic/hyperbolic
//      (§5.4.4), with turning and purple points, strength and sharpness (§5.5).
// Blue ridges are those of k1 (zeros of b0), red ones those of k2 (zeros of b3).
#pragma once

#include <jetridge/differential_quantities.hpp>
#include <jetridge/mesh.hpp>
#include <jetridge/monge_form.hpp>
#include <jetridge/parts.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jetridge {

// ---------------------------------------------------------------- results
enum class RidgeColor : std::uint8_t { blue = 0, red = 1 };            // k1 (b0) / k2 (b3)
enum class RidgeType : std::uint8_t { elliptic = 0, hyperbolic = 1, mixed = 2 };
enum class UmbilicKind : std::uint8_t { lemon = 0, monstar = 1, star = 2 };

struct Umbilic {
  std::array<double, 3> position{};  // centroid of the centre triangle
  index_t triangle = -1;             // the centre triangle of its patch
  double index = 0;                  // +1/2 or -1/2 (acute rule along the contour)
  UmbilicKind kind = UmbilicKind::lemon;  // index and discriminant of the Jacobian cubic (eq. 3.8)
  int ridges = 1;                    // 1 or 3: real factor lines of the Monge cubic (Thm. 6)
  bool symmetric = false;            // 3-ridge: T < 0 (colours alternate, §3.4.4)
  double k1_minus_k2 = 0;            // triangle mean at the centre
  std::vector<index_t> patch;        // its triangles (the centre first)
};

struct RidgeLine {
  RidgeColor color = RidgeColor::blue;
  RidgeType type = RidgeType::elliptic;
  std::vector<double> points;               // 3 per point, on the mesh
  std::vector<index_t> point_faces;         // a face containing each point
  std::vector<RidgeType> segment_types;     // one per segment (elliptic/hyperbolic)
  std::vector<index_t> segment_faces;       // the triangle holding each segment
  std::array<index_t, 2> umbilics{-1, -1};  // umbilic at the first / last point, or -1
  bool closed = false;
  double length = 0;     // sum of segment lengths
  double strength = 0;   // integral of |k| (k1 blue, k2 red): dimensionless
  double sharpness = 0;  // integral of |P/(k1-k2)| times the squared model size: dimensionless
  bool crest = false;    // elliptic everywhere and an extremum of max(|k1|, |k2|)
  // How well the data place the line: the median over its points of |grad b| x radius / (spread of b due
  // to noise) (RidgeOptions::b_noise); below ~2 a zero of b that noise could have made. Infinite without noise.
  double significance = 0;
  std::size_t num_points() const { return points.size() / 3; }
};

struct RidgeReport {
  std::vector<Umbilic> umbilics;
  std::vector<RidgeLine> lines;
  std::vector<std::array<double, 3>> purple_points;   // segments of a blue and a red reported line crossing in one triangle
  std::vector<std::array<double, 3>> turning_points;  // type changes along a line
  std::size_t odd_triangles = 0;  // triangles outside patches with 1 or 3 crossings of a colour (non-compliant mesh)
  double model_size = 0;          // bounding-box diagonal
  // Consistency: on a closed mesh the umbilics' indices sum to the Euler
  // characteristic V - E + F (Poincaré–Hopf); the warnings say when they do not, and why.
  bool closed = false;
  long euler_characteristic = 0;
  std::size_t singular_triangles = 0;  // regions: triangles of nonzero index before grouping
  std::size_t cancelled_groups = 0;    // regions: groups of total index 0 (not umbilics)
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timings_s;  // per stage
  int threads = 0;  // the number of threads the extraction used (RidgeOptions::threads 0: all cores)
};

// ---------------------------------------------------------------- options
enum class RidgeFilter : std::uint8_t { none, strength, sharpness };
// thesis: §5.4.2, a patch around each triangle kept where k1 - k2 is least and the
// index along its contour is +-1/2. regions: the index of every triangle from a
// discrete connection (summing to the Euler characteristic on a closed mesh),
// singular triangles the data cannot resolve taken together (noise, scans).
enum class UmbilicMethod : std::uint8_t { thesis, regions };

struct RidgeOptions {
  int tag = 3;                // 3: third-order triangle rule (§5.4.4); 4: sign of P1 / P2
  double umbilic_patch = 3;   // patch size as a multiple of the largest 1-ring grade (§5.4.2)
  RidgeFilter filter = RidgeFilter::none;
  double threshold = 0;       // lines below it are dropped (scale independent)
  bool crest = false;         // keep crest lines only
  UmbilicMethod umbilics = UmbilicMethod::thesis;
  // What the data resolve (regions; usually from the fit's ScaleChoice, scale.hpp):
  double resolution = 0;      // singular triangles closer than this go together (0: 2 mean edge lengths)
  double gap_noise = 0;       // k1 - k2 below this is within the noise (0: not used)
  // Lines that noise could have made are dropped: significance (see RidgeLine) below
  // `significance`, or shorter than the resolution. Used when b_noise > 0 (the spread of
  // b0, b3 due to noise at the fit radius `fit_radius`).
  double b_noise = 0;
  double fit_radius = 0;
  double significance = 2;
  int threads = 0;            // 0: all cores
  // More than 1: umbilics, crossings and segments computed part by part
  // (ridges_by_parts), the lines stitched across the parts; the same report.
  int parts = 1;
};

// ---------------------------------------------------------------- stages
// The acute rule (Def. 14): +1 when d1 at p and q make an acute angle, else -1.
inline double acute_rule(const double* d1p, const double* d1q) {
  return d1p[0] * d1q[0] + d1p[1] * d1q[1] + d1p[2] * d1q[2] >= 0 ? 1.0 : -1.0;
}

// Umbilics (§5.4.2). `patch_of_face` gets, per face, the umbilic whose patch
// holds it or -1. Patches are disjoint (D1): of overlapping selected patches,
// the one whose centre has the smaller k1 - k2 is kept (ties: the smaller
// triangle index) and the others dropped; umbilics come in that order.
// Triangles whose vertices have an unusable Monge form (failed or NaN) never
// belong to a patch. kind: index -1/2 is a star; +1/2 a monstar when the
// Jacobian cubic has three real factor lines (U > 0), else a lemon. Results do
// not depend on the number of threads.
std::vector<Umbilic> find_umbilics(const MeshView& mesh, const EdgeTopology& topo, std::span<const MongeForm> monge,
                                   const RidgeOptions& options, std::vector<index_t>& patch_of_face);

// The whole chapter: umbilics, ridge lines, tags, turning and purple points, filters.
RidgeReport extract_ridges(const MeshView& mesh, std::span<const MongeForm> monge, const RidgeOptions& options);

// extract_ridges with the mesh cut into options.parts parts (parts.hpp), each
// with the halo its umbilic patches and segments need: umbilic candidates per
// part, kept disjoint over the whole (D1, so an umbilic on a part boundary is
// reported once); crossings and segments per part; the lines chained across the
// parts by the global edges they cross. The report is the one extract_ridges
// gives (same umbilics, lines, points, in the same order) but for its timings.
// With UmbilicMethod::regions the umbilics are found on the whole mesh.
RidgeReport ridges_by_parts(const MeshView& mesh, std::span<const MongeForm> monge, const RidgeOptions& options,
                            PartStats* stats = nullptr);

// Where ridges_by_parts takes its parts from: the mesh in memory, or a file read
// part by part (out_of_core.hpp). A part is a MeshPart (parts.hpp) whose
// `vertices` and `faces` are numbers of the whole mesh, with the Monge forms at
// its vertices; parts are asked for in increasing order, each maybe several
// times with a deeper halo.
class RidgePartSource {
 public:
  virtual ~RidgePartSource() = default;
  virtual int parts() const = 0;
  virtual int part_of(index_t vertex) const = 0;  // the part owning a vertex of the whole mesh
  virtual std::size_t num_faces() const = 0;
  virtual double model_size() const = 0;          // bounding_box_diagonal of the whole mesh
  virtual void load(int part, int depth, MeshPart& out, std::vector<MongeForm>& monge) = 0;
  // Called once before any part is loaded, with the first halo depth (a source may cut its parts smaller).
  virtual void prepare(int /*depth*/) {}
};

// ridges_by_parts on the parts of `source`: memory for one part with its halo at
// a time, and for the ridge graph (crossings and segments). The umbilics by
// patches only: UmbilicMethod::regions needs the whole mesh (std::invalid_argument).
RidgeReport ridges_by_parts(RidgePartSource& source, const RidgeOptions& options, PartStats* stats = nullptr);

// The options for jets fitted at the automatic scale (scale.hpp): when `used` is
// the radius that `scale` chose for noisy data, umbilics by regions with the
// fit radius as resolution, the spread of k1 - k2 and of b that noise gives,
// and the line significance; otherwise `base` unchanged.
RidgeOptions noise_aware(const RidgeOptions& base, const ScaleChoice& scale, const EstimateOptions& used);

const char* to_string(RidgeColor c);
const char* to_string(RidgeType t);
const char* to_string(UmbilicKind k);

}  // namespace jetridge
