// A zero normal in a point cloud is no normal: such points are oriented from
// their neighbours with given normals (or, when none has one, as in a cloud
// without normals), never left with an arbitrary orientation.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cstring>

using namespace jetridge;

namespace {

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

TEST(ZeroNormals, PointsWithZeroNormalsAreOrientedLikeTheirNeighbours) {
  const PointCloud exact = sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 5000, 2, /*normals=*/true);
  PointCloud cloud = exact;
  // Inward normals given at every third point, zero elsewhere.
  for (std::size_t i = 0; i < cloud.num_points(); ++i)
    for (int k = 0; k < 3; ++k) cloud.normals[3 * i + k] = i % 3 == 0 ? -exact.normals[3 * i + k] : 0.0;
  const std::vector<MongeForm> q = estimate_point_cloud(cloud, EstimateOptions{});
  std::size_t inward = 0, unoriented = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    inward += dot(q[i].n, &exact.normals[3 * i]) < -0.9;
    unoriented += (q[i].flags & monge_flag::unoriented) != 0;
  }
  EXPECT_EQ(inward, q.size());  // the zero ones too follow the given inward ones
  EXPECT_EQ(unoriented, 0u);
}

TEST(ZeroNormals, AllZeroNormalsAreTheCloudWithoutNormals) {
  PointCloud cloud = sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 5000, 4);
  const std::vector<MongeForm> none = estimate_point_cloud(cloud, EstimateOptions{});
  cloud.normals.assign(cloud.positions.size(), 0.0);
  ASSERT_TRUE(cloud.has_normals());
  const std::vector<MongeForm> zero = estimate_point_cloud(cloud, EstimateOptions{});
  ASSERT_EQ(none.size(), zero.size());
  std::size_t unoriented = 0;
  for (std::size_t i = 0; i < none.size(); ++i) {
    EXPECT_EQ(std::memcmp(&none[i], &zero[i], sizeof(MongeForm)), 0) << i;
    unoriented += (zero[i].flags & monge_flag::unoriented) != 0;
  }
  EXPECT_EQ(unoriented, 0u);
  // Propagated from the top: outward on the closed ellipsoid (k1, k2 < 0).
  std::size_t convex = 0;
  for (const MongeForm& m : zero) convex += m.k1 < 0;
  EXPECT_EQ(convex, zero.size());
}
