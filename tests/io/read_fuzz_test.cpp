// Damaged versions of valid files (every truncation, random byte changes)
// must either read into a valid sample or give a one-line InputError: never
// a crash, a hang, another exception, or console output.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/bad_inputs.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using namespace jetridge::testing;

struct Seed {
  std::string filename, bytes;
};

std::vector<Seed> valid_files() {
  const std::string quad = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  std::string ply_bin = ply_binary_header(4, 2) + ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, 0, 0) +
                        ply_binary_vertex(1, 1, 0) + ply_binary_vertex(0, 1, 0) + ply_binary_triangle(0, 1, 2) +
                        ply_binary_triangle(0, 2, 3);
  return {
      {"m.off", "OFF\n4 2 0\n" + quad + "3 0 1 2\n3 0 2 3\n"},
      {"m.ply", ply_ascii_header(4, 2) + quad + "3 0 1 2\n3 0 2 3\n"},
      {"b.ply", ply_bin},
      {"m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"},
      {"b.stl", binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}}, 2)},
      {"a.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
                "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n"},
      {"c.xyz", "0 0 0 0 0 1\n1 0 0 0 0 1\n"},
  };
}

// Reads `bytes` as `filename`; checks the outcome is one of the two allowed ones.
void read_damaged(const TempDir& dir, const std::string& filename, const std::string& bytes, const std::string& what) {
  const std::string path = dir.write(filename, bytes);
  ::testing::internal::CaptureStderr();
  try {
    const SurfaceSample s = read_surface(path);
    const auto& positions = s.is_mesh ? s.mesh.positions : s.cloud.positions;
    ASSERT_FALSE(positions.empty()) << what;
    for (double x : positions) ASSERT_TRUE(std::isfinite(x)) << what;
    for (index_t v : s.mesh.triangles) ASSERT_TRUE(v >= 0 && std::size_t(v) < s.mesh.num_vertices()) << what;
    if (s.is_mesh) {
      EXPECT_EQ(s.diagnostics.non_manifold_edges, 0u) << what;
      EXPECT_EQ(s.diagnostics.isolated_vertices, 0u) << what;
    }
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << what << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << what << ": " << m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": unexpected exception " << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << what;
}

TEST(io_fuzz, EveryTruncation) {
  TempDir dir;
  for (const Seed& seed : valid_files())
    for (std::size_t n = 0; n < seed.bytes.size(); ++n)
      read_damaged(dir, seed.filename, seed.bytes.substr(0, n), seed.filename + " cut at " + std::to_string(n));
}

TEST(io_fuzz, RandomByteChanges) {
  TempDir dir;
  std::mt19937 gen(12345);
  for (const Seed& seed : valid_files())
    for (int trial = 0; trial < 300; ++trial) {
      std::string bytes = seed.bytes;
      const int changes = 1 + trial % 4;
      for (int c = 0; c < changes; ++c) {
        const std::size_t at = gen() % bytes.size();
        // Mostly characters that matter to the formats, sometimes any byte.
        static const std::string interesting = std::string("0123456789 -+.\neE#naif/\0\377", 25);
        bytes[at] = trial % 3 ? interesting[gen() % interesting.size()] : static_cast<char>(gen());
      }
      read_damaged(dir, seed.filename, bytes, seed.filename + " trial " + std::to_string(trial));
    }
}

TEST(io_fuzz, ValidSeedsReadCleanly) {
  TempDir dir;
  for (const Seed& seed : valid_files()) {
    const SurfaceSample s = read_surface(dir.write(seed.filename, seed.bytes));
    EXPECT_EQ(s.is_mesh ? s.mesh.num_vertices() : s.cloud.num_points(), seed.filename == "c.xyz" ? 2u : 4u)
        << seed.filename;
    if (s.is_mesh) {
      EXPECT_EQ(s.mesh.num_faces(), 2u) << seed.filename;
    }
  }
}

}  // namespace
}  // namespace jetridge
