// Every malformed file is refused with one InputError line "<path>: <problem>",
// and nothing reaches the console.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>

#include "io/bad_inputs.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::BadInput;

class io_bad_input : public ::testing::TestWithParam<BadInput> {};

std::string create(const testing::TempDir& dir, const BadInput& bad) {
  if (bad.kind == BadInput::directory) std::filesystem::create_directory(dir.path(bad.filename));
  if (bad.kind == BadInput::file) dir.write(bad.filename, bad.bytes);
  return dir.path(bad.filename);
}

TEST_P(io_bad_input, RefusedWithOneLineNamingFileAndProblem) {
  const BadInput& bad = GetParam();
  testing::TempDir dir;
  const std::string path = create(dir, bad);
  for (bool lenient : {false, true}) {
    if (lenient && (bad.word == "isolated" || bad.word == "non-manifold")) continue;
    ::testing::internal::CaptureStderr();
    std::string message;
    try {
      read_surface(path, {.lenient = lenient});
    } catch (const InputError& e) {
      message = e.what();
    }
    const std::string console = ::testing::internal::GetCapturedStderr();
    ASSERT_FALSE(message.empty()) << "no InputError for " << bad.name << " (lenient " << lenient << ")";
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_GT(message.size(), path.size() + 2) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(bad.word), std::string::npos) << "message: " << message;
    EXPECT_EQ(console, "") << "OpenMesh chatter leaked";
  }
}

TEST_P(io_bad_input, ReadMeshRefusesToo) {
  const BadInput& bad = GetParam();
  testing::TempDir dir;
  EXPECT_THROW(read_mesh(create(dir, bad)), InputError);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, io_bad_input, ::testing::ValuesIn(testing::bad_inputs()),
                         [](const auto& info) { return info.param.name; });

TEST(io_bad_input, LenientAcceptsIsolatedVertexAndReportsIt) {
  testing::TempDir dir;
  const SurfaceSample s =
      read_surface(dir.write("iso.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n3 0 1 2\n"), {.lenient = true});
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.num_vertices(), 4u);
  EXPECT_EQ(s.diagnostics.isolated_vertices, 1u);
  EXPECT_EQ(s.mesh.positions[9], 5.0);
}

TEST(io_bad_input, LenientAcceptsNonManifoldEdgeAndReportsIt) {
  testing::TempDir dir;
  const SurfaceSample s = read_surface(
      dir.write("nm.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"), {.lenient = true});
  ASSERT_TRUE(s.is_mesh);
  EXPECT_EQ(s.mesh.num_faces(), 3u);  // no face dropped, unlike an OpenMesh halfedge mesh
  EXPECT_EQ(s.diagnostics.non_manifold_edges, 1u);
  EXPECT_EQ(s.diagnostics.isolated_vertices, 0u);
}

TEST(io_bad_input, NonManifoldMessageNamesTheEdge) {
  testing::TempDir dir;
  try {
    read_surface(dir.write("nm.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("edge 0-1 is in 3 faces"), std::string::npos) << e.what();
  }
}

TEST(io_bad_input, MessageGivesTheLine) {
  testing::TempDir dir;
  try {
    read_surface(dir.write("nan.off", "OFF\n3 1 0\n0 0 0\n0 0 0\n0 nan 0\n3 0 1 2\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 5"), std::string::npos) << e.what();
  }
}

TEST(io_bad_input, FifoIsRefusedWithoutBlocking) {
  testing::TempDir dir;
  ASSERT_EQ(::mkfifo(dir.path("pipe.off").c_str(), 0600), 0);
  try {
    read_surface(dir.path("pipe.off"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(io_bad_input, ControlCharactersInPathStayOnOneLine) {
  testing::TempDir dir;
  try {
    read_surface(dir.path("two\nlines.off"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("two?lines.off: no such file"), std::string::npos) << e.what();
  }
}

TEST(io_bad_input, ReadMeshRefusesPointCloud) {
  testing::TempDir dir;
  EXPECT_THROW(read_mesh(dir.write("c.xyz", "0 0 0\n1 0 0\n")), InputError);
}

// Tiny coordinates among ordinary ones are read (as zeros or subnormals); only a model that is
// tiny as a whole, whose shape single precision would lose, is refused.
TEST(io_float_scale, TinyCoordinatesInAnOrdinaryModelAreRead) {
  testing::TempDir dir;
  const std::string obj = dir.write("noise.obj", "v 1e-300 0 0\nv 1 1e-45 0\nv 0 1 1e-400\nf 1 2 3\n");
  const SurfaceSample s = read_surface(obj);
  ASSERT_TRUE(s.is_mesh);
  ASSERT_EQ(s.mesh.num_vertices(), 3u);
  EXPECT_EQ(s.mesh.positions[3], 1.0);
  EXPECT_EQ(s.mesh.positions[0], 0.0);  // 1e-300 in single precision
  const std::string stl = dir.write("small.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1e-30 0 0\nvertex 0 1e-30 0\n"
      "endloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(read_surface(stl).mesh.num_vertices(), 3u);  // above 2^-100: three distinct corners
}

}  // namespace
}  // namespace jetridge
