// jetridge/mesh.hpp — the mesh layer: flat arrays and CSR vertex adjacency.
//
// Every quantity lives in a flat array indexed by vertex or face, so that a
// caller (a NumPy array from the later Python module, a halo of a distributed
// mesh) can hand its own storage in through a view, without copies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace jetridge {

using index_t = std::int32_t;

// Owning triangle mesh: positions is x0 y0 z0 x1 y1 z1 ..., triangles is
// i0 j0 k0 i1 j1 k1 ... (counter-clockwise seen from outside).
struct TriMesh {
  std::vector<double> positions;
  std::vector<index_t> triangles;
  std::size_t num_vertices() const { return positions.size() / 3; }
  std::size_t num_faces() const { return triangles.size() / 3; }
};

// Owning point cloud; normals is empty or 3 values per point.
struct PointCloud {
  std::vector<double> positions;
  std::vector<double> normals;
  std::size_t num_points() const { return positions.size() / 3; }
  bool has_normals() const { return !normals.empty() && normals.size() == positions.size(); }
};

// Non-owning views: what every algorithm takes.
struct MeshView {
  std::span<const double> positions;   // 3 per vertex
  std::span<const index_t> triangles;  // 3 per face
  std::size_t num_vertices() const { return positions.size() / 3; }
  std::size_t num_faces() const { return triangles.size() / 3; }
};
inline MeshView view(const TriMesh& m) { return {m.positions, m.triangles}; }

// Compressed sparse rows: the neighbours of vertex v are
// indices[offsets[v] .. offsets[v+1]).
struct Csr {
  std::vector<index_t> offsets;  // num_vertices + 1
  std::vector<index_t> indices;
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::span<const index_t> row(index_t v) const {
    return {indices.data() + offsets[v], static_cast<std::size_t>(offsets[v + 1] - offsets[v])};
  }
};

// Vertex-vertex adjacency of a triangle soup in O(V + F): each undirected
// edge once per endpoint, duplicates removed, rows sorted. threads = 0: all cores.
Csr vertex_adjacency(std::span<const index_t> triangles, std::size_t num_vertices, int threads = 0);

// Edges and triangle adjacency of a triangle mesh.
// Edge e joins edge_vertices[2e] < edge_vertices[2e+1]. Side i of face f joins
// its corners i and (i+1)%3 and is edge face_edges[3f+i]. edge_faces[2e..2e+1]
// are the faces on it (-1 when missing: boundary). An edge with more than two
// faces (non-manifold) keeps its first two and is marked in `non_manifold`.
struct EdgeTopology {
  std::vector<index_t> edge_vertices;  // 2 per edge
  std::vector<index_t> face_edges;     // 3 per face
  std::vector<index_t> edge_faces;     // 2 per edge
  std::vector<unsigned char> non_manifold;  // 1 per edge
  std::vector<index_t> face_across;    // 3 per face: opposite_face(f, i), precomputed
  std::size_t num_edges() const { return edge_vertices.size() / 2; }
  // The face across side i of face f, or -1 (boundary; non-manifold edges count as boundary).
  index_t opposite_face(index_t f, int i) const { return face_across[3 * static_cast<std::size_t>(f) + i]; }
};
EdgeTopology edge_topology(const MeshView& mesh);

// Renumbering for memory locality. A ring walk touches the rows and positions
// of nearby vertices; when their numbers are far apart (scans, simplified or
// merged meshes) every step misses cache. Breadth-first order, component by
// component, gives neighbours nearby numbers. order[i] is the old number of
// new vertex i; rank is its inverse (rank[order[i]] = i).
std::vector<index_t> breadth_first_order(const Csr& adjacency);
std::vector<index_t> inverse_permutation(std::span<const index_t> order, int threads = 0);
// Row i of the result is row order[i] of `adjacency`, its entries mapped by rank.
Csr permuted_adjacency(const Csr& adjacency, std::span<const index_t> order, std::span<const index_t> rank,
                       int threads = 0);
// Mean |v - w| over the edges of about `samples` rows: how far apart neighbours are numbered.
double mean_index_gap(const Csr& adjacency, std::size_t samples = 4096);

// Area-weighted vertex normals (unnormalized sums of face cross products),
// 3 per vertex, of the mesh scaled by `scale` (the normals scale by its square).
// Used to orient jet normals consistently with the mesh.
std::vector<double> vertex_normals(const MeshView& mesh, double scale = 1);

// Signed volume of the mesh scaled by `scale` (positive when a closed mesh is
// oriented outward; the volume scales by its cube).
double signed_volume(const MeshView& mesh, double scale = 1);

// The power of 2 that brings the largest coordinate into [1, 2): products of
// coordinates times it neither overflow nor underflow, whatever the units, and
// lose nothing (a power of 2 is exact).
double unit_scale(std::span<const double> positions);

// Mean length of the edges, each counted once: of an adjacency (0 without
// edges), or of a mesh's triangles (std::invalid_argument without edges).
double mean_edge_length(const Csr& adjacency, std::span<const double> positions);
double mean_edge_length(const MeshView& mesh);

// Length of the bounding-box diagonal, the "model size".
double bounding_box_diagonal(std::span<const double> positions);

// Facts a caller checks before trusting a mesh; computed in O(V + F log F).
struct MeshDiagnostics {
  std::size_t isolated_vertices = 0;     // referenced by no face
  std::size_t non_manifold_edges = 0;    // shared by more than two faces
  std::size_t boundary_edges = 0;        // shared by exactly one face
  std::size_t degenerate_faces = 0;      // repeated vertex index
  bool closed() const { return boundary_edges == 0; }
};
MeshDiagnostics diagnose(const MeshView& mesh);

}  // namespace jetridge
