// jetridge/ridge_io.hpp — writing ridge lines and umbilics: polylines (VTK, OBJ, PLY) and the JSON report.
//
// Every ridge line is cut into runs of segments of one type (a whole line unless
// it is mixed), so that each run has one colour class:
//   blue elliptic = blue, blue hyperbolic = green, red elliptic = red, red hyperbolic = yellow.
// A run is one polyline of the VTK and OBJ files; PLY files hold the segments as
// edges. Runs do not share points: a turning point is written once per run it ends.
// Umbilics are points of their own (VTK vertices, OBJ points, PLY vertices with
// umbilic >= 0). Writers go to a temporary file renamed on success (io.hpp).
#pragma once

#include <jetridge/differential_quantities.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/ridges.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace jetridge {

// ---------------------------------------------------------------- colour classes
// Rgb8 and the colours themselves: palette.hpp.
// 0 blue elliptic, 1 blue hyperbolic, 2 red elliptic, 3 red hyperbolic.
inline int ridge_class(RidgeColor c, RidgeType segment_type) {
  return 2 * static_cast<int>(c) + (segment_type == RidgeType::hyperbolic ? 1 : 0);
}
const char* ridge_class_name(int ridge_class);  // "blue elliptic", "blue hyperbolic", ...
Rgb8 ridge_class_rgb(int ridge_class);           // blue, green, red, yellow
Rgb8 umbilic_rgb(UmbilicKind kind);              // lemon, monstar, star markers

// ---------------------------------------------------------------- segments of a line
// Segment i joins points i and (i + 1) % n. A closed line has n segments when its
// last point differs from its first, n - 1 when it repeats it; an open line n - 1.
std::size_t ridge_segment_count(const RidgeLine& line);
// segment_types[i] when given, else the line's type (elliptic for a mixed line without them).
RidgeType ridge_segment_type(const RidgeLine& line, std::size_t segment);

// Maximal runs of consecutive segments of one type: points first .. first + count - 1 of the
// line; on a closed line, indices are taken modulo its number of segments (the run wraps
// around; a closed line of one type is one run from point 0 back to point 0).
struct RidgeRun {
  std::size_t line = 0;
  std::size_t first = 0, count = 0;  // points; count = segments + 1
  RidgeType type = RidgeType::elliptic;
};
std::vector<RidgeRun> ridge_runs(const RidgeReport& report);

// ---------------------------------------------------------------- polyline files
enum class RidgeFormat { vtk, obj, ply };
// By extension (.vtk .obj .ply, case-insensitive); std::invalid_argument (one line) otherwise.
RidgeFormat ridge_format_of(const std::string& path);

struct RidgeFileOptions {
  bool binary = false;  // VTK (big-endian) and PLY (little-endian); OBJ is always text
};

// VTK legacy polydata: POINTS (double), VERTICES (one per umbilic), LINES (one polyline per
// run), CELL_DATA over the vertices then the lines: rgb (uchar x3), class (0-3 ridges, -1
// umbilics), color (0 blue, 1 red, -1), type (of the run: 0 elliptic, 1 hyperbolic; -1),
// line_type (of the whole line, 2 mixed; -1), line_id (-1 for umbilics), umbilic_id (-1 for
// lines), length, strength, sharpness (of the whole line, 0 for umbilics),
// umbilic_index (+-0.5, 0), umbilic_kind (0 lemon, 1 monstar, 2 star, -1).
void write_ridges_vtk(const std::string& path, const RidgeReport& report, bool binary = false);
// OBJ: "v x y z r g b" (colours in [0, 1]), one "l" polyline per run and one "p" point per
// umbilic, each preceded by a comment naming its class, line, strength and sharpness.
void write_ridges_obj(const std::string& path, const RidgeReport& report);
// PLY: vertex x y z (double), red green blue (uchar), umbilic (char: -1 ridge point, else the
// kind), umbilic_index (float); edge vertex1 vertex2 (int), red green blue (uchar), line (int),
// class, color, type (uchar), strength, sharpness (double). Umbilics are the last vertices.
void write_ridges_ply(const std::string& path, const RidgeReport& report, bool binary = false);
// By extension.
void write_ridges(const std::string& path, const RidgeReport& report, const RidgeFileOptions& options = {});

// ---------------------------------------------------------------- JSON report
// What produced a report, written beside it.
struct RidgeRunInfo {
  std::string input;
  std::size_t vertices = 0, faces = 0;
  EstimateOptions fit;
  ScaleChoice scale;                  // what the automatic scale measured (samples == 0: not run)
  std::vector<std::string> warnings;  // of the fit (fit_warnings); the report's own follow
  RidgeOptions ridges;
  // Stages outside extract_ridges (read, jets, write, render): written before the report's own.
  std::vector<std::pair<std::string, double>> timings_s_before, timings_s_after;
  // A point cloud's reconstructed surface (reconstruct.hpp), written as the object
  // "point_cloud_surface" when not empty: points, points_used, faces, boundary_edges, ...
  std::vector<std::pair<std::string, double>> point_cloud_surface;
};

// The report as JSON text: input, vertices, faces, model_size, odd_triangles, counts,
// umbilics [{id, position, index, type, ridges, symmetric, triangle, k1_minus_k2, patch_size}],
// ridge_lines [{id, color, type, class, points, num_points, closed, crest, umbilics, length,
// strength, sharpness, segment_types (mixed lines)}], purple_points, turning_points,
// timings_s {stage: seconds, ..., total}, options.
std::string ridge_report_json(const RidgeReport& report, const RidgeRunInfo& info);
void write_ridge_report(const std::string& path, const RidgeReport& report, const RidgeRunInfo& info);

}  // namespace jetridge
