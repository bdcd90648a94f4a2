// Validation of what a reader delivered, and triangulation into a TriMesh.
#include <jetridge/io.hpp>

#include "io_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace jetridge::io_detail {

namespace {

std::string str(std::size_t n) { return std::to_string(n); }

void check_counts(const PolygonSoup& soup, const ExpectedCounts& expected) {
  // OpenMesh may stop early without reporting failure; the header is the reference.
  if (expected.vertices && *expected.vertices != soup.num_vertices())
    throw Problem("the file promises " + str(*expected.vertices) + " vertices but " +
                  str(soup.num_vertices()) + " were read");
  if (expected.faces && *expected.faces != soup.num_polygons())
    throw Problem("the file promises " + str(*expected.faces) + " faces but " +
                  str(soup.num_polygons()) + " were read");
}

void check_finite(const std::vector<double>& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Problem("vertex " + str(i / 3) + " has a non-finite " + what + " (" +
                    (std::isnan(values[i]) ? "nan" : "inf") + ")");
}

// Fan triangulation; every index is checked against the vertex count first.
// Takes the corners when every polygon is a triangle.
std::size_t triangulate(PolygonSoup& soup, std::vector<index_t>& triangles) {
  const auto nv = static_cast<long long>(soup.num_vertices());
  std::size_t begin = 0, triangulated = 0;
  for (std::size_t f = 0; f < soup.num_polygons(); ++f) {
    const std::size_t end = soup.polygon_end[f];
    if (end - begin < 3) throw Problem("face " + str(f) + " has " + str(end - begin) + " corners, at least 3 needed");
    for (std::size_t c = begin; c < end; ++c)
      if (soup.corners[c] < 0 || soup.corners[c] >= nv)
        throw Problem("face " + str(f) + " refers to vertex " + std::to_string(soup.corners[c]) +
                      ", out of range (the file has " + str(soup.num_vertices()) + " vertices, indices 0.." +
                      std::to_string(nv - 1) + ")");
    triangulated += (end - begin > 3);
    begin = end;
  }
  if (triangulated == 0) {  // all triangles already: the corners are the triangle list
    triangles = std::move(soup.corners);
    return 0;
  }
  triangles.reserve(3 * (soup.corners.size() - 2 * soup.num_polygons()));
  begin = 0;
  for (std::size_t f = 0; f < soup.num_polygons(); ++f) {
    const std::size_t end = soup.polygon_end[f];
    for (std::size_t c = begin + 1; c + 1 < end; ++c)
      triangles.insert(triangles.end(), {soup.corners[begin], soup.corners[c], soup.corners[c + 1]});
    begin = end;
  }
  return triangulated;
}

// An example of an edge in more than two triangles, for the error message.
std::string overshared_edge_example(std::span<const index_t> triangles) {
  std::vector<std::uint64_t> edges;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
    for (int c = 0; c < 3; ++c) {
      auto a = static_cast<std::uint32_t>(triangles[t + c]), b = static_cast<std::uint32_t>(triangles[t + (c + 1) % 3]);
      if (a != b) edges.push_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i > 2)
      return "edge " + str(edges[i] >> 32) + "-" + str(edges[i] & 0xffffffffu) + " is in " + str(j - i) + " faces";
    i = j;
  }
  return "";
}

// The first triangle with a repeated vertex, as "triangle 0 1 1".
std::string degenerate_face_example(std::span<const index_t> t) {
  for (std::size_t i = 0; i + 2 < t.size(); i += 3)
    if (t[i] == t[i + 1] || t[i + 1] == t[i + 2] || t[i] == t[i + 2])
      return "triangle " + str(t[i]) + " " + str(t[i + 1]) + " " + str(t[i + 2]);
  return "";
}

std::size_t first_isolated_vertex(const TriMesh& mesh) {
  std::vector<unsigned char> used(mesh.num_vertices(), 0);
  for (index_t v : mesh.triangles) used[v] = 1;
  return static_cast<std::size_t>(std::find(used.begin(), used.end(), 0) - used.begin());
}

}  // namespace

SurfaceSample build_sample(PolygonSoup&& soup, const ExpectedCounts& expected, const ReadOptions& options) {
  check_counts(soup, expected);
  if (soup.num_vertices() == 0) throw Problem("no vertices (zero vertices in the file)");
  check_finite(soup.positions, "coordinate");

  SurfaceSample sample;
  if (soup.num_polygons() == 0) {
    sample.cloud.positions = std::move(soup.positions);
    // Normals only if every point has one.
    if (std::all_of(soup.normal_set.begin(), soup.normal_set.end(), [](unsigned char s) { return s != 0; })) {
      check_finite(soup.normals, "normal");
      sample.cloud.normals = std::move(soup.normals);
    }
    return sample;
  }

  sample.is_mesh = true;
  sample.polygons_triangulated = triangulate(soup, sample.mesh.triangles);
  sample.mesh.positions = std::move(soup.positions);
  sample.diagnostics = diagnose(view(sample.mesh));
  if (options.lenient) return sample;
  // First: a face with a repeated vertex also counts its one edge twice, which would read as non-manifold.
  if (sample.diagnostics.degenerate_faces > 0)
    throw Problem(str(sample.diagnostics.degenerate_faces) + " degenerate face(s) with a repeated vertex, e.g. " +
                  degenerate_face_example(sample.mesh.triangles) + ": a face needs 3 distinct vertices");
  if (sample.diagnostics.non_manifold_edges > 0)
    throw Problem(str(sample.diagnostics.non_manifold_edges) + " non-manifold edge(s): " +
                  overshared_edge_example(sample.mesh.triangles) + " (accepted in lenient mode)");
  if (sample.diagnostics.isolated_vertices > 0)
    throw Problem(str(sample.diagnostics.isolated_vertices) + " isolated vertex(es) in no face, e.g. vertex " +
                  str(first_isolated_vertex(sample.mesh)) + " (accepted in lenient mode)");
  return sample;
}

}  // namespace jetridge::io_detail
