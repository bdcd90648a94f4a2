// jetridge/parts.hpp — a mesh cut into parts, each with the halo its computations need.
//
// A large mesh is processed part by part: the vertices are cut by a
// locality-preserving order (the Morton order of their positions, a Z-shaped
// space-filling curve) into parts of equal size, and each part is given the
// vertices and faces around it up to some depth (its halo), numbered locally in
// increasing global order. Everything a per-vertex or per-face computation reads
// is then the same in the part as in the whole mesh, as long as what it reaches
// stays among the part's complete vertices (those whose every face is in the
// part): the drivers (estimate_by_parts, ridges_by_parts) check that and deepen
// the halo when it does not hold, so their results are identical to the whole.
#pragma once

#include <jetridge/mesh.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace jetridge {

// part_of_vertex[v] in [0, parts): the Morton order of the positions (21 bits per
// axis of the bounding box; ties and non-finite positions by vertex number) cut
// into `parts` runs of equal length.
struct Partition {
  int parts = 1;
  std::vector<std::int32_t> part_of_vertex;
};
Partition morton_partition(std::span<const double> positions, int parts);

// Faces around each vertex (CSR, faces in increasing order).
Csr vertex_faces(std::span<const index_t> triangles, std::size_t num_vertices);

// One part with its halo: the vertices within `depth` rings of the part's own,
// and the faces around those within depth - 1 rings (so those are complete).
// Local numbers follow the global ones (vertices and faces sorted), so that
// adjacency rows, ring walks and tie-breaks come out in the same order.
struct MeshPart {
  int part = 0, depth = 0;
  std::vector<index_t> vertices;          // local -> global, increasing
  std::vector<index_t> faces;             // local -> global, increasing
  TriMesh mesh;                           // local numbering
  std::vector<index_t> owned;             // local numbers of the part's own vertices, increasing
  std::vector<unsigned char> complete;    // per local vertex: every face around it is in the part
  bool whole = false;                     // the halo holds whole components: deeper adds nothing
  std::size_t halo_vertices() const { return vertices.size() - owned.size(); }
};

// Builds parts one after another with scratch sized once for the whole mesh.
class PartBuilder {
 public:
  PartBuilder(const MeshView& mesh, const Csr& adjacency, const Csr& faces_of_vertex, const Partition& partition);
  MeshPart build(int part, int depth);

 private:
  MeshView mesh_;
  const Csr* adjacency_;
  const Csr* faces_of_vertex_;
  const Partition* partition_;
  std::vector<std::vector<index_t>> members_;  // global vertices of each part, increasing
  std::vector<std::int32_t> ring_;             // per global vertex: rings from the part, or -1
  std::vector<index_t> local_;                 // per global vertex: local number while a part is built
  std::vector<unsigned char> face_mark_;
};

// How a run by parts went (for reports and benchmarks).
struct PartStats {
  int parts = 0;
  int max_depth = 0;                 // deepest halo used, in rings
  std::size_t deepened = 0;          // parts whose halo had to be deepened
  std::size_t largest_part = 0;      // vertices of the largest part with its halo
  std::size_t halo_vertices = 0;     // summed over the parts
};

}  // namespace jetridge
