// `jetridge ridges`: on a generated ellipsoid, every output exists, parses and agrees with the
// others and with the mesh; options reach the report; bad options and inputs fail in one line
// with no output at all.
#include <jetridge/io.hpp>
#include <jetridge/scale.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
using testing::CliRun;
using testing::shell_quoted;
using testing::run_cli;
using testing::read_file;


// An ellipsoid with axes 1, 0.8, 0.6 (frequency 24: 5762 vertices), made once.
class CliRidges : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    mesh_ = dir_->path("e.off");
    const CliRun r = run_cli(*dir_, "generate ellipsoid --axes 1 0.8 0.6 --frequency 24 -o " + shell_quoted(mesh_));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
  static std::string mesh_;
};
TempDir* CliRidges::dir_ = nullptr;
std::string CliRidges::mesh_;

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

// "element NAME COUNT" of a PLY header.
long ply_count(const std::string& bytes, const std::string& element) {
  const std::string key = "element " + element + " ";
  const auto at = bytes.find(key);
  return at == std::string::npos ? -1 : std::stol(bytes.substr(at + key.size()));
}

TEST_F(CliRidges, AllOutputsAgreeWithTheReport) {
  TempDir out;
  const std::string vtk = out.path("r.vtk"), json = out.path("r.json"), png = out.path("r.png");
  const CliRun r = run_cli(out, "ridges " + shell_quoted(mesh_) + " -o " + shell_quoted(vtk) + " --report " + shell_quoted(json) + " --png " + shell_quoted(png) +
                                " --size 400x300");
  ASSERT_EQ(r.status, 0) << r.err;
  // The summary: umbilics by kind, lines by colour and type, timings.
  EXPECT_NE(r.out.find("umbilics   4: 4 lemon, 0 monstar, 0 star (index sum +2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lines      "), std::string::npos);
  EXPECT_NE(r.out.find("jets "), std::string::npos);
  EXPECT_NE(r.out.find("render "), std::string::npos);

  const auto j = nlohmann::json::parse(read_file(json));
  const TriMesh m = read_mesh(mesh_);
  EXPECT_EQ(j["vertices"], m.num_vertices());
  EXPECT_EQ(j["faces"], m.num_faces());
  EXPECT_NEAR(j["model_size"].get<double>(), bounding_box_diagonal(m.positions), 1e-6);
  // The ellipsoid's four umbilics, index +1/2, in the plane y = 0 of the longest and shortest axes.
  ASSERT_EQ(j["umbilics"].size(), 4u);
  for (const auto& u : j["umbilics"]) {
    EXPECT_EQ(u["index"], 0.5);
    EXPECT_EQ(u["type"], "lemon");
    EXPECT_EQ(u["ridges"], 1);
    EXPECT_EQ(u["position"].size(), 3u);
    EXPECT_LT(std::abs(u["position"][1].get<double>()), 0.05);
  }
  ASSERT_FALSE(j["ridge_lines"].empty());
  std::size_t segments = 0, points = 0, blue = 0, red = 0;
  for (const auto& l : j["ridge_lines"]) {
    ASSERT_TRUE(l["color"] == "blue" || l["color"] == "red") << l["color"];
    (l["color"] == "blue" ? blue : red)++;
    ASSERT_TRUE(l["type"] == "elliptic" || l["type"] == "hyperbolic" || l["type"] == "mixed");
    EXPECT_EQ(l["points"].size(), l["num_points"].get<std::size_t>());
    EXPECT_GT(l["length"].get<double>(), 0);
    EXPECT_GE(l["strength"].get<double>(), 0);
    EXPECT_GE(l["sharpness"].get<double>(), 0);
    EXPECT_TRUE(l["closed"].is_boolean());
    EXPECT_EQ(l["umbilics"].size(), 2u);
    // Every point lies on the ellipsoid (x/1)^2 + (y/0.8)^2 + (z/0.6)^2 = 1, to the mesh's chords.
    for (const auto& p : l["points"]) {
      const double x = p[0], y = p[1], z = p[2];
      EXPECT_NEAR(x * x + y * y / 0.64 + z * z / 0.36, 1, 0.02);
    }
    points += l["points"].size();
    segments += l["points"].size() - 1;  // closed lines repeat their first point
  }
  EXPECT_GE(blue, 1u);
  EXPECT_GE(red, 1u);
  EXPECT_EQ(j["counts"]["ridge_lines"]["points"], points);
  EXPECT_TRUE(j["purple_points"].is_array());
  EXPECT_TRUE(j["turning_points"].is_array());
  for (const char* stage : {"read", "jets", "write", "render", "total"}) EXPECT_TRUE(j["timings_s"].contains(stage)) << stage;
  EXPECT_GT(j["timings_s"].size(), 6u);  // and the stages of extract_ridges
  EXPECT_EQ(j["options"]["jets"]["degree"], 4);
  EXPECT_EQ(j["options"]["ridges"]["tag"], 3);

  // VTK: one vertex cell per umbilic; as many points as the runs need (at most one extra per run).
  const std::string v = read_file(vtk);
  EXPECT_NE(v.find("VERTICES 4 8\n"), std::string::npos);
  const auto lines_at = v.find("\nLINES ");
  ASSERT_NE(lines_at, std::string::npos);
  const std::size_t runs = std::stoul(v.substr(lines_at + 7));
  const std::size_t vtk_points = std::stoul(v.substr(v.find("POINTS ") + 7));
  EXPECT_GE(runs, j["ridge_lines"].size());
  EXPECT_LE(vtk_points, points - j["counts"]["ridge_lines"]["closed"].get<std::size_t>() + runs + 4);
  EXPECT_GE(vtk_points, points - j["counts"]["ridge_lines"]["closed"].get<std::size_t>() + 4);
  EXPECT_NE(v.find("CELL_DATA " + std::to_string(runs + 4) + "\n"), std::string::npos);

  // PNG of the requested size.
  const std::string p = read_file(png);
  ASSERT_GT(p.size(), 24u);
  EXPECT_EQ(p.substr(1, 3), "PNG");
  EXPECT_EQ((unsigned char)p[18] * 256 + (unsigned char)p[19], 400);
  EXPECT_EQ((unsigned char)p[22] * 256 + (unsigned char)p[23], 300);

  // OBJ and binary PLY of the same run: one "l" per run, one edge per segment.
  const std::string obj = out.path("r.obj"), ply = out.path("r.ply");
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q -o " + shell_quoted(obj)).status, 0);
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q --binary -o " + shell_quoted(ply)).status, 0);
  const std::string o = read_file(obj);
  EXPECT_EQ(count_lines_starting(o, "l "), runs);
  EXPECT_EQ(count_lines_starting(o, "p "), 4u);
  EXPECT_EQ(count_lines_starting(o, "v "), vtk_points);
  const std::string pl = read_file(ply);
  EXPECT_NE(pl.find("format binary_little_endian"), std::string::npos);
  EXPECT_EQ(ply_count(pl, "vertex"), static_cast<long>(vtk_points));
  EXPECT_EQ(ply_count(pl, "edge"), static_cast<long>(segments));
}

TEST_F(CliRidges, OptionsReachTheReportAndFilterLines) {
  TempDir out;
  const std::string all = out.path("all.json"), strong = out.path("strong.json");
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q --tag 4 --report " + shell_quoted(all)).status, 0);
  const auto a = nlohmann::json::parse(read_file(all));
  EXPECT_EQ(a["options"]["ridges"]["tag"], 4);
  // A threshold between the weakest and the strongest line keeps the lines above it only.
  std::vector<double> s;
  for (const auto& l : a["ridge_lines"]) s.push_back(l["strength"]);
  ASSERT_GE(s.size(), 2u);
  std::sort(s.begin(), s.end());
  const double t = 0.5 * (s.front() + s.back());
  const std::size_t above = std::count_if(s.begin(), s.end(), [&](double x) { return x >= t; });
  ASSERT_LT(above, s.size());
  const CliRun r = run_cli(out, "ridges " + shell_quoted(mesh_) + " -q --tag 4 --filter strength --threshold " + std::to_string(t) +
                                " --umbilic-patch 2.5 --report " + shell_quoted(strong));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto f = nlohmann::json::parse(read_file(strong));
  EXPECT_EQ(f["options"]["ridges"]["filter"], "strength");
  EXPECT_NEAR(f["options"]["ridges"]["threshold"].get<double>(), t, 1e-5 * t);
  EXPECT_EQ(f["options"]["ridges"]["umbilic_patch"], 2.5);
  for (const auto& l : f["ridge_lines"]) EXPECT_GE(l["strength"].get<double>(), t * (1 - 1e-5));
  EXPECT_LT(f["ridge_lines"].size(), a["ridge_lines"].size());
  // Degree 3 with the third-order tag is allowed.
  const std::string d3 = out.path("d3.json");
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q -d 3 --report " + shell_quoted(d3)).status, 0);
  EXPECT_EQ(nlohmann::json::parse(read_file(d3))["options"]["jets"]["degree"], 3);
}

TEST_F(CliRidges, SameFilesWhateverTheThreads) {
  TempDir out;
  const std::string one = out.path("1.vtk"), two = out.path("2.vtk"), p1 = out.path("1.png"), p2 = out.path("2.png");
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q -t 1 -o " + shell_quoted(one) + " --png " + shell_quoted(p1) + " --size 300x200").status, 0);
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q -t 2 -o " + shell_quoted(two) + " --png " + shell_quoted(p2) + " --size 300x200").status, 0);
  EXPECT_EQ(read_file(one), read_file(two));
  EXPECT_EQ(read_file(p1), read_file(p2));
  // Another view, another picture.
  const std::string p3 = out.path("3.png");
  ASSERT_EQ(run_cli(out, "ridges " + shell_quoted(mesh_) + " -q --png " + shell_quoted(p3) + " --size 300x200 --view -120,-10 --white").status, 0);
  EXPECT_NE(read_file(p1), read_file(p3));
}

TEST_F(CliRidges, BadOptionsAndInputsFailInOneLineWithoutOutput) {
  TempDir out;
  const std::string vtk = out.path("r.vtk"), json = out.path("r.json"), png = out.path("r.png");
  const std::string outputs = " -o " + shell_quoted(vtk) + " --report " + shell_quoted(json) + " --png " + shell_quoted(png);
  const std::string cloud = out.write("c.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");  // flat: no surface through it
  const std::string empty = out.write("empty.off", "");
  const std::string text = out.write("x.txt", "hello\n");
  struct Case {
    std::string args, word;
  };
  const std::vector<Case> cases = {
      {shell_quoted(mesh_), "nothing to write"},
      {shell_quoted(mesh_) + " -o " + shell_quoted(out.path("r.stl")), ".vtk, .obj or .ply"},
      {shell_quoted(mesh_) + " -o " + shell_quoted(out.path("no/r.vtk")), "no directory"},
      {shell_quoted(mesh_) + " --report " + shell_quoted(out.path("r.txt")), ".json"},
      {shell_quoted(mesh_) + " --png " + shell_quoted(out.path("r.jpg")), ".png"},
      {shell_quoted(out.path("missing.off")) + outputs, "missing.off"},
      {shell_quoted(cloud) + outputs, "no curvature"},  // 4 points: no jet of degree 2
      {shell_quoted(empty) + outputs, "empty.off"},
      {shell_quoted(text) + outputs, "x.txt"},
      {shell_quoted(mesh_) + outputs + " -d 2", "third-order"},
      {shell_quoted(mesh_) + outputs + " -d 3 --tag 4", "--tag 4"},
      {shell_quoted(mesh_) + outputs + " -d 3 --filter sharpness --threshold 1", "sharpness"},
      {shell_quoted(mesh_) + outputs + " --tag 5", "--tag"},
      {shell_quoted(mesh_) + outputs + " --filter strength", "--threshold"},
      {shell_quoted(mesh_) + outputs + " --threshold 1", "--filter"},
      {shell_quoted(mesh_) + outputs + " --filter strength --threshold -1", "--threshold"},
      {shell_quoted(mesh_) + outputs + " --filter length --threshold 1", "--filter"},
      {shell_quoted(mesh_) + outputs + " --umbilic-patch 0", "--umbilic-patch"},
      {shell_quoted(mesh_) + outputs + " --view 30", "--view"},
      {shell_quoted(mesh_) + outputs + " --view 30,95", "--view"},
      {shell_quoted(mesh_) + outputs + " --view a,b", "--view"},
      {shell_quoted(mesh_) + outputs + " --size 10x10", "--size"},
      {shell_quoted(mesh_) + outputs + " --size 1200", "--size"},
      {shell_quoted(mesh_) + " -o " + shell_quoted(vtk) + " --view 30,35", "--png"},
      {shell_quoted(mesh_) + " -o " + shell_quoted(vtk) + " -d 3 -m 4", "--monge-degree"},
      {shell_quoted(mesh_) + outputs + " --radius 0", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius -1", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius 2y", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius nan", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius 100x", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius 2x --rings 2", "--radius"},
      {shell_quoted(mesh_) + outputs + " --radius 2x --fit interp", "--radius"},
      {shell_quoted(mesh_) + outputs + " --umbilic-method patches", "--umbilic-method"},
  };
  for (const Case& c : cases) {
    const CliRun r = run_cli(out, "ridges " + c.args);
    EXPECT_NE(r.status, 0) << c.args;
    // One line of ours, or CLI11's message and its "Run with --help" line.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.word), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(vtk)) << c.args;
    EXPECT_FALSE(std::filesystem::exists(json)) << c.args;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.args;
  }
  // Nothing but the inputs is left in the directory (no temporaries).
  std::vector<std::string> names = out.entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, std::vector<std::string>({"c.xyz", "empty.off", "x.txt"}));
  // The input is never overwritten (an OBJ mesh and OBJ ridges).
  const std::string obj = out.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const CliRun r = run_cli(out, "ridges " + shell_quoted(obj) + " -o " + shell_quoted(obj));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("overwrite the input"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(obj).substr(0, 8), "v 0 0 0\n");
}

// A noisy copy of the ellipsoid: the automatic scale is reported and used, the
// umbilics' indices sum to the Euler characteristic; with the thesis's rings the
// report warns about the noise and about Poincaré–Hopf.
TEST_F(CliRidges, NoiseIsMeasuredReportedAndWarnedAbout) {
  TempDir out;
  TriMesh mesh = read_mesh(mesh_);
  const std::vector<double> n = vertex_normals(view(mesh));
  std::mt19937_64 rng(2);
  const double edge = mean_edge_length(vertex_adjacency(mesh.triangles, mesh.num_vertices()), mesh.positions);
  std::normal_distribution<double> normal(0.0, 0.02 * edge);  // 2 % of the mean edge
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    const double l = std::hypot(n[3 * v], n[3 * v + 1], n[3 * v + 2]), e = normal(rng);
    for (int k = 0; k < 3; ++k) mesh.positions[3 * v + k] += e * n[3 * v + k] / l;
  }
  const std::string noisy = out.path("noisy.off"), json = out.path("r.json"), plain = out.path("p.json");
  write_off(noisy, view(mesh));
  CliRun r = run_cli(out, "ridges " + shell_quoted(noisy) + " --report " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("scale      radius"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(json));
  EXPECT_NEAR(j["scale"]["noise_per_edge"].get<double>(), 0.02, 0.004);
  EXPECT_GT(j["scale"]["radius_per_edge"].get<double>(), 4);
  EXPECT_EQ(j["options"]["jets"]["neighborhood"]["kind"], "radius");
  EXPECT_EQ(j["options"]["ridges"]["umbilics"], "regions");
  EXPECT_EQ(j["consistency"]["euler_characteristic"], 2);
  EXPECT_EQ(j["consistency"]["umbilic_index_sum"].get<double>(), 2.0);
  EXPECT_EQ(j["counts"]["umbilics"]["total"], 4) << j["counts"].dump();
  // The thesis's neighbourhood and patches on the same file.
  r = run_cli(out, "ridges " + shell_quoted(noisy) + " --report " + shell_quoted(plain) + " --radius off");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning [neighbourhood-below-noise]: the positions carry noise"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Euler characteristic 2"), std::string::npos) << r.err;
  const nlohmann::json p = nlohmann::json::parse(read_file(plain));
  EXPECT_GE(p["warnings"].size(), 2u);
  EXPECT_GT(p["counts"]["umbilics"]["total"].get<int>(), 4);
}

TEST_F(CliRidges, HelpExplainsTheOptions) {
  TempDir out;
  const CliRun r = run_cli(out, "ridges --help");
  ASSERT_EQ(r.status, 0);
  for (const char* opt : {"--output", "--report", "--png", "--view", "--size", "--degree", "--tag", "--umbilic-patch",
                          "--filter", "--threshold", "--crest", "--threads", "--binary", "blue hyperbolic = green",
                          "--radius", "--umbilic-method",
                          "=1200x900", "=3"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace jetridge
