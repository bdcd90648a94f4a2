// The whole of ch. 5 through extract_ridges: the ellipsoid's pattern (Figs.
// 3.14-3.15) with its lines ending at the umbilics, the Bézier surface's
// umbilics each reached by as many ridges of each colour as its Monge cubic
// says, filters, scale independence.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include "ridges/on_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace jetridge;
using jetridge::testing_detail::on_triangle;

namespace {

RidgeReport ridges_of(const TriMesh& m, RidgeOptions ro = {}) {
  const std::vector<MongeForm> monge = estimate_mesh(m, EstimateOptions{});
  return extract_ridges(view(m), monge, ro);
}

// Ends of lines at each umbilic, per colour.
std::vector<std::array<int, 2>> ends_per_umbilic(const RidgeReport& r) {
  std::vector<std::array<int, 2>> ends(r.umbilics.size(), {0, 0});
  for (const RidgeLine& l : r.lines)
    for (index_t u : l.umbilics)
      if (u >= 0) ++ends[u][static_cast<int>(l.color)];
  return ends;
}

}  // namespace

TEST(ExtractRidges, EllipsoidFourUmbilicsTwoClosedEllipticFourHyperbolicJoiningThem) {
  const Ellipsoid e(1, 0.8, 0.6);
  for (std::size_t vertices : {10000u, 40000u}) {
    const TriMesh m = ellipsoid_mesh(e, ellipsoid_frequency(vertices));
    for (int tag : {3, 4}) {
      RidgeOptions ro;
      ro.tag = tag;
      const RidgeReport r = ridges_of(m, ro);
      ASSERT_EQ(r.umbilics.size(), 4u) << vertices;
      for (const Umbilic& u : r.umbilics) EXPECT_EQ(u.index, 0.5);
      int closed_elliptic = 0, joining = 0;
      for (const RidgeLine& l : r.lines) {
        if (l.closed) {
          EXPECT_EQ(l.type, RidgeType::elliptic);
          ++closed_elliptic;
        } else {
          // Every open line joins two different umbilics, and is hyperbolic (Observation 4).
          EXPECT_GE(l.umbilics[0], 0);
          EXPECT_GE(l.umbilics[1], 0);
          EXPECT_NE(l.umbilics[0], l.umbilics[1]);
          EXPECT_EQ(l.type, RidgeType::hyperbolic);
          ++joining;
        }
      }
      EXPECT_EQ(closed_elliptic, 2) << vertices << " tag " << tag;
      EXPECT_EQ(joining, 4) << vertices << " tag " << tag;
      EXPECT_TRUE(r.turning_points.empty());
      EXPECT_EQ(r.purple_points.size(), 6u);
      EXPECT_EQ(r.odd_triangles, 0u);
      // A lemon is a 1-ridge umbilic: one line of each colour ends there.
      for (const auto& ends : ends_per_umbilic(r)) EXPECT_EQ(ends, (std::array<int, 2>{1, 1}));
    }
  }
}

TEST(ExtractRidges, BezierUmbilicsAreReachedByOneOrThreeRidgesOfEachColour) {
  const TriMesh m = height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 244, 244);
  const RidgeReport r = ridges_of(m);
  ASSERT_EQ(r.umbilics.size(), 8u);
  int three = 0;
  const auto ends = ends_per_umbilic(r);
  for (std::size_t u = 0; u < r.umbilics.size(); ++u) {
    three += r.umbilics[u].ridges == 3;
    // Step (c): as many boundary crossings per colour as the Monge cubic has real lines.
    EXPECT_EQ(ends[u][0], r.umbilics[u].ridges) << u;
    EXPECT_EQ(ends[u][1], r.umbilics[u].ridges) << u;
  }
  EXPECT_EQ(three, 3);
  EXPECT_FALSE(r.turning_points.empty());  // the thesis's Fig. 5.13 shows several
  // Every polyline lies on the mesh, inside the umbilic patches too: each
  // segment has both ends on the triangle it is reported in.
  for (const RidgeLine& l : r.lines) {
    EXPECT_GT(l.length, 0);
    ASSERT_EQ(l.segment_types.size() + 1, l.num_points());
    ASSERT_EQ(l.segment_faces.size() + 1, l.num_points());
    for (std::size_t i = 0; i + 1 < l.num_points(); ++i) {
      ASSERT_TRUE(on_triangle(m, l.segment_faces[i], &l.points[3 * i], 1e-9));
      ASSERT_TRUE(on_triangle(m, l.segment_faces[i], &l.points[3 * i + 3], 1e-9));
    }
  }
}

TEST(ExtractRidges, FiltersAreScaleIndependentAndKeepTheLinesAboveTheThreshold) {
  const Ellipsoid e(1, 0.8, 0.6);
  TriMesh m = ellipsoid_mesh(e, ellipsoid_frequency(10000));
  const RidgeReport all = ridges_of(m);
  for (RidgeFilter filter : {RidgeFilter::strength, RidgeFilter::sharpness}) {
    // A threshold between the lines' values keeps exactly those above it.
    std::vector<double> values;
    for (const RidgeLine& l : all.lines) values.push_back(filter == RidgeFilter::strength ? l.strength : l.sharpness);
    std::sort(values.begin(), values.end());
    std::size_t gap = 0;  // the widest gap between consecutive values (symmetric lines have equal ones)
    for (std::size_t i = 1; i + 1 < values.size(); ++i)
      if (values[i + 1] - values[i] > values[gap + 1] - values[gap]) gap = i;
    const double threshold = 0.5 * (values[gap] + values[gap + 1]);
    RidgeOptions ro;
    ro.filter = filter;
    ro.threshold = threshold;
    const RidgeReport kept = ridges_of(m, ro);
    EXPECT_EQ(kept.lines.size(), values.size() - gap - 1);
    EXPECT_LT(kept.lines.size(), all.lines.size());
    for (const RidgeLine& l : kept.lines) EXPECT_GE(filter == RidgeFilter::strength ? l.strength : l.sharpness, threshold);
    // The same threshold on the mesh scaled by 50 keeps the same lines.
    TriMesh big = m;
    for (double& x : big.positions) x *= 50;
    const RidgeReport scaled = ridges_of(big, ro);
    ASSERT_EQ(scaled.lines.size(), kept.lines.size());
    for (std::size_t i = 0; i < kept.lines.size(); ++i) {
      EXPECT_NEAR(scaled.lines[i].strength, kept.lines[i].strength, 1e-6 * kept.lines[i].strength);
      EXPECT_NEAR(scaled.lines[i].sharpness, kept.lines[i].sharpness, 1e-6 * kept.lines[i].sharpness);
      EXPECT_NEAR(scaled.lines[i].length, 50 * kept.lines[i].length, 1e-6 * scaled.lines[i].length);
    }
  }
}

TEST(ExtractRidges, ThreadsDoNotChangeTheResult) {
  const TriMesh m = height_field_grid(HeightField{HeightField::Kind::bezier44}, 0, 1, 0, 1, 120, 120, 0.5);
  const std::vector<MongeForm> monge = estimate_mesh(m, EstimateOptions{});
  RidgeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RidgeReport a = extract_ridges(view(m), monge, one), b = extract_ridges(view(m), monge, two);
  ASSERT_EQ(a.umbilics.size(), b.umbilics.size());
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) EXPECT_EQ(a.lines[i].points, b.lines[i].points);
  EXPECT_EQ(a.purple_points, b.purple_points);
  EXPECT_EQ(a.turning_points, b.turning_points);
}
