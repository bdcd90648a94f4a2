// The mesh cut into 1, 7 and 64 parts with halos gives what the whole mesh gives:
// the same Monge forms bit for bit, and the same umbilics, ridge lines, turning
// and purple points in the same order, on the Bézier grid, an ellipsoid (exact and
// noisy: the automatic scale and the regions), CGAL's fandisk and armadillo.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/parts.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include "io/temp_dir.hpp"
#include "ridges/same_report.hpp"

using namespace jetridge;
using jetridge::testing::cgal_mesh;
using jetridge::testing::expect_same_report;
using jetridge::testing::same_bits;

namespace {

// The CLI's pipeline (jetridge ridges MESH): the automatic scale, the noise-aware umbilics.
struct Run {
  std::vector<MongeForm> monge;
  RidgeOptions ridges;
  RidgeReport report;
  PartStats lines;
};

// parts = 0: the whole mesh (extract_ridges); else ridges_by_parts with that many parts.
Run run(const TriMesh& m, int parts) {
  Run r;
  EstimateOptions o;
  apply_radius_option("auto", o);
  o.parts = std::max(parts, 1);
  const Csr adjacency = vertex_adjacency(m.triangles, m.num_vertices());
  r.monge.resize(m.num_vertices());
  ScaleChoice scale;
  const EstimateOptions used = estimate_mesh_at_scale(view(m), adjacency, o, r.monge, &scale);
  r.ridges = noise_aware(RidgeOptions{}, scale, used);
  r.ridges.parts = std::max(parts, 1);
  r.report = parts > 0 ? ridges_by_parts(view(m), r.monge, r.ridges, &r.lines) : extract_ridges(view(m), r.monge, r.ridges);
  return r;
}

// The part of a face in a run by parts: that of its smallest vertex.
std::vector<int> face_parts(const TriMesh& m, int parts) {
  const Partition p = morton_partition(m.positions, parts);
  std::vector<int> out(m.num_faces());
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    out[f] = p.part_of_vertex[std::min({m.triangles[3 * f], m.triangles[3 * f + 1], m.triangles[3 * f + 2]})];
  return out;
}

struct Seen {
  std::size_t lines_across_3_parts = 0, umbilics_across_parts = 0;
};

// Returns the umbilic method the noise-aware pipeline chose.
UmbilicMethod check_mesh(const TriMesh& m, const std::string& name, Seen& seen) {
  const Run whole = run(m, 0);
  if (whole.report.lines.empty()) {
    ADD_FAILURE() << name << ": no ridge lines";
    return whole.ridges.umbilics;
  }
  for (const int parts : {1, 7, 64}) {
    const std::string what = name + ", " + std::to_string(parts) + " parts";
    const Run split = run(m, parts);
    if (split.monge.size() != whole.monge.size()) {
      ADD_FAILURE() << what << ": " << split.monge.size() << " Monge forms";
      continue;
    }
    EXPECT_EQ(std::memcmp(split.monge.data(), whole.monge.data(), whole.monge.size() * sizeof(MongeForm)), 0) << what;
    EXPECT_EQ(split.ridges.umbilics, whole.ridges.umbilics) << what;
    const RidgeReport& r = split.report;
    const PartStats& st = split.lines;
    expect_same_report(r, whole.report, what);
    EXPECT_EQ(st.parts, parts);
    if (parts == 1) {
      EXPECT_EQ(st.halo_vertices, 0u) << what;
    }
    if (parts == 64) {
      EXPECT_GT(st.halo_vertices, 0u) << what;
      const std::vector<int> owner = face_parts(m, parts);
      for (const RidgeLine& l : r.lines) {
        std::set<int> crossed;
        for (const index_t f : l.segment_faces) crossed.insert(owner[f]);
        seen.lines_across_3_parts += crossed.size() >= 3;
      }
      for (const Umbilic& u : r.umbilics) {
        std::set<int> crossed;
        for (const index_t f : u.patch) crossed.insert(owner[f]);
        seen.umbilics_across_parts += crossed.size() >= 2;
      }
    }
  }
  return whole.ridges.umbilics;
}

}  // namespace

TEST(RidgesByParts, SameAsTheWholeMeshOnTheBezierGridAndEllipsoids) {
  Seen seen;
  check_mesh(height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 100, 100), "bezier", seen);
  const Ellipsoid e(1, 0.8, 0.6);
  TriMesh ellipsoid = ellipsoid_mesh(e, ellipsoid_frequency(5000));
  check_mesh(ellipsoid, "ellipsoid", seen);
  // Faces turned inward: the whole mesh decides to flip every normal, the parts follow.
  TriMesh inward = ellipsoid;
  for (std::size_t f = 0; f < inward.num_faces(); ++f) std::swap(inward.triangles[3 * f + 1], inward.triangles[3 * f + 2]);
  check_mesh(inward, "ellipsoid with inward faces", seen);
  // Noise of 2% of an edge: the automatic scale's radius (deeper halos) and the regions.
  perturb_along_normals(ellipsoid, exact_normals(e, view(ellipsoid)), 0.02);
  EXPECT_EQ(check_mesh(ellipsoid, "noisy ellipsoid", seen), UmbilicMethod::regions);
  // Lines through three parts or more are one line each; umbilics whose patch
  // straddles parts are reported once (the counts and positions above).
  EXPECT_GT(seen.lines_across_3_parts, 0u);
  EXPECT_GT(seen.umbilics_across_parts, 0u);
}

TEST(RidgesByParts, SameAsTheWholeMeshOnFandiskAndArmadillo) {
  jetridge::testing::TempDir dir;
  Seen seen;
  for (const char* name : {"fandisk", "armadillo"}) {
    const std::string path = cgal_mesh(dir, name);
    if (path.empty()) GTEST_SKIP() << "CGAL's data.tar.gz (libcgal-dev) not found";
    check_mesh(read_mesh(path), name, seen);
  }
  EXPECT_GT(seen.lines_across_3_parts, 0u);
}

TEST(RidgesByParts, PartitionIsBalancedAndHalosHoldTheNeighbourhoods) {
  const TriMesh m = height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 60, 60);
  const Partition p = morton_partition(m.positions, 7);
  std::vector<std::size_t> size(7, 0);
  for (const int q : p.part_of_vertex) ++size[q];
  for (const std::size_t s : size) EXPECT_NEAR(static_cast<double>(s), static_cast<double>(m.num_vertices()) / 7, 1.0);
  const Csr adjacency = vertex_adjacency(m.triangles, m.num_vertices());
  const Csr faces = vertex_faces(m.triangles, m.num_vertices());
  PartBuilder builder(view(m), adjacency, faces, p);
  for (int q = 0; q < 7; ++q) {
    const MeshPart part = builder.build(q, 3);
    EXPECT_EQ(part.owned.size(), size[q]);
    EXPECT_TRUE(std::is_sorted(part.vertices.begin(), part.vertices.end()));
    EXPECT_TRUE(std::is_sorted(part.faces.begin(), part.faces.end()));
    // A complete vertex has every face of the whole mesh around it.
    for (std::size_t i = 0; i < part.vertices.size(); ++i) {
      std::size_t around = 0;
      for (std::size_t f = 0; f < part.faces.size(); ++f)
        for (int c = 0; c < 3; ++c) around += part.mesh.triangles[3 * f + c] == static_cast<index_t>(i);
      if (part.complete[i]) {
        EXPECT_EQ(around, faces.row(part.vertices[i]).size());
      }
    }
    for (const index_t v : part.owned) EXPECT_EQ(p.part_of_vertex[part.vertices[v]], q);
  }
  EXPECT_THROW(morton_partition(m.positions, 0), std::invalid_argument);
}
