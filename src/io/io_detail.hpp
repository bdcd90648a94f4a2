// Internal pieces of the IO layer shared by its source files.
#pragma once

#include <jetridge/mesh.hpp>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge {
struct SurfaceSample;
struct ReadOptions;
}

namespace jetridge::io_detail {

// A problem with a file's content; read_surface prefixes it with the path
// and turns it into an InputError. Always one line.
struct Problem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a reader delivered, before any validation.
struct PolygonSoup {
  std::vector<double> positions;            // 3 per vertex
  std::vector<double> normals;              // 3 per vertex, meaningful where normal_set
  std::vector<unsigned char> normal_set;    // 1 per vertex
  std::vector<index_t> corners;             // all polygons' vertex indices, concatenated
  std::vector<std::size_t> polygon_end;     // polygon p is corners[end[p-1] .. end[p])
  std::size_t num_vertices() const { return positions.size() / 3; }
  std::size_t num_polygons() const { return polygon_end.size(); }
};

// Element counts a file's header promises (OFF, PLY) or its lines imply (OBJ, STL).
struct ExpectedCounts {
  std::optional<std::size_t> vertices;
  std::optional<std::size_t> faces;
};

// Structure checks run before OpenMesh sees the file, because OpenMesh's
// readers hang, read uninitialised memory or drop elements on bad input.
// They look at the layout only (counts, token shapes, sizes); OpenMesh parses PLY, OBJ, STL.
ExpectedCounts check_ply(std::string_view bytes);
ExpectedCounts check_obj(std::string_view bytes);
ExpectedCounts check_stl(std::string_view bytes);

// jetridge's own OFF reader (double coordinates, every line checked); `expected`
// receives the header's counts.
PolygonSoup read_off(std::string_view bytes, ExpectedCounts& expected);

// Runs OpenMesh's reader for the file's extension into a soup, silencing its
// console output. Throws Problem when OpenMesh refuses the file.
// `extension` is lower case without the dot.
PolygonSoup read_with_openmesh(const std::string& path, const std::string& extension);

// Validates a soup (counts against `expected`, finite coordinates, index
// ranges, manifoldness, isolated vertices) and turns it into a sample:
// a triangle mesh (polygons fan-triangulated) or, without faces, a cloud.
SurfaceSample build_sample(PolygonSoup&& soup, const ExpectedCounts& expected, const ReadOptions& options);

// Points of an .xyz/.pts/.txt file: "x y z" or "x y z nx ny nz" per line.
PointCloud parse_xyz(std::string_view bytes);

}  // namespace jetridge::io_detail
