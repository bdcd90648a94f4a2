// A coarse copy of a large mesh for the viewer's first frame and for drawing while the view
// moves (as ParaView's level of detail does): software WebGL draws a 1M-vertex mesh in seconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace jetridge::view_detail {

struct CoarseMesh {
  std::vector<std::uint32_t> vertices;   // mesh vertices kept, increasing
  std::vector<std::uint32_t> triangles;  // 3 per triangle, indices into `vertices`, orientation kept
};

// About `target` triangles (at most that many) on the vertices of the mesh, by meshoptimizer's
// clustering simplifier. `positions`: 3 floats per vertex; `triangles`: 3 indices each.
CoarseMesh coarse_mesh(std::span<const float> positions, std::span<const std::uint32_t> triangles, std::size_t target);

}  // namespace jetridge::view_detail
