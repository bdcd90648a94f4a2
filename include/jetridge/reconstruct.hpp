// jetridge/reconstruct.hpp — a triangle surface through the points of a cloud, for ch. 5 on point clouds.
//
// The ridges and umbilics of chapter 5 need a surface structure: edges to
// cross (eq. 5.1), triangles to join crossings in, and disk-shaped umbilic
// patches. For a point cloud, jets are fitted on the points themselves
// (estimate_point_cloud, ch. 4), and the triangles come from a surface
// reconstruction that interpolates the points: CGAL's advancing-front surface
// reconstruction (Cohen-Steiner and Da, 2004) on the Delaunay triangulation of
// the points. Its vertices are the input points, in input order, so the Monge
// form of point i is the Monge form of vertex i; points it leaves off the
// surface (outliers, duplicates) are isolated vertices.
#pragma once

#include <jetridge/differential_quantities.hpp>
#include <jetridge/mesh.hpp>
#include <jetridge/monge_form.hpp>
#include <jetridge/ridges.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace jetridge {

struct ReconstructionOptions {
  // CGAL's parameters of the advancing front (its defaults): a candidate
  // triangle next to a surface triangle outside the beta-wedge is refused when
  // its radius exceeds radius_ratio_bound times that triangle's (this is what
  // leaves holes and boundaries); beta is half the wedge's angle, radians.
  double radius_ratio_bound = 5;
  double beta = 0.52;
};

// What the reconstruction did.
struct Reconstruction {
  TriMesh mesh;                       // vertices = the input points, in order; faces oriented (below)
  std::vector<unsigned char> on_surface;  // per point: 1 when some face uses it
  std::size_t points_used = 0;        // points on the surface
  std::size_t boundary_edges = 0;     // edges with one face (holes, open borders)
  std::size_t non_manifold_edges = 0; // edges with more than two faces
  std::size_t folded_faces = 0;       // faces removed: turned against the normals at two or three corners
  std::size_t components = 0;         // connected components of faces
  std::size_t closed_components = 0;  // of which without boundary
  std::size_t normals_flipped = 0;    // Monge forms turned to agree with the faces (orient_to_surface)
  double seconds = 0;                 // wall time of the reconstruction and orientation
};

// The advancing-front surface through the points, its faces oriented
// consistently over each connected component: outward on a component without
// boundary, otherwise agreeing with the majority of `normals` (3 per point,
// zero for none; may be empty, then the component keeps CGAL's orientation).
// With normals, the faces that then point against them (up to the component's
// sign) at two or three of their corners are removed: the slivers folded over
// an open border, which would turn the normals of their corners around.
// Boundary and non-manifold edges are counted after that; components before.
// Throws std::invalid_argument when the points do not span 3D space (fewer than
// 4, or all on a plane or line) and std::runtime_error when jetridge was built
// without CGAL.
Reconstruction reconstruct_surface(std::span<const double> positions, std::span<const double> normals,
                                   const ReconstructionOptions& options = {});

// The same Monge form with the opposite normal: frame (d2, d1, -n) (then both
// directions reversed if needed, so the largest component of d1 is positive),
// k1, k2 -> -k2, -k1, b0..b3 -> -b3..-b0, c0..c4 -> -c4..-c0, P1 <-> P2 (the
// blue and red ridges trade colours, as on the mesh with the opposite orientation).
void flip_monge_form(MongeForm& m);

// Makes the Monge forms agree with the reconstructed faces: a point whose
// normal points against its area-weighted vertex normal is flipped
// (counted in r.normals_flipped); a point left off the surface gets
// monge_flag::isolated.
void orient_to_surface(Reconstruction& r, std::span<MongeForm> monge);

// The surface for the ridges of a cloud whose jets are `monge` (one per point,
// from estimate_point_cloud): reconstruct_surface oriented by their normals,
// then orient_to_surface. The time of both is in seconds.
Reconstruction surface_for_ridges(const PointCloud& cloud, std::span<MongeForm> monge,
                                  const ReconstructionOptions& options = {});

// The automatic scale (scale.hpp) on the surface through the points, which
// carries their noise: when fit.automatic_scale and the noise is not
// negligible, the jets are fitted again on the surface's metric
// neighbourhoods (estimate_mesh, oriented by its faces) into `monge`. Returns
// the options used; `scale` (optional) gets what was measured.
EstimateOptions refit_on_surface(const TriMesh& surface, const EstimateOptions& fit, std::span<MongeForm> monge,
                                 ScaleChoice* scale = nullptr);

// The whole chapter-5 pipeline on a point cloud: jets on the cloud
// (estimate_point_cloud with `fit`), the reconstructed surface oriented by
// those normals, the Monge forms made to agree with it, and extract_ridges on
// it. Same options as for meshes; with fit.automatic_scale, refit_on_surface
// and the noise-aware ridge options (noise_aware) when there is noise.
struct PointCloudRidges {
  Reconstruction surface;
  std::vector<MongeForm> monge;  // per point, oriented with the surface
  RidgeReport report;
  ScaleChoice scale;        // the automatic scale on the surface (samples == 0: not used)
  EstimateOptions fit_used;
  double jets_seconds = 0;
};
PointCloudRidges extract_ridges_point_cloud(const PointCloud& cloud, const EstimateOptions& fit,
                                            const RidgeOptions& ridges, const ReconstructionOptions& options = {});

}  // namespace jetridge
