// Ridge writers (VTK, OBJ, PLY, JSON) on a hand-built report: each file parsed back.
#include <jetridge/io.hpp>
#include <jetridge/ridge_io.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
using testing::read_file;

// Three lines and two umbilics:
//   0 blue elliptic, closed (a square, the last point repeating the first), 4 segments;
//   1 red mixed, open, elliptic elliptic hyperbolic hyperbolic: two runs of 3 points;
//   2 blue hyperbolic, from umbilic 0 to umbilic 1, one segment.
RidgeReport sample_report() {
  RidgeReport r;
  RidgeLine a;
  a.color = RidgeColor::blue;
  a.type = RidgeType::elliptic;
  a.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0};
  a.segment_types.assign(4, RidgeType::elliptic);
  a.closed = true;
  a.length = 4;
  a.strength = 0.1;  // not exactly representable
  a.sharpness = 12.5;
  RidgeLine b;
  b.color = RidgeColor::red;
  b.type = RidgeType::mixed;
  b.points = {0, 0, 1, 1, 0, 1, 2, 0, 1, 3, 0, 1, 4, 0, 1};
  b.segment_types = {RidgeType::elliptic, RidgeType::elliptic, RidgeType::hyperbolic, RidgeType::hyperbolic};
  b.umbilics = {0, -1};
  b.length = 4;
  b.strength = 2.25;
  b.sharpness = 1.0 / 3.0;
  RidgeLine c;
  c.color = RidgeColor::blue;
  c.type = RidgeType::hyperbolic;
  c.points = {0, 0, 1, 5, 5, 5};
  c.segment_types = {RidgeType::hyperbolic};
  c.umbilics = {0, 1};
  c.length = std::sqrt(75.0);
  c.strength = 7;
  c.sharpness = 8;
  r.lines = {a, b, c};
  Umbilic u0;
  u0.position = {0, 0, 1};
  u0.index = 0.5;
  u0.kind = UmbilicKind::lemon;
  u0.ridges = 1;
  u0.triangle = 17;
  u0.patch = {17, 18, 19};
  Umbilic u1;
  u1.position = {5, 5, 5};
  u1.index = -0.5;
  u1.kind = UmbilicKind::star;
  u1.ridges = 3;
  u1.symmetric = true;
  u1.triangle = 3;
  r.umbilics = {u0, u1};
  r.purple_points = {{0.5, 0.5, 0.5}};
  r.turning_points = {{2, 0, 1}};
  r.model_size = 10;
  r.timings_s = {{"umbilics", 0.25}, {"ridges", 0.5}};
  return r;
}

// 4 runs; points 4 + 3 + 3 + 2 for the ridges, then 2 umbilics; 4 + 2 + 2 + 1 segments.
constexpr std::size_t expected_points = 14, expected_runs = 4, expected_segments = 9;

// ---------------------------------------------------------------- a VTK reader for the test

template <class T>
T read_big(const std::string& s, std::size_t& pos) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, s.data() + pos, sizeof(T));
  if (std::endian::native == std::endian::little) std::reverse(bytes, bytes + sizeof(T));
  pos += sizeof(T);
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return v;
}

struct Vtk {
  std::vector<double> points;
  std::vector<std::vector<int>> vertices, lines;
  std::vector<double> rgb;  // 3 per cell, in [0, 1]
  std::map<std::string, std::vector<double>> fields;
};

Vtk parse_vtk(const std::string& s) {
  Vtk v;
  std::size_t pos = 0;
  auto line = [&] {
    const std::size_t e = s.find('\n', pos);
    if (e == std::string::npos) throw std::runtime_error("vtk: unexpected end");
    std::string l = s.substr(pos, e - pos);
    pos = e + 1;
    return l;
  };
  EXPECT_EQ(line(), "# vtk DataFile Version 3.0");
  line();
  const bool binary = line() == "BINARY";
  EXPECT_EQ(line(), "DATASET POLYDATA");
  // ASCII numbers are read as tokens from `pos`.
  auto token = [&] {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    const std::size_t b = pos;
    while (pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    return s.substr(b, pos - b);
  };
  auto get_int = [&] { return binary ? read_big<std::int32_t>(s, pos) : std::stoi(token()); };
  auto get_double = [&] { return binary ? read_big<double>(s, pos) : std::stod(token()); };
  auto end_block = [&] {
    if (binary) {
      EXPECT_EQ(s[pos], '\n');
      ++pos;
    } else {
      while (pos < s.size() && s[pos] != '\n') ++pos;
      ++pos;
    }
  };
  auto cells = [&](std::istringstream& in, std::vector<std::vector<int>>& out) {
    std::size_t n, size;
    in >> n >> size;
    std::size_t seen = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const int k = get_int();
      std::vector<int> ids;
      for (int i = 0; i < k; ++i) ids.push_back(get_int());
      out.push_back(ids);
      seen += 1 + k;
    }
    EXPECT_EQ(seen, size);
    end_block();
  };
  std::size_t ncells = 0;
  while (pos < s.size()) {
    std::istringstream in(line());
    std::string key;
    in >> key;
    if (key == "POINTS") {
      std::size_t n;
      std::string type;
      in >> n >> type;
      EXPECT_EQ(type, "double");
      for (std::size_t i = 0; i < 3 * n; ++i) v.points.push_back(get_double());
      end_block();
    } else if (key == "VERTICES") {
      cells(in, v.vertices);
    } else if (key == "LINES") {
      cells(in, v.lines);
    } else if (key == "CELL_DATA") {
      in >> ncells;
    } else if (key == "COLOR_SCALARS") {
      for (std::size_t i = 0; i < 3 * ncells; ++i)
        v.rgb.push_back(binary ? static_cast<unsigned char>(s[pos++]) / 255.0 : std::stod(token()));
      end_block();
    } else if (key == "FIELD") {
      std::string name;
      int arrays;
      in >> name >> arrays;
      for (int a = 0; a < arrays; ++a) {
        std::istringstream h(line());
        std::string array, type;
        std::size_t comps, tuples;
        h >> array >> comps >> tuples >> type;
        EXPECT_EQ(tuples, ncells) << array;
        std::vector<double>& out = v.fields[array];
        for (std::size_t i = 0; i < comps * tuples; ++i) out.push_back(type == "int" ? get_int() : get_double());
        end_block();
      }
    } else if (!key.empty()) {
      ADD_FAILURE() << "vtk: unexpected line " << key;
      break;
    }
  }
  return v;
}

void check_vtk(const Vtk& v, const RidgeReport& r) {
  ASSERT_EQ(v.points.size(), 3 * expected_points);
  ASSERT_EQ(v.vertices.size(), 2u);
  EXPECT_EQ(v.vertices[0], std::vector<int>({12}));
  EXPECT_EQ(v.vertices[1], std::vector<int>({13}));
  ASSERT_EQ(v.lines.size(), expected_runs);
  // The closed square: 5 ids, ending where it started.
  EXPECT_EQ(v.lines[0], std::vector<int>({0, 1, 2, 3, 0}));
  EXPECT_EQ(v.lines[1], std::vector<int>({4, 5, 6}));
  EXPECT_EQ(v.lines[2], std::vector<int>({7, 8, 9}));
  EXPECT_EQ(v.lines[3], std::vector<int>({10, 11}));
  // The mixed line's two runs share the turning point (2, 0, 1), written twice.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(v.points[3 * 6 + k], r.lines[1].points[3 * 2 + k]);
    EXPECT_EQ(v.points[3 * 7 + k], r.lines[1].points[3 * 2 + k]);
  }
  EXPECT_EQ(v.points[3 * 13 + 0], 5);  // umbilic 1
  // Cells: 2 umbilics, then the 4 runs.
  const std::vector<double> cls = {-1, -1, 0, 2, 3, 1}, line_id = {-1, -1, 0, 1, 1, 2}, kind = {0, 2, -1, -1, -1, -1};
  const std::vector<double> type = {-1, -1, 0, 0, 1, 1}, line_type = {-1, -1, 0, 2, 2, 1};
  EXPECT_EQ(v.fields.at("class"), cls);
  EXPECT_EQ(v.fields.at("line_id"), line_id);
  EXPECT_EQ(v.fields.at("umbilic_kind"), kind);
  EXPECT_EQ(v.fields.at("type"), type);
  EXPECT_EQ(v.fields.at("line_type"), line_type);
  EXPECT_EQ(v.fields.at("umbilic_index"), std::vector<double>({0.5, -0.5, 0, 0, 0, 0}));
  EXPECT_EQ(v.fields.at("strength"), std::vector<double>({0, 0, 0.1, 2.25, 2.25, 7}));
  EXPECT_EQ(v.fields.at("sharpness")[3], 1.0 / 3.0);
  EXPECT_EQ(v.fields.size(), 11u);
  // Colours: cell 3 is the red elliptic run, cell 4 the red hyperbolic (yellow) one.
  ASSERT_EQ(v.rgb.size(), 18u);
  const Rgb8 red = ridge_class_rgb(2), yellow = ridge_class_rgb(3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(v.rgb[9 + k], red[k] / 255.0, 1e-5);
    EXPECT_NEAR(v.rgb[12 + k], yellow[k] / 255.0, 1e-5);
  }
}

}  // namespace

TEST(RidgeWriters, ColourClassesFollowTheThesis) {
  EXPECT_EQ(ridge_class(RidgeColor::blue, RidgeType::elliptic), 0);
  EXPECT_EQ(ridge_class(RidgeColor::blue, RidgeType::hyperbolic), 1);
  EXPECT_EQ(ridge_class(RidgeColor::red, RidgeType::elliptic), 2);
  EXPECT_EQ(ridge_class(RidgeColor::red, RidgeType::hyperbolic), 3);
  // Blue is mostly blue, green mostly green, red mostly red, yellow red + green.
  const Rgb8 b = ridge_class_rgb(0), g = ridge_class_rgb(1), r = ridge_class_rgb(2), y = ridge_class_rgb(3);
  EXPECT_GT(b[2], 200);
  EXPECT_LT(b[0], 100);
  EXPECT_GT(g[1], 150);
  EXPECT_LT(g[0], 60);
  EXPECT_GT(r[0], 200);
  EXPECT_LT(r[1], 60);
  EXPECT_GT(y[0], 200);
  EXPECT_GT(y[1], 180);
  EXPECT_LT(y[2], 60);
  EXPECT_STREQ(ridge_class_name(3), "red hyperbolic");
}

TEST(RidgeWriters, RunsSplitMixedLinesAndWrapClosedOnes) {
  const RidgeReport r = sample_report();
  EXPECT_EQ(ridge_segment_count(r.lines[0]), 4u);  // repeated last point
  RidgeLine open = r.lines[0];
  open.closed = false;
  EXPECT_EQ(ridge_segment_count(open), 4u);
  RidgeLine unrepeated = r.lines[0];
  unrepeated.points.resize(12);  // closed, last point not repeated: the closing segment is implied
  EXPECT_EQ(ridge_segment_count(unrepeated), 4u);
  const auto runs = ridge_runs(r);
  ASSERT_EQ(runs.size(), expected_runs);
  EXPECT_EQ(runs[0].count, 5u);
  EXPECT_EQ(runs[1].first, 0u);
  EXPECT_EQ(runs[1].count, 3u);
  EXPECT_EQ(runs[1].type, RidgeType::elliptic);
  EXPECT_EQ(runs[2].first, 2u);
  EXPECT_EQ(runs[2].count, 3u);
  EXPECT_EQ(runs[2].type, RidgeType::hyperbolic);
  // A closed line whose type changes at point 0 and 2: runs start at a change, none cut at the wrap.
  RidgeReport c;
  c.lines = {r.lines[0]};
  c.lines[0].type = RidgeType::mixed;
  c.lines[0].segment_types = {RidgeType::hyperbolic, RidgeType::elliptic, RidgeType::elliptic, RidgeType::hyperbolic};
  const auto cr = ridge_runs(c);
  ASSERT_EQ(cr.size(), 2u);
  EXPECT_EQ(cr[0].first, 1u);
  EXPECT_EQ(cr[0].count, 3u);
  EXPECT_EQ(cr[0].type, RidgeType::elliptic);
  EXPECT_EQ(cr[1].first, 3u);
  EXPECT_EQ(cr[1].count, 3u);  // points 3, 0 (= 4), 1
  EXPECT_EQ(cr[1].type, RidgeType::hyperbolic);
}

TEST(RidgeWriters, VtkAsciiParsesBack) {
  TempDir dir;
  const RidgeReport r = sample_report();
  write_ridges(dir.path("r.vtk"), r);
  const std::string text = read_file(dir.path("r.vtk"));
  EXPECT_NE(text.find("\nASCII\n"), std::string::npos);
  check_vtk(parse_vtk(text), r);
  EXPECT_EQ(dir.entries().size(), 1u);  // no temporary left
}

TEST(RidgeWriters, VtkBinaryParsesBackToTheSameValues) {
  TempDir dir;
  const RidgeReport r = sample_report();
  RidgeFileOptions o;
  o.binary = true;
  write_ridges(dir.path("r.VTK"), r, o);
  const std::string bytes = read_file(dir.path("r.VTK"));
  EXPECT_NE(bytes.find("\nBINARY\n"), std::string::npos);
  const Vtk v = parse_vtk(bytes);
  check_vtk(v, r);
  EXPECT_EQ(v.points[3 * 8 + 0], 3);  // exact doubles
}

TEST(RidgeWriters, ObjHasColouredVerticesLinesAndPoints) {
  TempDir dir;
  const RidgeReport r = sample_report();
  write_ridges(dir.path("r.obj"), r);
  std::istringstream in(read_file(dir.path("r.obj")));
  std::vector<std::array<double, 6>> v;
  std::vector<std::vector<int>> l, p;
  std::size_t comments = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "v") {
      std::array<double, 6> x;
      for (double& c : x) ASSERT_TRUE(w >> c) << line;
      v.push_back(x);
    } else if (key == "l" || key == "p") {
      std::vector<int> ids;
      for (int i; w >> i;) ids.push_back(i);
      (key == "l" ? l : p).push_back(ids);
    } else if (key == "#") {
      ++comments;
    } else {
      ADD_FAILURE() << "unexpected OBJ line: " << line;
    }
  }
  ASSERT_EQ(v.size(), expected_points);
  ASSERT_EQ(l.size(), expected_runs);
  EXPECT_EQ(l[0], std::vector<int>({1, 2, 3, 4, 1}));  // 1-based, closed
  EXPECT_EQ(l[2], std::vector<int>({8, 9, 10}));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1], std::vector<int>({14}));
  EXPECT_GE(comments, 3 + expected_runs + 2);
  // Vertex 8 (0-based 7) starts the yellow run; vertex 13 is the lemon umbilic.
  const Rgb8 yellow = ridge_class_rgb(3), lemon = umbilic_rgb(UmbilicKind::lemon);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(v[7][3 + k], yellow[k] / 255.0, 1e-5);
    EXPECT_NEAR(v[12][3 + k], lemon[k] / 255.0, 1e-5);
  }
  EXPECT_EQ(v[7][0], 2);
  EXPECT_EQ(v[7][2], 1);
}

TEST(RidgeWriters, PlyAsciiHeaderAndElements) {
  TempDir dir;
  const RidgeReport r = sample_report();
  write_ridges(dir.path("r.ply"), r);
  std::istringstream in(read_file(dir.path("r.ply")));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  std::getline(in, line);
  EXPECT_EQ(line, "format ascii 1.0");
  std::vector<std::string> header;
  while (std::getline(in, line) && line != "end_header") header.push_back(line);
  EXPECT_NE(std::find(header.begin(), header.end(), "element vertex 14"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "element edge 9"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "property int vertex1"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "property uchar red"), header.end());
  std::vector<std::vector<double>> vertices, edges;
  for (std::size_t i = 0; i < expected_points + expected_segments && std::getline(in, line); ++i) {
    std::istringstream w(line);
    std::vector<double> row;
    for (double x; w >> x;) row.push_back(x);
    (i < expected_points ? vertices : edges).push_back(row);
  }
  EXPECT_FALSE(std::getline(in, line));  // nothing more
  ASSERT_EQ(vertices.size(), expected_points);
  ASSERT_EQ(edges.size(), expected_segments);
  for (const auto& row : vertices) EXPECT_EQ(row.size(), 8u);
  for (const auto& row : edges) EXPECT_EQ(row.size(), 11u);
  // The closing edge of the square, the first edge of the yellow run, the umbilic edge.
  EXPECT_EQ(edges[3][0], 3);
  EXPECT_EQ(edges[3][1], 0);
  EXPECT_EQ(edges[6][0], 7);
  EXPECT_EQ(edges[6][1], 8);
  EXPECT_EQ(edges[6][5], 1);  // line
  EXPECT_EQ(edges[6][6], 3);  // class red hyperbolic
  EXPECT_EQ(edges[6][7], 1);  // color red
  EXPECT_EQ(edges[6][8], 1);  // type hyperbolic
  EXPECT_EQ(edges[6][9], 2.25);
  EXPECT_EQ(edges[8][6], 1);  // blue hyperbolic
  // Umbilic vertices last, with their kind and index.
  EXPECT_EQ(vertices[13][6], 2);
  EXPECT_EQ(vertices[13][7], -0.5);
  EXPECT_EQ(vertices[0][6], -1);
}

TEST(RidgeWriters, PlyBinaryHasTheExactSizeAndValues) {
  TempDir dir;
  const RidgeReport r = sample_report();
  RidgeFileOptions o;
  o.binary = true;
  write_ridges(dir.path("r.ply"), r, o);
  const std::string bytes = read_file(dir.path("r.ply"));
  const std::size_t body = bytes.find("end_header\n") + 11;
  ASSERT_NE(body, std::string::npos + 11);
  EXPECT_NE(bytes.find("format binary_little_endian 1.0\n"), std::string::npos);
  constexpr std::size_t vertex_bytes = 3 * 8 + 3 + 1 + 4, edge_bytes = 2 * 4 + 3 + 4 + 3 + 2 * 8;
  ASSERT_EQ(bytes.size(), body + expected_points * vertex_bytes + expected_segments * edge_bytes);
  auto le = [&](std::size_t at, auto value) {
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
  };
  // Vertex 8: (3, 0, 1); edge 6: 7 -> 8, line 1, class 3, strength 2.25.
  EXPECT_EQ(le(body + 8 * vertex_bytes, 0.0), 3.0);
  EXPECT_EQ(le(body + 8 * vertex_bytes + 16, 0.0), 1.0);
  EXPECT_EQ(static_cast<signed char>(bytes[body + 13 * vertex_bytes + 27]), 2);  // star
  EXPECT_EQ(le(body + 13 * vertex_bytes + 28, 0.0f), -0.5f);
  const std::size_t e6 = body + expected_points * vertex_bytes + 6 * edge_bytes;
  EXPECT_EQ(le(e6, std::int32_t{}), 7);
  EXPECT_EQ(le(e6 + 4, std::int32_t{}), 8);
  EXPECT_EQ(le(e6 + 11, std::int32_t{}), 1);
  EXPECT_EQ(bytes[e6 + 15], 3);
  EXPECT_EQ(le(e6 + 18, 0.0), 2.25);
  EXPECT_EQ(le(e6 + 26, 0.0), 1.0 / 3.0);
}

TEST(RidgeWriters, JsonReportHasTheFields) {
  TempDir dir;
  const RidgeReport r = sample_report();
  RidgeRunInfo info;
  info.input = "mesh.off";
  info.vertices = 100;
  info.faces = 196;
  info.ridges.tag = 4;
  info.ridges.filter = RidgeFilter::sharpness;
  info.ridges.threshold = 2;
  info.timings_s_before = {{"read", 0.125}, {"jets", 1}};
  info.timings_s_after = {{"write", 0.0625}};
  write_ridge_report(dir.path("r.json"), r, info);
  const auto j = nlohmann::json::parse(read_file(dir.path("r.json")));
  EXPECT_EQ(j["vertices"], 100);
  EXPECT_EQ(j["faces"], 196);
  EXPECT_EQ(j["input"], "mesh.off");
  EXPECT_EQ(j["model_size"], 10);
  ASSERT_EQ(j["umbilics"].size(), 2u);
  const auto& u0 = j["umbilics"][0];
  EXPECT_EQ(u0["position"], nlohmann::json::array({0, 0, 1}));
  EXPECT_EQ(u0["index"], 0.5);
  EXPECT_EQ(u0["type"], "lemon");
  EXPECT_EQ(u0["ridges"], 1);
  EXPECT_FALSE(u0.contains("symmetric"));  // 1-ridge
  EXPECT_EQ(u0["patch_size"], 3);
  const auto& u1 = j["umbilics"][1];
  EXPECT_EQ(u1["index"], -0.5);
  EXPECT_EQ(u1["type"], "star");
  EXPECT_EQ(u1["ridges"], 3);
  EXPECT_EQ(u1["symmetric"], true);
  ASSERT_EQ(j["ridge_lines"].size(), 3u);
  const auto& l0 = j["ridge_lines"][0];
  EXPECT_EQ(l0["color"], "blue");
  EXPECT_EQ(l0["type"], "elliptic");
  EXPECT_EQ(l0["class"], "blue elliptic");
  EXPECT_EQ(l0["closed"], true);
  EXPECT_EQ(l0["points"].size(), 5u);
  EXPECT_EQ(l0["points"][2], nlohmann::json::array({1, 1, 0}));
  EXPECT_EQ(l0["length"], 4);
  EXPECT_EQ(l0["strength"].get<double>(), 0.1);  // round trip
  EXPECT_EQ(l0["sharpness"], 12.5);
  EXPECT_EQ(l0["umbilics"], nlohmann::json::array({nullptr, nullptr}));
  const auto& l1 = j["ridge_lines"][1];
  EXPECT_EQ(l1["color"], "red");
  EXPECT_EQ(l1["type"], "mixed");
  EXPECT_EQ(l1["segment_types"], nlohmann::json::array({"elliptic", "elliptic", "hyperbolic", "hyperbolic"}));
  EXPECT_EQ(l1["umbilics"], nlohmann::json::array({0, nullptr}));
  EXPECT_EQ(l1["sharpness"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["ridge_lines"][2]["umbilics"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["purple_points"], nlohmann::json::parse("[[0.5, 0.5, 0.5]]"));
  EXPECT_EQ(j["turning_points"], nlohmann::json::parse("[[2, 0, 1]]"));
  const auto& t = j["timings_s"];
  EXPECT_EQ(t["read"], 0.125);
  EXPECT_EQ(t["umbilics"], 0.25);
  EXPECT_EQ(t["ridges"], 0.5);
  EXPECT_EQ(t["write"], 0.0625);
  EXPECT_EQ(t["total"], 1.9375);
  // Stages in pipeline order, in the file.
  const auto ordered = nlohmann::ordered_json::parse(read_file(dir.path("r.json")));
  std::vector<std::string> stages;
  for (auto it = ordered["timings_s"].begin(); it != ordered["timings_s"].end(); ++it) stages.push_back(it.key());
  EXPECT_EQ(stages, std::vector<std::string>({"read", "jets", "umbilics", "ridges", "write", "total"}));
  const auto& c = j["counts"];
  EXPECT_EQ(c["umbilics"]["lemon"], 1);
  EXPECT_EQ(c["umbilics"]["star"], 1);
  EXPECT_EQ(c["umbilics"]["index_sum"], 0);
  EXPECT_EQ(c["ridge_lines"]["blue elliptic"], 1);
  EXPECT_EQ(c["ridge_lines"]["red mixed"], 1);
  EXPECT_EQ(c["ridge_lines"]["closed"], 1);
  EXPECT_EQ(c["ridge_lines"]["points"], 12);
  const auto& o = j["options"];
  EXPECT_EQ(o["ridges"]["tag"], 4);
  EXPECT_EQ(o["ridges"]["filter"], "sharpness");
  EXPECT_EQ(o["ridges"]["threshold"], 2);
  EXPECT_EQ(o["jets"]["degree"], 4);
  EXPECT_EQ(o["jets"]["neighborhood"]["kind"], "more than");
  EXPECT_EQ(o["jets"]["neighborhood"]["points"], 15);
}

TEST(RidgeWriters, NothingIsLeftOnFailure) {
  TempDir dir;
  const RidgeReport r = sample_report();
  const std::string missing = dir.path("no-such-dir/r.vtk");
  EXPECT_THROW(write_ridges(missing, r), std::runtime_error);
  EXPECT_THROW(write_ridges(dir.path("no-such-dir/r.ply"), r), std::runtime_error);
  EXPECT_THROW(write_ridges(dir.path("no-such-dir/r.obj"), r), std::runtime_error);
  EXPECT_THROW(write_ridge_report(dir.path("no-such-dir/r.json"), r, {}), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(missing));
  // A directory in the way: the rename fails, the temporary is removed.
  std::filesystem::create_directory(dir.path("taken.vtk"));
  EXPECT_THROW(write_ridges(dir.path("taken.vtk"), r), std::runtime_error);
  EXPECT_EQ(dir.entries(), std::vector<std::string>({"taken.vtk"}));
  // Unknown extension: one line, no file.
  try {
    write_ridges(dir.path("r.stl"), r);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".vtk, .obj or .ply"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path("r.stl")));
  // A bad report leaves an existing file as it was.
  const std::string good = dir.write("old.vtk", "old content");
  RidgeReport bad = r;
  bad.lines[1].umbilics = {7, -1};
  EXPECT_THROW(write_ridges(good, bad), std::invalid_argument);
  EXPECT_EQ(read_file(good), "old content");
  bad = r;
  bad.lines[0].points.pop_back();
  EXPECT_THROW(write_ridges(good, bad), std::invalid_argument);
  EXPECT_EQ(read_file(good), "old content");
}

TEST(RidgeWriters, EmptyReportWritesValidFiles) {
  TempDir dir;
  const RidgeReport r;
  write_ridges(dir.path("e.vtk"), r);
  const Vtk v = parse_vtk(read_file(dir.path("e.vtk")));
  EXPECT_TRUE(v.points.empty());
  EXPECT_TRUE(v.lines.empty());
  write_ridges(dir.path("e.ply"), r);
  EXPECT_NE(read_file(dir.path("e.ply")).find("element vertex 0\n"), std::string::npos);
  write_ridges(dir.path("e.obj"), r);
  write_ridge_report(dir.path("e.json"), r, {});
  const auto j = nlohmann::json::parse(read_file(dir.path("e.json")));
  EXPECT_TRUE(j["umbilics"].is_array() && j["umbilics"].empty());
  EXPECT_TRUE(j["ridge_lines"].is_array() && j["ridge_lines"].empty());
}

}  // namespace jetridge
