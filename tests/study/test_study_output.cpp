// The study's bookkeeping: slopes, CSV, sample neighbourhoods, SVG figures, CLI.
#include <jetridge/jet_fitting.hpp>
#include <jetridge/study.hpp>

#include "study/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using jetridge::ConvergenceRow;
using jetridge::FitScheme;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

ConvergenceRow synthetic(int degree, int e, double c) {
  ConvergenceRow r;
  r.surface = "exp";
  r.degree = degree;
  r.h_exponent = e;
  r.h = std::ldexp(1.0, -e);
  r.samples = 10;
  r.err_normal_avg = c * std::pow(r.h, degree);
  r.err_normal_max = 3 * r.err_normal_avg;
  r.err_kmin_avg = r.err_kmax_avg = c * std::pow(r.h, degree - 1);
  r.err_kmin_max = r.err_kmax_max = 2 * r.err_kmin_avg;
  return r;
}

}  // namespace

TEST(StudySlopes, LeastSquaresSlope) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 4, 7, 10};
  EXPECT_DOUBLE_EQ(jetridge::least_squares_slope(x, y), 3);
  EXPECT_TRUE(std::isnan(jetridge::least_squares_slope(std::vector<double>{1}, std::vector<double>{2})));
}

TEST(StudySlopes, RecoversPowerLawsAndSkipsTheNoiseFloor) {
  std::vector<ConvergenceRow> rows;
  for (int e = 2; e <= 7; ++e) rows.push_back(synthetic(8, e, 5.0));
  ConvergenceRow invalid;  // a too-coarse run: ignored
  invalid.surface = "exp";
  invalid.degree = 8;
  invalid.h_exponent = 1;
  invalid.h = 0.5;
  rows.insert(rows.begin(), invalid);
  const auto slopes = jetridge::convergence_slopes(rows, 1, 6);  // e = 7 is outside the sweep
  ASSERT_EQ(slopes.size(), 3u);
  const auto& normal = slopes[0];
  EXPECT_EQ(normal.quantity, jetridge::StudyQuantity::normal);
  EXPECT_EQ(normal.expected, 8);
  // 5 h^8 is below 1e-11 from h = 2^-5 on (5 * 2^-40 = 4.5e-12): e = 2..4 remain.
  EXPECT_EQ(normal.num_h, 3);
  EXPECT_NEAR(normal.slope, 8, 1e-9);
  EXPECT_DOUBLE_EQ(normal.h_min, 1.0 / 16);
  EXPECT_DOUBLE_EQ(normal.h_max, 1.0 / 4);
  EXPECT_NEAR(slopes[1].slope, 7, 1e-9);
  EXPECT_EQ(slopes[1].expected, 7);
  EXPECT_EQ(slopes[1].num_h, 4);  // 5 h^7: 1.5e-10 at h = 2^-5, 1.1e-12 at 2^-6 (dropped)
}

TEST(StudyRuns, NeighbourhoodSizesAndCoarseGrids) {
  jetridge::ConvergenceSpec spec;
  spec.surfaces = {"poly"};
  spec.h_exponent_min = 2;
  spec.h_exponent_max = 4;
  spec.fixed_h_runs = false;
  spec.samples = 20;
  const auto rows = jetridge::run_convergence_study(spec);
  ASSERT_EQ(rows.size(), 3u * 2u * 9u);
  // Valence-6 grid: k whole rings hold 1 + 3k(k+1) points. Approximation takes whole
  // rings until more than N_n points (7, 7, 19, 19, 37, 37, 37, 61, 61; Fig. 4.15's
  // degree 7 has one point more than N_7 = 36); interpolation exactly N_n.
  const double approx_points[] = {7, 7, 19, 19, 37, 37, 37, 61, 61};
  for (const ConvergenceRow& r : rows) {
    if (r.h_exponent == 4) {
      ASSERT_TRUE(r.valid()) << r.degree;
      EXPECT_EQ(r.samples, 20u);
      EXPECT_DOUBLE_EQ(r.points, r.scheme == FitScheme::interpolation ? jetridge::jet_size(r.degree)
                                                                        : approx_points[r.degree - 1]);
      EXPECT_GT(r.cond_avg, 1);
      EXPECT_GT(r.sigma_min_avg, 0);
      EXPECT_LE(r.err_normal_avg, r.err_normal_max);
    }
    // At h = 2^-2 (5 x 5 vertices) only the centre has 2 whole rings (19 points): the degrees
    // needing a third ring (approximation: more than N_n > 18; interpolation: N_n > 19) have no sample.
    if (r.h_exponent == 2) {
      EXPECT_EQ(r.valid(), r.degree <= 4) << r.degree;
      if (!r.valid()) {
        EXPECT_TRUE(std::isnan(r.err_normal_avg) && std::isnan(r.points));
      }
    }
    // A degree-1 jet has no curvature.
    if (r.degree == 1) {
      EXPECT_TRUE(std::isnan(r.err_kmin_avg));
    }
  }
}

TEST(StudyRuns, DeterministicForASeed) {
  jetridge::ConvergenceSpec spec;
  spec.surfaces = {"exp"};
  spec.degree_min = spec.degree_max = 3;
  spec.h_exponent_min = spec.h_exponent_max = 3;
  spec.fixed_h_runs = false;
  spec.samples = 50;
  const auto a = jetridge::run_convergence_study(spec);
  const auto b = jetridge::run_convergence_study(spec);
  spec.seed = 2;
  const auto c = jetridge::run_convergence_study(spec);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].err_kmax_avg, b[1].err_kmax_avg);
  EXPECT_NE(a[1].err_kmax_avg, c[1].err_kmax_avg);
}

TEST(StudyCsv, HeaderAndNan) {
  std::vector<ConvergenceRow> rows{synthetic(3, 4, 1.0), ConvergenceRow{}};
  rows[0].scheme = FitScheme::interpolation;
  rows[0].points = 10;
  rows[1].surface = "poly";
  rows[1].degree = 9;
  rows[1].h = 0.25;
  std::ostringstream out;
  jetridge::write_convergence_csv(out, rows);
  std::istringstream in(out.str());
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header,
            "surface,scheme,degree,h,points,err_normal_avg,err_normal_max,err_kmin_avg,err_kmin_max,err_kmax_avg,"
            "err_kmax_max,cond_avg,sigma_min_avg");
  EXPECT_EQ(first.rfind("exp,interp,3,0.0625,10.00,2.441406e-04,", 0), 0u) << first;
  EXPECT_EQ(second, "poly,approx,9,0.25,nan,nan,nan,nan,nan,nan,nan,nan,nan");
  EXPECT_EQ(count(first, ","), 12u);
}

TEST(SvgPlot, RendersAxesSeriesAndLegend) {
  jetridge::svg::Plot p;
  p.title = "Fig. 4.7: a <test>";
  p.x = {"h", true, {0.25, 0.125}, {"2^-2", "2^-3"}};
  p.y = {"error", true, {}, {}};
  p.series.push_back({"n=1", {0.25, 0.125, 0.0625}, {1e-2, 5e-3, 2.5e-3}});
  // A NaN breaks the line into two polylines; a non-positive value is not drawn on a log axis.
  p.series.push_back(
      {"n=2", {0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0078125}, {1e-3, 5e-4, NAN, 6e-5, 3e-5, 0}, -1, true});
  p.series.push_back({"empty", {0.25}, {NAN}});  // nothing to draw: no legend entry
  const std::string svg = jetridge::svg::render(p);
  EXPECT_EQ(svg.find(">empty<"), std::string::npos);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("Fig. 4.7: a &lt;test&gt;"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 1u + 2u);
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_NE(svg.find(">n=1</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  // Decade ticks of the y axis: 10^-5 .. 10^-2 as 10 with a superscript.
  EXPECT_NE(svg.find("10<tspan dy=\"-5\" font-size=\"9\">-5</tspan>"), std::string::npos);
  EXPECT_EQ(svg.find("10<tspan dy=\"-5\" font-size=\"9\">-6</tspan>"), std::string::npos);
  EXPECT_NE(svg.find("10<tspan dy=\"-5\" font-size=\"9\">-2</tspan>"), std::string::npos);
  EXPECT_NE(svg.find("2<tspan dy=\"-5\" font-size=\"9\">-3</tspan>"), std::string::npos);
}

TEST(StudyPlots, OneFigurePerThesisFigure) {
  jetridge::ConvergenceSpec spec;
  spec.samples = 10;
  spec.degree_max = 6;  // quick: degrees 7..9 cost the most
  const auto rows = jetridge::run_convergence_study(spec);
  const auto slopes = jetridge::convergence_slopes(rows, 2, 6);
  const auto dir = std::filesystem::temp_directory_path() / "jetridge_test_plots";
  std::filesystem::remove_all(dir);
  const auto files = jetridge::write_convergence_plots(rows, slopes, dir.string(), 2, 6);
  EXPECT_EQ(files.size(), 18u);  // Figs. 4.6 .. 4.23
  for (int fig = 6; fig <= 23; ++fig) {
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "fig4_%02d_", fig);
    bool found = false;
    for (const auto& f : files) found |= std::filesystem::path(f).filename().string().rfind(prefix, 0) == 0;
    EXPECT_TRUE(found) << prefix;
  }
  std::ifstream in(files.front());
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("Fig. 4.6: Exponential model, normal vs h, interpolation"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(StudyCli, WritesCsvPlotsAndSlopes) {
  const auto dir = std::filesystem::temp_directory_path() / "jetridge_test_cli_study";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "r.csv").string(), plots = (dir / "plots").string();
  const std::string cmd = std::string(JETRIDGE_CLI) + " study convergence -o " + csv + " --plots " + plots +
                          " --surfaces exp --degrees 1-3 --h-exponents 3-5 --samples 50 > " + (dir / "out.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(csv);
  std::string line;
  std::size_t lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1u + 2u * 3u * 3u);  // header + schemes x degrees x h (2^-5 is also the fixed h of exp)
  std::ifstream sl(plots + "/slopes.csv");
  ASSERT_TRUE(sl.good());
  std::getline(sl, line);
  EXPECT_EQ(line, "surface,scheme,quantity,degree,expected,slope_avg,slope_max,num_h,h_min,h_max");
  std::ifstream out(dir / "out.txt");
  std::stringstream ss;
  ss << out.rdbuf();
  EXPECT_NE(ss.str().find("exp   approx  normal"), std::string::npos) << ss.str();
  std::filesystem::remove_all(dir);
}
