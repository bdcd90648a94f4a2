// jetridge/neighborhood.hpp — collecting the N points a jet is fitted to (thesis §4.6.1).
//
// Mesh: rings of the CSR adjacency by breadth-first search. All points of the
// first k-1 rings are used and the complement is taken from the k-th ring
// (the points of the k-th ring nearest to the centre, so the patch stays round).
// Point cloud: the K nearest neighbours from a k-d tree.
#pragma once

#include <jetridge/mesh.hpp>

#include <cstring>
#include <memory>
#include <span>
#include <vector>

namespace jetridge {

// How many points to collect around a vertex.
struct NeighborhoodRule {
  enum class Kind {
    at_least,  // whole rings until strictly more than `count` points (thesis's experiments)
    exactly,   // exactly `count` points: k-1 whole rings + nearest of the k-th ring (§4.6.1)
    rings,     // exactly `rings` whole rings
    radius,    // the points within Euclidean distance `radius` of the centre that the mesh
               // connects to it inside that ball (a metric neighbourhood; at most `count` if > 0)
  };
  Kind kind = Kind::at_least;
  int count = 0;
  int rings = 0;
  double radius = 0;
};

// The order of the last ring's points under the `exactly` rule: the squared
// distance to the centre in single precision (non-negative floats order like
// their bits), then the label.
inline std::uint64_t ring_key(float squared_distance, index_t label) {
  std::uint32_t bits;
  std::memcpy(&bits, &squared_distance, sizeof bits);
  return (static_cast<std::uint64_t>(bits) << 32) | static_cast<std::uint32_t>(label);
}

// Per-thread scratch for ring collection: a visit stamp per vertex, so that
// no array is cleared or allocated per vertex.
class RingCollector {
 public:
  // `labels` (default: the vertex numbers) break ties between equally distant
  // points of the last ring; a renumbered copy passes the original numbers.
  explicit RingCollector(std::size_t num_vertices, std::span<const index_t> labels = {});
  // Appends the neighbourhood of v (v first) to `out` (cleared first).
  // Returns the number of whole rings visited. `max_rings` bounds the search.
  int collect(const Csr& adjacency, std::span<const double> positions, index_t v,
              const NeighborhoodRule& rule, std::vector<index_t>& out, int max_rings = 64);

 private:
  int collect_ball(const Csr& adjacency, std::span<const double> positions, index_t v, const NeighborhoodRule& rule,
                   std::vector<index_t>& out, int max_rings);
  std::vector<std::uint32_t> stamp_;
  std::uint32_t current_ = 0;
  std::vector<index_t> queue_;  // the rings found so far, one after another
  std::span<const index_t> labels_;
  std::vector<std::pair<std::uint64_t, index_t>> by_distance_;  // long rings: (key, vertex)
  std::vector<std::uint64_t> cand_;                             // short rings: keys
};

// The k nearest neighbours (the point itself first) of every query point of a cloud.
class PointCloudIndex {
 public:
  explicit PointCloudIndex(std::span<const double> positions);
  ~PointCloudIndex();
  PointCloudIndex(const PointCloudIndex&) = delete;
  PointCloudIndex& operator=(const PointCloudIndex&) = delete;
  // Fills out with the k nearest points to point i (i itself first); thread-safe.
  void knn(index_t i, int k, std::vector<index_t>& out, std::vector<double>& dist2) const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The thesis's rough normal for point clouds (§4.6.1): with q the nearest
// neighbour of p, the sample r minimizing the circum-radius of pqr; the normal
// of pqr (unit, unoriented). `neighbors` are indices, nearest first, excluding p.
// Returns false when no non-degenerate triangle exists.
bool rough_normal(std::span<const double> positions, index_t p, std::span<const index_t> neighbors,
                  double normal[3]);

}  // namespace jetridge
