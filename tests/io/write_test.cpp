// Writers: exact CSV/PLY content, round trips, and no half-written files.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

MongeForm sample_form(double seed) {
  MongeForm m;
  set_nan(m);
  for (int k = 0; k < 3; ++k) {
    m.origin[k] = seed + k;
    m.d1[k] = seed + 0.1 * k;
    m.d2[k] = seed - 0.2 * k;
    m.n[k] = 1.0 / (seed + 3 + k);
  }
  m.k1 = 0.1 + seed;  // not exactly representable: checks full precision
  m.k2 = -1e-300;
  for (int k = 0; k < 4; ++k) m.b[k] = seed * 1e10 + k;
  m.c[0] = nan;  // as when the degree is below 4
  m.c[1] = -0.0;
  m.c[2] = 1.0 / 3.0;
  m.c[3] = 123456789.123456789;
  m.c[4] = -nan;
  m.P1 = std::numeric_limits<double>::infinity();
  m.P2 = 2.5;
  m.condition = 1e17 / 3;
  m.sigma_min = seed * 0.125;
  m.degree = 4;
  m.flags = 16u | 4u;
  return m;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

// Same value, NaN equal to NaN, signed zeros distinguished.
void expect_same(double expected, double actual, const std::string& what) {
  if (std::isnan(expected)) {
    EXPECT_TRUE(std::isnan(actual)) << what;
  } else {
    EXPECT_EQ(expected, actual) << what;
    EXPECT_EQ(std::signbit(expected), std::signbit(actual)) << what;
  }
}

std::vector<double> expected_row(const double* p, const MongeForm& m) {
  return {p[0],    p[1],    p[2],    m.n[0],  m.n[1],  m.n[2],  m.k1,    m.k2,    m.d1[0], m.d1[1],
          m.d1[2], m.d2[0], m.d2[1], m.d2[2], m.b[0],  m.b[1],  m.b[2],  m.b[3],  m.c[0],  m.c[1],
          m.c[2],  m.c[3],  m.c[4],  m.P1,    m.P2,    m.condition};
}

TEST(io_write, ColumnsAreTheDocumentedOnes) {
  std::string joined;
  for (const char* c : quantity_columns()) joined += std::string(joined.empty() ? "" : ",") + c;
  EXPECT_EQ(joined, "x,y,z,nx,ny,nz,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,b0,b1,b2,b3,c0,c1,c2,c3,c4,P1,P2,cond,flags");
}

TEST(io_write, CsvRoundTripsEveryValueExactly) {
  TempDir dir;
  const std::vector<double> positions = {0.1, 0.2, 0.3, -1e-310, 1e300, 7};
  std::vector<MongeForm> q = {sample_form(0.7), sample_form(-2.0)};
  q[1].flags = 0xffffffffu;
  const std::string path = dir.path("q.csv");
  write_quantities_csv(path, positions, q);

  const auto lines = split(testing::read_file(path), '\n');
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "x,y,z,nx,ny,nz,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,b0,b1,b2,b3,c0,c1,c2,c3,c4,P1,P2,cond,flags");
  for (std::size_t v = 0; v < 2; ++v) {
    const auto cells = split(lines[v + 1], ',');
    ASSERT_EQ(cells.size(), 27u);
    const auto expected = expected_row(&positions[3 * v], q[v]);
    for (std::size_t i = 0; i < 26; ++i) expect_same(expected[i], std::strtod(cells[i].c_str(), nullptr), cells[i]);
    EXPECT_EQ(cells[18], "nan");  // c0, NaN
    EXPECT_EQ(cells[22], "nan");  // c4, a negative NaN: still "nan"
    EXPECT_EQ(cells[23], "inf");
    EXPECT_EQ(std::stoul(cells[26]), q[v].flags);
  }
  EXPECT_EQ(split(lines[1], ',')[26], "20");
  EXPECT_EQ(split(lines[2], ',')[26], "4294967295");
  EXPECT_EQ(split(lines[1], ',')[0], "0.1");  // the shortest text that reads back exactly
}

TEST(io_write, CsvRejectsMismatchedSizesAndLeavesNothing) {
  TempDir dir;
  const std::vector<double> positions = {0, 0, 0};
  const std::vector<MongeForm> q = {sample_form(1), sample_form(2)};
  EXPECT_THROW(write_quantities_csv(dir.path("q.csv"), positions, q), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

// Reads our binary PLY back byte by byte (OpenMesh would round to float).
struct PlyBody {
  std::string header;
  std::string body;
};
PlyBody split_ply(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  return {bytes.substr(0, end + 11), bytes.substr(end + 11)};
}

TEST(io_write, PlyHasTheDocumentedLayoutAndExactValues) {
  TempDir dir;
  const std::vector<double> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.5};
  const std::vector<index_t> triangles = {0, 1, 2, 1, 3, 2};
  std::vector<MongeForm> q = {sample_form(1), sample_form(2), sample_form(3), sample_form(4)};
  q[3].flags = 0x80000001u;
  const std::string path = dir.path("q.ply");
  write_quantities_ply(path, positions, triangles, q);

  const PlyBody ply = split_ply(testing::read_file(path));
  EXPECT_EQ(ply.header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.header.find("element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                            "property double nx\n"),
            std::string::npos);
  EXPECT_NE(ply.header.find("property double cond\nproperty uint flags\nproperty double sigma_min\nproperty uchar degree\nelement face 2\n"
                            "property list uchar int vertex_indices\nend_header\n"),
            std::string::npos);
  constexpr std::size_t stride = 26 * 8 + 4 + 8 + 1;  // doubles, flags, sigma_min, degree
  ASSERT_EQ(ply.body.size(), 4 * stride + 2 * 13);
  for (std::size_t v = 0; v < 4; ++v) {
    const auto expected = expected_row(&positions[3 * v], q[v]);
    for (std::size_t i = 0; i < 26; ++i) {
      double x;
      std::memcpy(&x, ply.body.data() + v * stride + 8 * i, 8);
      expect_same(expected[i], x, "vertex " + std::to_string(v) + " column " + std::to_string(i));
    }
    std::uint32_t flags;
    std::memcpy(&flags, ply.body.data() + v * stride + 26 * 8, 4);
    EXPECT_EQ(flags, q[v].flags);
    double sigma;
    std::memcpy(&sigma, ply.body.data() + v * stride + 26 * 8 + 4, 8);
    expect_same(q[v].sigma_min, sigma, "sigma_min");
    EXPECT_EQ(static_cast<int>(static_cast<unsigned char>(ply.body[v * stride + 26 * 8 + 12])), q[v].degree);
  }
  const char* face = ply.body.data() + 4 * stride + 13;
  std::int32_t idx[3];
  std::memcpy(idx, face + 1, 12);
  EXPECT_EQ(face[0], 3);
  EXPECT_EQ(idx[0], 1);
  EXPECT_EQ(idx[1], 3);
  EXPECT_EQ(idx[2], 2);
}

TEST(io_write, PlyReadsBackThroughOpenMesh) {
  TempDir dir;
  const std::vector<double> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.5};
  const std::vector<index_t> triangles = {0, 1, 2, 1, 3, 2};
  const std::vector<MongeForm> q(4, sample_form(1));
  write_quantities_ply(dir.path("q.ply"), positions, triangles, q);
  const SurfaceSample s = read_surface(dir.path("q.ply"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.positions, positions);
  EXPECT_EQ(s.mesh.triangles, triangles);
}

TEST(io_write, PlyWithoutTrianglesIsAPointCloud) {
  TempDir dir;
  const std::vector<double> positions = {1, 2, 3, 4, 5, 6};
  const std::vector<MongeForm> q(2, sample_form(1));
  write_quantities_ply(dir.path("q.ply"), positions, {}, q);
  EXPECT_EQ(testing::read_file(dir.path("q.ply")).find("element face"), std::string::npos);
  const SurfaceSample s = read_surface(dir.path("q.ply"));
  EXPECT_FALSE(s.is_mesh);
  EXPECT_EQ(s.cloud.positions, positions);
  // nx ny nz are the Monge normals, so the cloud has normals.
  ASSERT_TRUE(s.cloud.has_normals());
  EXPECT_EQ(s.cloud.normals[2], static_cast<float>(q[0].n[2]));
}

TEST(io_write, PlyRejectsBadTriangleIndex) {
  TempDir dir;
  const std::vector<double> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<MongeForm> q(3, sample_form(1));
  const std::vector<index_t> bad = {0, 1, 3};
  EXPECT_THROW(write_quantities_ply(dir.path("q.ply"), positions, bad, q), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(io_write, OffRoundTrip) {
  TempDir dir;
  const TriMesh m{{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.25}, {0, 1, 2, 0, 2, 3}};
  write_off(dir.path("m.off"), view(m));
  EXPECT_EQ(testing::read_file(dir.path("m.off")),
            "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0.25\n3 0 1 2\n3 0 2 3\n");
  const TriMesh back = read_mesh(dir.path("m.off"));
  EXPECT_EQ(back.positions, m.positions);
  EXPECT_EQ(back.triangles, m.triangles);
}

TEST(io_write, OffWritesFullPrecision) {
  // Shortest round-trip text, and the OFF reader (doubles) gets every bit back.
  TempDir dir;
  const TriMesh m{{0.1, 1.0 / 3, -2e-20, std::nextafter(1.0, 2.0), 1e300, -5e-324, 0, 1, 0}, {0, 1, 2}};
  write_off(dir.path("p.off"), view(m));
  EXPECT_EQ(testing::read_file(dir.path("p.off")),
            "OFF\n3 1 0\n0.1 0.3333333333333333 -2e-20\n1.0000000000000002 1e+300 -5e-324\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(read_mesh(dir.path("p.off")).positions, m.positions);
}

TEST(io_write, NonexistentDirectoryThrowsAndLeavesNothing) {
  TempDir dir;
  const std::string missing = dir.path("no/such/dir");
  const std::vector<double> positions = {0, 0, 0};
  const std::vector<MongeForm> q = {sample_form(1)};
  EXPECT_THROW(write_quantities_csv(missing + "/q.csv", positions, q), std::runtime_error);
  EXPECT_THROW(write_quantities_ply(missing + "/q.ply", positions, {}, q), std::runtime_error);
  EXPECT_THROW(write_off(missing + "/m.off", MeshView{positions, {}}), std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(io_write, FailedRenameRemovesTheTemporary) {
  // The target is a directory: writing succeeds, the final rename fails.
  TempDir dir;
  std::filesystem::create_directories(dir.path("out.csv/inner"));
  const std::vector<double> positions = {0, 0, 0};
  const std::vector<MongeForm> q = {sample_form(1)};
  EXPECT_THROW(write_quantities_csv(dir.path("out.csv"), positions, q), std::runtime_error);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
  EXPECT_TRUE(std::filesystem::is_directory(dir.path("out.csv/inner")));
}

TEST(io_write, OverwritesAnExistingFileWhole) {
  TempDir dir;
  dir.write("m.off", std::string(10000, 'x'));
  const TriMesh m{{1, 2, 3}, {}};
  write_off(dir.path("m.off"), view(m));
  EXPECT_EQ(testing::read_file(dir.path("m.off")), "OFF\n1 0 0\n1 2 3\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.off"});
}

TEST(io_write, LargeOutputIsComplete) {
  // More than one write chunk.
  TempDir dir;
  const std::size_t n = 20000;
  std::vector<double> positions(3 * n);
  for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = 0.001 * i;
  const std::vector<MongeForm> q(n, sample_form(1));
  write_quantities_csv(dir.path("q.csv"), positions, q);
  const auto lines = split(testing::read_file(dir.path("q.csv")), '\n');
  ASSERT_EQ(lines.size(), n + 1);
  EXPECT_EQ(std::strtod(split(lines.back(), ',')[2].c_str(), nullptr), positions.back());
  write_quantities_ply(dir.path("q.ply"), positions, {}, q);
  EXPECT_EQ(split_ply(testing::read_file(dir.path("q.ply"))).body.size(), n * (26 * 8 + 4 + 8 + 1));
}

}  // namespace
}  // namespace jetridge
