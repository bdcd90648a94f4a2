// jetridge/differential_quantities.hpp — jets at every vertex of a mesh or point cloud.
//
// The batch driver of chapter 4: for each requested vertex, collect its
// neighbourhood (neighborhood.hpp), fit a jet and read the Monge form
// (jet_fitting.hpp), in parallel, with no allocation per vertex. A vertex subset
// can be processed alone as long as its halo (the vertices its rings reach) is
// part of the mesh given.
#pragma once

#include <jetridge/jet_fitting.hpp>
#include <jetridge/mesh.hpp>
#include <jetridge/neighborhood.hpp>
#include <jetridge/scale.hpp>

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace jetridge {

struct PartStats;  // parts.hpp

// Called now and then from the estimating threads' master with (done, total).
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

struct EstimateOptions {
  JetOptions jet;
  // Neighbourhood; count == 0 and rings == 0 means the default for the jet:
  // approximation: whole rings until more than N_n points; interpolation: exactly N_n.
  NeighborhoodRule neighborhood;
  // A metric neighbourhood relative to the mesh: radius = relative_radius x the
  // mean edge length (when > 0), or the automatic scale of scale.hpp. Both are
  // turned into a radius rule by resolve_scale (estimate_mesh(TriMesh) does it).
  double relative_radius = 0;
  bool automatic_scale = false;
  ScaleOptions scale;
  int threads = 0;  // 0: all cores
  // Walk a breadth-first renumbered copy of the mesh (results unchanged, in
  // input order): automatic when neighbours are numbered far apart.
  enum class Renumber { automatic, never, always } renumber = Renumber::automatic;
  // The reference normals' orientation: from the mesh given (all flipped when it
  // is closed with negative volume), or fixed by the caller when that mesh is a
  // part of a larger one (reference_normals_flipped of the whole).
  enum class Orientation { from_mesh, as_faces, flipped } orientation = Orientation::from_mesh;
  // More than 1: the mesh is cut into this many parts, fitted one after another
  // with their halos (estimate_by_parts); the results are the same.
  int parts = 1;
  ProgressFn progress;
};

// The neighbourhood rule actually used for these options.
NeighborhoodRule resolved_neighborhood(const EstimateOptions& options);
// The options with relative_radius / automatic_scale turned into a radius rule
// in model units for this mesh; `choice` (optional) says what was measured.
EstimateOptions resolve_scale(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                              ScaleChoice* choice = nullptr);
// The radius option of the CLI and of Python, in one place: "auto" (automatic_scale),
// "off" (the default rule), "R" (a radius rule in model units) or "Rx" (R mean edge
// lengths, at most 64). Throws std::invalid_argument with a one-line message.
void apply_radius_option(const std::string& text, EstimateOptions& options);

// What `jetridge curvature|ridges MESH` fit, shared with the Python package: the
// options resolved against the mesh (resolve_scale); without the automatic scale
// the noise is measured all the same, on fewer samples, for fit_warnings; then
// estimate_mesh into `out` (one per vertex). Returns the options used.
EstimateOptions estimate_mesh_at_scale(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                                       std::span<MongeForm> out, ScaleChoice* scale = nullptr);

// Warnings on a finished fit, in words: failed, lowered, ill-conditioned and
// unoriented vertices; noise (from `scale`, when measured) that the
// neighbourhood `used` is too small for.
std::vector<std::string> fit_warnings(std::span<const MongeForm> monge, const EstimateOptions& used,
                                      const ScaleChoice& scale);
// What fit_warnings counts, summed part by part when the fit is (out_of_core.hpp).
struct FitTally {
  std::size_t vertices = 0, lowered = 0, ill = 0, failed = 0, unoriented = 0;
  void add(std::span<const MongeForm> monge);
};
std::vector<std::string> fit_warnings(const FitTally& tally, const EstimateOptions& used, const ScaleChoice& scale);
// Refuses a fit in which not one vertex has curvatures (std::runtime_error, one line naming
// `input`): every fit failed ("none of the N vertices could be fitted"), or none reached
// degree 2 ("no curvature at any of the N vertices"). curvature and ridges of the CLI
// share it: with no curvature anywhere there is nothing to write, nor ridges to trace.
void require_curvatures(std::span<const MongeForm> monge, const std::string& input);
// Default K for point clouds: approximation 2 N_n, interpolation N_n.
int default_point_cloud_k(const JetOptions& jet);

// Monge forms at `vertices` of the mesh (all vertices when empty): out[i] is
// for vertices[i] (for vertex i when empty). Normals are oriented by the
// area-weighted vertex normals of the faces, flipped when a closed mesh has
// negative volume, so that they point outward.
void estimate_mesh(const MeshView& mesh, const Csr& adjacency, std::span<const index_t> vertices,
                   const EstimateOptions& options, std::span<MongeForm> out);
std::vector<MongeForm> estimate_mesh(const TriMesh& mesh, const EstimateOptions& options);

// Whether the outward reference normals of estimate_mesh are the faces' normals
// flipped: the mesh is closed and its signed volume negative.
bool reference_normals_flipped(const MeshView& mesh, const Csr& adjacency);

// estimate_mesh of every vertex, `options.parts` parts (parts.hpp) one after
// another: each part's vertices fitted in the part with its halo, deepened until
// every neighbourhood lies among the part's complete vertices. `options` must be
// resolved (resolve_scale) on the whole mesh. out[v] is bit for bit what
// estimate_mesh gives on the whole mesh.
void estimate_by_parts(const MeshView& mesh, const Csr& adjacency, const EstimateOptions& options,
                       std::span<MongeForm> out, PartStats* stats = nullptr);

// Monge forms at every point of a cloud from its K nearest neighbours
// (options.neighborhood.count, default default_point_cloud_k). Normals are
// oriented by the cloud's normals when it has them, otherwise by propagating
// a consistent orientation over the k-nearest-neighbour graph.
std::vector<MongeForm> estimate_point_cloud(const PointCloud& cloud, const EstimateOptions& options);

}  // namespace jetridge
