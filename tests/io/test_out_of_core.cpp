// Out of core (out_of_core.hpp): a binary PLY read part by part within a small
// memory limit gives the same CSV, byte for byte, as reading it whole; bad files
// and limits too small end in one line with no output.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/out_of_core.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "io/temp_dir.hpp"
#include "ridges/same_report.hpp"

using namespace jetridge;
using jetridge::testing::read_file;
using jetridge::testing::TempDir;

namespace {

void write_ply(const std::string& path, const TriMesh& m) {
  PlyMeshStream ply(path, m.num_vertices(), m.num_faces());
  for (std::size_t v = 0; v < m.num_vertices(); ++v) ply.vertex(&m.positions[3 * v]);
  for (std::size_t f = 0; f < m.num_faces(); ++f) ply.face(&m.triangles[3 * f]);
  ply.commit();
}

// What `jetridge curvature FILE -o OUT.csv` writes, in memory.
std::string in_memory(const TempDir& dir, const std::string& ply, const EstimateOptions& o) {
  const TriMesh m = read_mesh(ply);
  const std::string out = dir.path("whole.csv");
  write_quantities_csv(out, m.positions, estimate_mesh(m, o));
  return read_file(out);
}

OutOfCoreStats check_same(const TempDir& dir, const std::string& ply, const EstimateOptions& o, std::size_t memory) {
  const std::string whole = in_memory(dir, ply, o);
  OutOfCoreOptions limits;
  limits.memory = memory;
  limits.temp_dir = dir.path("");
  OutOfCoreStats st;
  const std::string out = dir.path("parts.csv");
  curvature_out_of_core(ply, out, o, limits, &st);
  EXPECT_TRUE(read_file(out) == whole) << ply << " with " << memory << " bytes, " << st.parts << " parts";
  return st;
}

EstimateOptions automatic() {
  EstimateOptions o;
  apply_radius_option("auto", o);
  return o;
}

}  // namespace

TEST(OutOfCore, SameCsvAsInMemoryWithManyParts) {
  TempDir dir;
  const HeightField bezier{HeightField::Kind::bezier44};
  // The default rings, 2 MB: about 20 parts.
  const std::string small = dir.path("b100.ply");
  write_ply(small, height_field_grid(bezier, 0, 1, 0, 1, 100, 100));
  EstimateOptions off;
  apply_radius_option("off", off);
  EXPECT_GE(check_same(dir, small, off, 2 << 20).parts, 10);
  // The automatic scale (its samples' neighbourhoods gathered first), a perturbed grid.
  const std::string wide = dir.path("b300.ply");
  write_ply(wide, height_field_grid(bezier, 0, 1, 0, 1, 300, 300, 0.5));
  EXPECT_GE(check_same(dir, wide, automatic(), 24 << 20).parts, 3);
  // A radius of 3 mean edges: deeper halos.
  EstimateOptions radius;
  apply_radius_option("3x", radius);
  EXPECT_GE(check_same(dir, wide, radius, 16 << 20).parts, 3);
  // Noise: the automatic scale picks a radius.
  TriMesh noisy = height_field_grid(bezier, 0, 1, 0, 1, 300, 300);
  perturb_along_normals(noisy, exact_normals(bezier, view(noisy)), 0.05);
  const std::string noisy_ply = dir.path("noisy.ply");
  write_ply(noisy_ply, noisy);
  EXPECT_GE(check_same(dir, noisy_ply, automatic(), 24 << 20).parts, 3);
}

TEST(OutOfCore, ClosedMeshOrientedOutwardAsInMemory) {
  TempDir dir;
  TriMesh m = torus_mesh(Torus(1, 0.4), 240, 60);
  // Faces turned inward: the whole mesh's volume is negative and every normal is flipped.
  for (std::size_t f = 0; f < m.num_faces(); ++f) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
  const std::string ply = dir.path("e.ply");
  write_ply(ply, m);
  EstimateOptions off;
  apply_radius_option("off", off);
  EXPECT_GE(check_same(dir, ply, off, 3 << 20).parts, 3);
}

TEST(OutOfCore, TruncatedFileAndTooLittleMemoryLeaveNoOutput) {
  TempDir dir;
  const std::string ply = dir.path("b.ply");
  write_ply(ply, height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 60, 60));
  const std::string bytes = read_file(ply);
  OutOfCoreOptions limits;
  limits.temp_dir = dir.path("");
  const std::string out = dir.path("q.csv");
  for (const std::size_t keep : {bytes.size() - 7, bytes.size() / 2, std::size_t{300}}) {
    const std::string cut = dir.write("cut.ply", bytes.substr(0, keep));
    try {
      curvature_out_of_core(cut, out, EstimateOptions{}, limits);
      ADD_FAILURE() << "a truncated file was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  limits.memory = 64 << 10;
  try {
    curvature_out_of_core(ply, out, EstimateOptions{}, limits);
    ADD_FAILURE() << "64 kB held a part";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("too small for one part"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  // Nothing but the inputs is left in the directory (no temporary faces).
  for (const std::string& name : dir.entries()) EXPECT_TRUE(name == "b.ply" || name == "cut.ply") << name;
  EXPECT_THROW(parse_memory_size("4Q"), std::invalid_argument);
  EXPECT_EQ(parse_memory_size("4G"), std::size_t{4} << 30);
  EXPECT_EQ(parse_memory_size("512k"), std::size_t{512} << 10);
}

namespace {

// What `jetridge ridges MESH` finds in memory: the jets at the automatic scale,
// the noise-aware options, the whole mesh's extract_ridges.
struct Whole {
  EstimateOptions fit;
  ScaleChoice scale;
  RidgeOptions ridges;
  RidgeReport report;
  std::vector<std::string> warnings;
};
Whole ridges_in_memory(const std::string& ply, const EstimateOptions& o) {
  Whole w;
  const TriMesh m = read_mesh(ply);
  const Csr adjacency = vertex_adjacency(m.triangles, m.num_vertices());
  std::vector<MongeForm> monge(m.num_vertices());
  w.fit = estimate_mesh_at_scale(view(m), adjacency, o, monge, &w.scale);
  w.warnings = fit_warnings(monge, w.fit, w.scale);
  w.ridges = noise_aware(RidgeOptions{}, w.scale, w.fit);
  w.report = extract_ridges(view(m), monge, w.ridges);
  return w;
}

// The same out of core with `parts` parts; returns the parts of each face (of its smallest vertex).
void check_ridges(const TempDir& dir, const std::string& ply, const std::string& name, const EstimateOptions& o,
                  std::size_t* lines_across_3_parts = nullptr, std::size_t* umbilics_across_parts = nullptr) {
  const Whole w = ridges_in_memory(ply, o);
  ASSERT_FALSE(w.report.lines.empty()) << name;
  ASSERT_EQ(w.ridges.umbilics, UmbilicMethod::thesis) << name;
  const TriMesh m = read_mesh(ply);
  for (const int parts : {1, 7, 64}) {
    const std::string what = name + ", " + std::to_string(parts) + " parts out of core";
    OutOfCoreOptions limits;
    limits.memory = std::size_t{1} << 30;
    limits.temp_dir = dir.path("");
    limits.part_vertices = (m.num_vertices() + parts - 1) / parts;
    OutOfCoreMesh mesh(ply, limits);
    ASSERT_EQ(mesh.parts(), parts) << what;
    ScaleChoice scale;
    const EstimateOptions used = mesh.estimate(o, &scale);
    EXPECT_TRUE(scale.mean_edge == w.scale.mean_edge && scale.noise == w.scale.noise && scale.radius == w.scale.radius &&
                scale.mean_points == w.scale.mean_points && scale.at_max == w.scale.at_max &&
                scale.negligible == w.scale.negligible && scale.gap_noise_q99 == w.scale.gap_noise_q99 &&
                scale.b_noise_median == w.scale.b_noise_median && scale.samples == w.scale.samples &&
                scale.curve.size() == w.scale.curve.size())
        << what << ": noise " << scale.noise << " vs " << w.scale.noise << ", samples " << scale.samples << " vs "
        << w.scale.samples;
    EXPECT_EQ(used.neighborhood.kind, w.fit.neighborhood.kind) << what;
    EXPECT_EQ(used.neighborhood.radius, w.fit.neighborhood.radius) << what;
    EXPECT_EQ(fit_warnings(mesh.fit_tally(), used, scale), w.warnings) << what;
    const RidgeOptions ro = noise_aware(RidgeOptions{}, scale, used);
    EXPECT_EQ(ro.umbilics, w.ridges.umbilics) << what;
    PartStats st;
    const RidgeReport r = ridges_by_parts(mesh, ro, &st);
    jetridge::testing::expect_same_report(r, w.report, what);
    EXPECT_EQ(r.model_size, w.report.model_size) << what;
    if (parts == 64 && lines_across_3_parts) {
      auto part_of_face = [&](index_t f) {
        return mesh.part_of(std::min({m.triangles[3 * f], m.triangles[3 * f + 1], m.triangles[3 * f + 2]}));
      };
      for (const RidgeLine& l : r.lines) {
        std::set<int> crossed;
        for (const index_t f : l.segment_faces) crossed.insert(part_of_face(f));
        *lines_across_3_parts += crossed.size() >= 3;
      }
      for (const Umbilic& u : r.umbilics) {
        std::set<int> crossed;
        for (const index_t f : u.patch) crossed.insert(part_of_face(f));
        *umbilics_across_parts += crossed.size() >= 2;
      }
    }
  }
}

}  // namespace

// jetridge ridges BIG.ply --memory: the umbilics, lines, turning and purple points
// of 1, 7 and 64 parts read from the file are those of the whole mesh in memory.
TEST(OutOfCore, RidgesSameAsInMemoryOnTheBezierGridAndAnEllipsoid) {
  TempDir dir;
  std::size_t across = 0, straddling = 0;
  const std::string bezier = dir.path("bezier.ply");
  write_ply(bezier, height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 100, 100));
  check_ridges(dir, bezier, "bezier", automatic(), &across, &straddling);
  const std::string ellipsoid = dir.path("ellipsoid.ply");
  write_ply(ellipsoid, ellipsoid_mesh(Ellipsoid(1, 0.8, 0.6), ellipsoid_frequency(5000)));
  check_ridges(dir, ellipsoid, "ellipsoid", automatic(), &across, &straddling);
  // A line through three parts or more comes out as one line; an umbilic whose
  // patch straddles parts is reported once (the same umbilics as the whole).
  EXPECT_GT(across, 0u);
  EXPECT_GT(straddling, 0u);
}

TEST(OutOfCore, RidgesSameAsInMemoryOnFandiskAndArmadillo) {
  TempDir dir;
  for (const char* name : {"fandisk", "armadillo"}) {
    const std::string off = jetridge::testing::cgal_mesh(dir, name);
    if (off.empty()) GTEST_SKIP() << "CGAL's data.tar.gz (libcgal-dev) not found";
    const std::string ply = dir.path(std::string(name) + ".ply");
    write_ply(ply, read_mesh(off));
    // The default neighbourhood: the automatic scale finds noise on these and picks the
    // regions method of umbilics, which needs the whole mesh.
    EstimateOptions o;
    apply_radius_option("off", o);
    check_ridges(dir, ply, name, o);
  }
}

TEST(OutOfCore, RidgesRefuseWhatTheyCannotHold) {
  TempDir dir;
  const std::string ply = dir.path("b.ply");
  write_ply(ply, height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 60, 60));
  OutOfCoreOptions limits;
  limits.temp_dir = dir.path("");
  {
    OutOfCoreMesh mesh(ply, limits);
    MeshPart part;
    std::vector<MongeForm> monge;
    EXPECT_THROW(mesh.load(0, 3, part, monge), std::logic_error);  // before the jets
    RidgeOptions regions;
    regions.umbilics = UmbilicMethod::regions;
    mesh.estimate(EstimateOptions{});
    EXPECT_THROW(ridges_by_parts(mesh, regions), std::invalid_argument);
    // The sorted faces and the Monge forms are unlinked as soon as open: nothing is
    // on disk under their names even while the mesh lives (nothing a kill could leave).
    for (const std::string& name : dir.entries()) EXPECT_EQ(name, "b.ply");
  }
  for (const std::string& name : dir.entries()) EXPECT_EQ(name, "b.ply");
}
