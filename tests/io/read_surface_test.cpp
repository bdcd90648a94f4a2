// Reading well-formed meshes and point clouds in every supported format.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include "io/bad_inputs.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;

// OpenMesh's readers (PLY, OBJ, STL) store coordinates in single precision.
double as_float(double x) { return static_cast<float>(x); }

std::vector<index_t> tri(std::initializer_list<index_t> v) { return v; }

TEST(io_read, OffTriangle) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("t.off", "OFF\n3 1 0\n0.5 0 0\n1 2 0\n0 1 -3\n3 0 1 2\n"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.positions, (std::vector<double>{0.5, 0, 0, 1, 2, 0, 0, 1, -3}));
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2}));
  EXPECT_EQ(s.polygons_triangulated, 0u);
  EXPECT_EQ(s.diagnostics.boundary_edges, 3u);
}

TEST(io_read, OffCommentsBlankLinesCrlfAndCountsOnMagicLine) {
  // OpenMesh's OFF reader cannot skip these itself; read_surface cleans them out.
  TempDir dir;
  const SurfaceSample s = read_surface(
      dir.write("c.off", "OFF 3 1 0 # counts here\r\n# a comment\r\n\r\n0 0 0\r\n1 0 0 # x\r\n\r\n0 1 0\r\n# faces\r\n3 0 2 1\r\n"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(s.mesh.triangles, tri({0, 2, 1}));
}

TEST(io_read, OffColoursAndTexcoordsAreSkipped) {
  // Plain OFF with face colours (OpenMesh alone would shift the second face),
  // and STCNOFF with vertex colours and texture coordinates.
  TempDir dir;
  const SurfaceSample a = read_surface(
      dir.write("a.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 0.5 0.5 0.5 1\n"));
  EXPECT_EQ(a.mesh.triangles, tri({0, 1, 2, 0, 2, 3}));
  const SurfaceSample b = read_surface(dir.write(
      "b.off", "STCNOFF\n3 1 0\n0 0 0 0 0 1 255 0 0 0.1 0.2\n1 0 0 0 0 1 0 255 0 0.5 0.5\n0 1 0 0 0 1 7 0 1\n3 0 1 2 1\n"));
  EXPECT_EQ(b.mesh.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(b.mesh.triangles, tri({0, 1, 2}));
}

TEST(io_read, UpperCaseExtension) {
  TempDir dir;
  EXPECT_EQ(read_surface(dir.write("T.OFF", testing::one_triangle_off)).mesh.num_faces(), 1u);
}

TEST(io_read, QuadIsFanTriangulated) {
  TempDir dir;
  const SurfaceSample s =
      read_surface(dir.write("q.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n"));
  EXPECT_EQ(s.polygons_triangulated, 1u);
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2, 0, 2, 3, 1, 4, 2}));
  EXPECT_EQ(s.diagnostics.non_manifold_edges, 0u);
}

TEST(io_read, OffWithoutFacesIsPointCloud) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("p.off", "OFF\n2 0 0\n1 2 3\n4 5 6\n"));
  EXPECT_FALSE(s.is_mesh);
  EXPECT_EQ(s.cloud.positions, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_FALSE(s.cloud.has_normals());
}

TEST(io_read, NoffPointCloudKeepsNormals) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("p.off", "NOFF\n2 0 0\n1 2 3 0 0 1\n4 5 6 0 1 0\n"));
  ASSERT_FALSE(s.is_mesh);
  ASSERT_TRUE(s.cloud.has_normals());
  EXPECT_EQ(s.cloud.normals, (std::vector<double>{0, 0, 1, 0, 1, 0}));
}

TEST(io_read, PlyAsciiMesh) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("m.ply", "ply\nformat ascii 1.0\ncomment ignored" + testing::ply_ascii_header(4, 2).substr(20) +
                                                              "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(s.diagnostics.boundary_edges, 4u);
}

TEST(io_read, PlyBinaryMeshWithQuad) {
  TempDir dir;
  using namespace testing;
  const std::string body = ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, 0, 0) + ply_binary_vertex(1, 1, 0) +
                           ply_binary_vertex(0, 1, 0) + std::string(1, '\4') + le_bytes<std::int32_t>(0) +
                           le_bytes<std::int32_t>(1) + le_bytes<std::int32_t>(2) + le_bytes<std::int32_t>(3);
  const SurfaceSample s = read_surface(dir.write("m.ply", ply_binary_header(4, 1) + body));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.polygons_triangulated, 1u);
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(s.mesh.positions[6], 1.0);
}

TEST(io_read, PlyPointCloudWithNormals) {
  TempDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
      "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
  const SurfaceSample s = read_surface(dir.write("c.ply", header + "1 2 3 0 0 1\n4 5 6 1 0 0\n"));
  ASSERT_FALSE(s.is_mesh);
  EXPECT_EQ(s.cloud.positions, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  ASSERT_TRUE(s.cloud.has_normals());
  EXPECT_EQ(s.cloud.normals, (std::vector<double>{0, 0, 1, 1, 0, 0}));
}

TEST(io_read, ObjWithSlashesAndRelativeIndices) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write(
      "m.obj", "# cube corner\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf -4 -2 -1\n"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2, 0, 2, 3}));
}

TEST(io_read, ObjVerticesOnlyIsPointCloud) {
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("c.obj", "v 1 2 3\nv 4 5 6\nv 7 8 9\n"));
  EXPECT_FALSE(s.is_mesh);
  EXPECT_EQ(s.cloud.num_points(), 3u);
}

TEST(io_read, ObjExtrasIgnoredAndRepeatedCornerFaceDropped) {
  // OpenMesh drops a face with a repeated corner; that is accepted (it is degenerate).
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write(
      "m.obj", "mtllib absent.mtl\no thing\ng group\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ns 1\n"
               "f 1 2 3\nf 2 4 3\nf 1 1 2\nl 1 2\n"));
  EXPECT_EQ(s.mesh.triangles, tri({0, 1, 2, 1, 3, 2}));
}

TEST(io_read, StlAsciiMergesSharedCorners) {
  TempDir dir;
  const std::string facet1 = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n";
  const std::string facet2 = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n";
  const SurfaceSample s = read_surface(dir.write("s.stl", "solid sq\n" + facet1 + facet2 + "endsolid sq\n"));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.num_vertices(), 4u);
  EXPECT_EQ(s.mesh.num_faces(), 2u);
  EXPECT_EQ(s.diagnostics.boundary_edges, 4u);  // the diagonal is shared
}

TEST(io_read, StlBinary) {
  TempDir dir;
  const SurfaceSample s =
      read_surface(dir.write("s.stl", testing::binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}}, 2)));
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.num_vertices(), 4u);
  EXPECT_EQ(s.diagnostics.boundary_edges, 4u);
}

TEST(io_read, XyzThreeAndSixColumnsInFullPrecision) {
  TempDir dir;
  const SurfaceSample a = read_surface(dir.write("a.xyz", "# points\n\n0.1 0.2 0.30000000000000004\n+1e-300 -2 3 # c\n"));
  EXPECT_FALSE(a.is_mesh);
  EXPECT_EQ(a.cloud.positions, (std::vector<double>{0.1, 0.2, 0.30000000000000004, 1e-300, -2, 3}));
  EXPECT_FALSE(a.cloud.has_normals());
  const SurfaceSample b = read_surface(dir.write("b.pts", "1 2 3 0 0 1\r\n4 5 6 0 1 0\r\n"));
  EXPECT_EQ(b.cloud.normals, (std::vector<double>{0, 0, 1, 0, 1, 0}));
  EXPECT_EQ(read_surface(dir.write("c.TXT", "5 2 3\n")).cloud.num_points(), 1u);
}

TEST(io_read, OffIsReadInDoublePrecision) {
  // jetridge's own OFF reader keeps every digit (a decimal reads as the nearest double).
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write(
      "p.off", "OFF\n3 1 0\n0.1 0.2 0.30000000000000004\n1e-300 +2 0\n0.123456789012345678 1 0\n3 0 1 2\n"));
  EXPECT_EQ(s.mesh.positions, (std::vector<double>{0.1, 0.2, 0.30000000000000004, 1e-300, 2, 0, 0.123456789012345678, 1, 0}));
}

TEST(io_read, OtherMeshFormatsDeliverSinglePrecision) {
  // A known limitation of OpenMesh's readers (BaseImporter takes Vec3f), used for PLY, OBJ and STL:
  // those meshes are exact only to float precision; use OFF or .xyz for exact points.
  TempDir dir;
  const SurfaceSample s = read_surface(dir.write("p.obj", "v 0.1 0.2 0.3\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(s.mesh.positions[0], as_float(0.1));
  EXPECT_NE(s.mesh.positions[0], 0.1);
}

TEST(io_read, ReadMeshReturnsTheMesh) {
  TempDir dir;
  const TriMesh m = read_mesh(dir.write("t.off", testing::one_triangle_off));
  EXPECT_EQ(m.num_vertices(), 3u);
  EXPECT_EQ(m.triangles, tri({0, 1, 2}));
}

}  // namespace
}  // namespace jetridge
