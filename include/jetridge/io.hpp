// jetridge/io.hpp — reading meshes and point clouds, writing per-vertex results.
//
// OFF and XYZ are parsed here; OBJ, PLY (ascii/binary) and STL go through
// OpenMesh's readers. All deliver a polygon soup that jetridge validates itself.
// Every failure is an InputError whose what() is one line naming the file and
// the problem. Writers go to a temporary file renamed on success, so a failed
// run never leaves a half-written output.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/monge_form.hpp>

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReadOptions {
  // Accept isolated vertices and non-manifold edges (they are reported, and
  // isolated vertices get monge_flag::isolated) instead of refusing the file.
  bool lenient = false;
};

// What a file held: a mesh (faces present) or a point cloud (no faces).
struct SurfaceSample {
  bool is_mesh = false;
  TriMesh mesh;        // when is_mesh
  PointCloud cloud;    // when !is_mesh
  std::size_t polygons_triangulated = 0;  // faces with more than 3 corners, fan-triangulated
  MeshDiagnostics diagnostics;            // when is_mesh
};

// Reads by extension (.off .obj .ply .stl .xyz .pts .txt, case-insensitive).
// A file with vertices and no faces (OFF, PLY, OBJ) is a point cloud, with its
// vertex normals when every vertex has one. Polygons are fan-triangulated.
// Precision: OFF and .xyz keep full double precision; OpenMesh's readers (OBJ,
// PLY, STL) store coordinates as 32-bit floats, exact to float precision only.
// Refused (InputError): missing, empty or unreadable files, unknown extensions,
// malformed headers, fewer elements than the header promises, non-numeric or
// non-finite values, face indices out of range, faces with < 3 corners, zero
// vertices, and (unless lenient) non-manifold edges and isolated vertices.
SurfaceSample read_surface(const std::string& path, const ReadOptions& options = {});
// Convenience: the file must hold a mesh.
TriMesh read_mesh(const std::string& path, const ReadOptions& options = {});

// Writers (throw std::runtime_error on I/O failure, leaving no file behind;
// std::invalid_argument on inconsistent sizes or indices). Numbers are written
// as the shortest decimal that reads back as the same double (at most 17
// digits: exact round trip), NaN as "nan". Output is written in 1 MiB blocks.
void write_off(const std::string& path, const MeshView& mesh);
// CSV header: x,y,z,nx,ny,nz,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,b0,b1,b2,b3,c0,c1,c2,c3,c4,P1,P2,cond,flags
void write_quantities_csv(const std::string& path, std::span<const double> positions,
                          std::span<const MongeForm> quantities);
// Binary little-endian PLY: vertex x y z and the same properties as the CSV
// (float64, flags uint32), then sigma_min (float64) and degree (uint8) of the fit,
// plus the faces when `triangles` is not empty.
void write_quantities_ply(const std::string& path, std::span<const double> positions,
                          std::span<const index_t> triangles, std::span<const MongeForm> quantities);
// With `colors`, each vertex also gets (after degree) the float properties mean_curvature,
// gaussian_curvature, shape_index, curvedness, quality (the value coloured, MeshLab's vertex
// quality) and the uchar red green blue of that quantity's colour map (palette.hpp), so that
// MeshLab opens the mesh coloured and ParaView lists the scalars.
struct PlyColors {
  Quantity quantity = Quantity::mean;
  std::optional<ColorRange> range;  // default robust_range
};
void write_quantities_ply(const std::string& path, std::span<const double> positions,
                          std::span<const index_t> triangles, std::span<const MongeForm> quantities,
                          const PlyColors& colors);

// Streaming writers, for outputs larger than memory; atomic like the others (the
// file appears at commit(), complete, or not at all).
// A binary little-endian PLY mesh: float x y z per vertex, then the triangles.
class PlyMeshStream {
 public:
  PlyMeshStream(const std::string& path, std::size_t vertices, std::size_t faces);
  ~PlyMeshStream();
  void vertex(const double* xyz);
  void face(const index_t* abc);
  void commit();  // std::logic_error unless every vertex and face announced was written

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
// The quantities CSV of write_quantities_csv, rows appended in input order.
class QuantityCsvStream {
 public:
  explicit QuantityCsvStream(const std::string& path);
  ~QuantityCsvStream();
  void append(std::span<const double> positions, std::span<const MongeForm> quantities);
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A point cloud as XYZ text: "x y z" per point, or "x y z nx ny nz" when it has normals.
void write_xyz(const std::string& path, const PointCloud& cloud);

// Any bytes, atomically: the file appears only complete (std::runtime_error on failure).
void write_file_atomic(const std::string& path, std::string_view bytes);

// Removes the temporaries of every output still being written (async-signal-safe; what
// jetridge's SIGINT/SIGTERM/SIGHUP handler does before the process dies of the signal).
void remove_unfinished_outputs() noexcept;

namespace io_detail {
class AtomicFile;
}

// The outputs of one run, all or none: while an OutputSet is open on a thread,
// every file that jetridge's writers complete on that thread is kept as a
// finished (fsync'ed) temporary next to its target, and commit() renames them
// all into place at the end. A set destroyed without commit() (an exception, a
// later output that failed) removes them: none of the outputs appears, and files
// they would have replaced are left as they were. A set opened inside another
// joins it on commit(). The renames come last, in the order the files were written.
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  // Throws std::runtime_error if a rename fails (the files not yet renamed are removed).
  void commit();

 private:
  friend class io_detail::AtomicFile;
  struct Pending {
    std::string temp, target, path;
    int slot;
  };
  void add(std::string temp, std::string target, std::string path, int slot);
  OutputSet* outer_;
  std::vector<Pending> pending_;
};

// The CSV/PLY column names, in order.
std::span<const char* const> quantity_columns();

}  // namespace jetridge
