// `jetridge polysurf plot`: the PNG and the JSON of lit pixels (the library's plot, whatever the
// thread count), and bad input refused with one line on stderr, exit status 1 and no output.
#include <jetridge/polysurf_plot.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
using testing::CliRun;
using testing::example;
using testing::shell_quoted;
using testing::run_cli;

// Width and height from a PNG's IHDR chunk.
std::pair<long, long> png_size(const std::string& bytes) {
  EXPECT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    long v = 0;
    for (int k = 0; k < 4; ++k) v = v * 256 + static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(cli_polysurf_plot, PictureAndPixelsOfTheThesisSurface) {
  TempDir dir;
  const std::string png = dir.path("plot.png"), json = dir.path("pixels.json");
  const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(example("bezier44.surf")) + " -n 64 -o " + shell_quoted(png) + " --json " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("plot 64x64"), std::string::npos) << r.out;
  EXPECT_EQ(png_size(testing::read_file(png)), (std::pair<long, long>(512, 512)));  // 8 x 8 per pixel

  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  EXPECT_EQ(j.at("resolution"), 64);
  EXPECT_EQ(j.at("fibres"), 130);
  EXPECT_EQ(j.at("kind"), "bezier");
  EXPECT_EQ(j.at("P").at("terms"), 1907);
  for (const char* stage : {"ridge_curve", "restriction", "square_free", "isolation", "location", "colouring",
                            "plot_wall", "total"})
    EXPECT_GE(j.at("seconds").at(stage).get<double>(), 0.0) << stage;

  // The lit pixels are the library's plot of the same surface (height form: the same P).
  const polysurf::Surface s = polysurf::read_surface_file(example("bezier44_height.surf"));
  polysurf::PlotOptions o;
  o.resolution = 64;
  const polysurf::CertifiedPlot plot = polysurf::certified_plot(polysurf::ridge_curve(s), s.domain, o);
  const std::vector<polysurf::LitPixel> lit = plot.lit_pixels();
  ASSERT_EQ(j.at("lit").size(), lit.size());
  for (std::size_t k = 0; k < lit.size(); ++k) {
    const nlohmann::json& t = j.at("lit")[k];
    EXPECT_EQ(t[0], lit[k].i);
    EXPECT_EQ(t[1], lit[k].j);
    EXPECT_EQ(t[2], polysurf::to_string(lit[k].colour));
  }
  const nlohmann::json& c = j.at("counts");
  EXPECT_EQ(c.at("lit").get<long>(), static_cast<long>(lit.size()));
  EXPECT_EQ(c.at("blue").get<long>() + c.at("red").get<long>() + c.at("both").get<long>() +
                c.at("undecided").get<long>(),
            static_cast<long>(lit.size()));
  EXPECT_EQ(c.at("blue"), plot.count(polysurf::PixelColour::blue));
}

TEST(cli_polysurf_plot, UmbilicsOverlaid) {
  // The 8 umbilics of the (4,4) patch (3 of them 3-ridge), each on the ridge curve: a pixel its
  // certified box meets is lit.
  TempDir dir;
  const std::string png = dir.path("u.png"), json = dir.path("u.json");
  const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(example("bezier44_height.surf")) + " -n 128 --umbilics -o " + shell_quoted(png) +
                                 " --json " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  const nlohmann::json& u = j.at("umbilics");
  EXPECT_EQ(u.at("complex"), 160);
  EXPECT_EQ(u.at("real"), 16);
  EXPECT_EQ(u.at("in_domain"), 8);
  ASSERT_EQ(u.at("list").size(), 8u);
  std::set<std::pair<int, int>> lit;
  for (const nlohmann::json& t : j.at("lit")) lit.insert({t[0].get<int>(), t[1].get<int>()});
  int three = 0;
  for (const nlohmann::json& m : u.at("list")) {
    three += m.at("ridges") == 3;
    bool met = false;
    for (int i = m.at("pixels").at("i")[0]; i <= m.at("pixels").at("i")[1].get<int>(); ++i)
      for (int k = m.at("pixels").at("j")[0]; k <= m.at("pixels").at("j")[1].get<int>(); ++k) met |= lit.count({i, k}) > 0;
    EXPECT_TRUE(met) << m.dump();
  }
  EXPECT_EQ(three, 3);
  EXPECT_GE(j.at("seconds").at("umbilics").get<double>(), 0.0);
  // The rings change the picture, not the pixels.
  const CliRun plain = run_cli(dir, "polysurf plot " + shell_quoted(example("bezier44_height.surf")) + " -n 128 -o " + shell_quoted(dir.path("p.png")));
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(testing::read_file(png), testing::read_file(dir.path("p.png")));
}

TEST(cli_polysurf_plot, ThreadsAndPixelSize) {
  TempDir dir;
  const std::string surf = dir.write("s.surf", "domain -1 1 -1 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n");
  std::string lit[2];
  for (int threads : {1, 2}) {
    const std::string png = dir.path("p.png"), json = dir.path("p.json");
    const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(surf) + " --resolution 100 --pixel-size 1 --threads " +
                               std::to_string(threads) + " -o " + shell_quoted(png) + " --json " + shell_quoted(json));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(png_size(testing::read_file(png)), (std::pair<long, long>(100, 100)));
    const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
    lit[threads - 1] = j.at("lit").dump();
    EXPECT_GT(j.at("lit").size(), 100u);
  }
  EXPECT_EQ(lit[0], lit[1]);
  // Only the JSON.
  const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(surf) + " -n 16 --json " + shell_quoted(dir.path("only.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path("only.json")));
}

struct Bad {
  const char* name;
  const char* surface;  // file contents, or nullptr for a missing file
  const char* options;
  const char* word;
};

class cli_polysurf_plot_bad : public ::testing::TestWithParam<Bad> {};

TEST_P(cli_polysurf_plot_bad, OneLineAndNoOutput) {
  const Bad& b = GetParam();
  TempDir dir;
  const std::string surf = b.surface ? dir.write("bad.surf", b.surface) : dir.path("missing.surf");
  const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(surf) + " " + b.options + " -o " + shell_quoted(dir.path("OUT.png")) + " --json " +
                             shell_quoted(dir.path("OUT.json")));
  EXPECT_EQ(r.status, 1);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  EXPECT_EQ(r.err.rfind("jetridge: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(b.word), std::string::npos) << r.err;
  for (const auto& name : dir.entries()) EXPECT_EQ(name, "bad.surf");
}

const Bad bads[] = {
    {"Missing", nullptr, "", "cannot read"},
    {"Syntax", "domain 0 1 0 1\nheight 2u + v\n", "", ":2:9: missing '*'"},
    {"VanishingP", "domain 0 1 0 1\nheight u^2 + v^2\n", "", "vanishes identically"},
    {"ZeroResolution", "domain 0 1 0 1\nheight u^3 + v^3\n", "-n 0", "--resolution"},
    {"HugeResolution", "domain 0 1 0 1\nheight u^3 + v^3\n", "-n 1000000", "--resolution"},
    {"NegativeThreads", "domain 0 1 0 1\nheight u^3 + v^3\n", "--threads -2", "--threads"},
    {"HugePicture", "domain 0 1 0 1\nheight u^3 + v^3\n", "-n 4096 --pixel-size 4", "--pixel-size"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, cli_polysurf_plot_bad, ::testing::ValuesIn(bads),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace jetridge
