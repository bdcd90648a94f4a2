// jetridge/out_of_core.hpp — the jets of a mesh file larger than memory.
//
// The file (binary little-endian PLY) is read part by part: the vertices are cut
// into runs of consecutive numbers, the faces are sorted once into one temporary
// file per part (those touching its vertices), and each part is fitted with the
// halo of neighbouring parts its neighbourhoods need (parts.hpp), its rows written
// to the output in input order as soon as they are known. What the fit takes from
// the whole mesh is measured in passes over the parts first: the orientation
// (closed, signed volume), the mean edge length and, for the automatic scale,
// the samples' neighbourhoods gathered into one small mesh. The output is byte for
// byte that of read_mesh, estimate_mesh and write_quantities_csv.
#pragma once

#include <jetridge/differential_quantities.hpp>
#include <jetridge/ridges.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>

namespace jetridge {

struct OutOfCoreOptions {
  std::size_t memory = std::size_t{4} << 30;  // bytes the parts may take
  std::string temp_dir;                       // for the sorted faces ("": the system's)
  bool lenient = false;                       // ReadOptions::lenient
  std::size_t part_vertices = 0;              // vertices per part; 0: from the memory
};

struct OutOfCoreStats {
  std::size_t vertices = 0, faces = 0;
  int parts = 0;
  std::size_t part_vertices = 0;     // vertices per part (the last may have fewer)
  std::size_t largest_region = 0;    // vertices of the largest part with the parts its halo reaches
  int max_depth = 0;                 // deepest halo, in rings
  std::size_t temp_bytes = 0;        // the sorted faces on disk
};

// "4G", "512M", "64k", "1000000" (bytes; K, M, G, T powers of 1024). std::invalid_argument otherwise.
std::size_t parse_memory_size(const std::string& text);

// Jets at every vertex of `input` (binary little-endian PLY, faces fan-triangulated
// as read_surface does) into the quantities CSV `output`, with about
// options.memory bytes. Refused with a one-line InputError: a file that is not
// binary PLY, truncated, with bad indices, isolated vertices or non-manifold
// edges (unless lenient); std::runtime_error: a memory limit too small for one
// part with its halo. No output is left behind on failure. Returns the options used.
EstimateOptions curvature_out_of_core(const std::string& input, const std::string& output,
                                      const EstimateOptions& options, const OutOfCoreOptions& limits,
                                      OutOfCoreStats* stats = nullptr);

// A binary PLY mesh held by parts: the file's header read and its faces sorted
// into one temporary file per part (runs of consecutive vertex numbers) when
// made; estimate() fits the jets part by part, keeping the Monge forms in a
// temporary file, after which it hands parts with their halos and Monge forms to
// ridges_by_parts (RidgePartSource). Temporaries are removed with the object.
// Errors as curvature_out_of_core; a part whose halo the memory cannot hold
// while its ridges are traced: std::runtime_error.
class OutOfCoreMesh final : public RidgePartSource {
 public:
  // `ridges`: parts small enough for their ridges too (else for the jets only).
  OutOfCoreMesh(const std::string& input, const OutOfCoreOptions& limits, bool ridges = true);
  ~OutOfCoreMesh() override;
  OutOfCoreMesh(const OutOfCoreMesh&) = delete;
  OutOfCoreMesh& operator=(const OutOfCoreMesh&) = delete;

  // Each part's own positions and Monge forms, in input order; begin() before the
  // first part (again when the parts had to be cut smaller and the fit restarts).
  struct Rows {
    std::function<void()> begin;
    std::function<void(std::span<const double> positions, std::span<const MongeForm> monge)> append;
  };
  // The jets at every vertex as estimate_mesh_at_scale gives them on the whole
  // mesh (`scale`: what it measured); kept for load() when `keep`. Returns the options used.
  EstimateOptions estimate(const EstimateOptions& options, ScaleChoice* scale = nullptr, const Rows& rows = {},
                           bool keep = true);
  const FitTally& fit_tally() const;  // of the last estimate, for fit_warnings
  const OutOfCoreStats& stats() const;
  std::size_t num_vertices() const;

  int parts() const override;
  int part_of(index_t vertex) const override;
  std::size_t num_faces() const override;
  double model_size() const override;
  void load(int part, int depth, MeshPart& out, std::vector<MongeForm>& monge) override;
  void prepare(int depth) override;  // parts cut smaller when some with this halo exceed the memory

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace jetridge
