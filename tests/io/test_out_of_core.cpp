// Out of core (out_of_core.hpp): a binary PLY read part by part within a small
// memory limit gives the same CSV, byte for byte, as reading it whole; bad files
// and limits too small end in one line with no output.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/out_of_core.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/temp_dir.hpp"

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
