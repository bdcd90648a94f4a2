// The same ridge report, point for point and bit for bit (runs by parts, out of
// core), and CGAL's sample meshes for the tests.
#pragma once

#include <jetridge/ridges.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "io/temp_dir.hpp"

namespace jetridge::testing {

inline bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

inline void expect_same_report(const RidgeReport& a, const RidgeReport& b, const std::string& what) {
  ASSERT_EQ(a.umbilics.size(), b.umbilics.size()) << what;
  for (std::size_t i = 0; i < a.umbilics.size(); ++i) {
    const Umbilic &u = a.umbilics[i], &v = b.umbilics[i];
    EXPECT_TRUE(same_bits(u.position.data(), v.position.data(), 3)) << what << " umbilic " << i;
    EXPECT_EQ(u.triangle, v.triangle) << what;
    EXPECT_EQ(u.index, v.index) << what;
    EXPECT_EQ(u.kind, v.kind) << what;
    EXPECT_EQ(u.ridges, v.ridges) << what;
    EXPECT_EQ(u.symmetric, v.symmetric) << what;
    EXPECT_EQ(u.patch, v.patch) << what;
  }
  ASSERT_EQ(a.lines.size(), b.lines.size()) << what;
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const RidgeLine &l = a.lines[i], &m = b.lines[i];
    ASSERT_EQ(l.points.size(), m.points.size()) << what << " line " << i;
    EXPECT_TRUE(same_bits(l.points.data(), m.points.data(), l.points.size())) << what << " line " << i;
    EXPECT_EQ(l.point_faces, m.point_faces) << what;
    EXPECT_EQ(l.segment_faces, m.segment_faces) << what;
    EXPECT_EQ(l.segment_types, m.segment_types) << what;
    EXPECT_EQ(l.color, m.color) << what;
    EXPECT_EQ(l.type, m.type) << what;
    EXPECT_EQ(l.umbilics, m.umbilics) << what;
    EXPECT_EQ(l.closed, m.closed) << what;
    EXPECT_TRUE(same_bits(&l.length, &m.length, 1) && same_bits(&l.strength, &m.strength, 1) &&
                same_bits(&l.sharpness, &m.sharpness, 1) && same_bits(&l.significance, &m.significance, 1))
        << what << " line " << i;
    EXPECT_EQ(l.crest, m.crest) << what;
  }
  ASSERT_EQ(a.turning_points.size(), b.turning_points.size()) << what;
  EXPECT_TRUE(a.turning_points.empty() ||
              same_bits(a.turning_points[0].data(), b.turning_points[0].data(), 3 * a.turning_points.size()))
      << what;
  ASSERT_EQ(a.purple_points.size(), b.purple_points.size()) << what;
  EXPECT_TRUE(a.purple_points.empty() ||
              same_bits(a.purple_points[0].data(), b.purple_points[0].data(), 3 * a.purple_points.size()))
      << what;
  EXPECT_EQ(a.odd_triangles, b.odd_triangles) << what;
  EXPECT_EQ(a.closed, b.closed) << what;
  EXPECT_EQ(a.euler_characteristic, b.euler_characteristic) << what;
  EXPECT_EQ(a.singular_triangles, b.singular_triangles) << what;
  EXPECT_EQ(a.warnings, b.warnings) << what;
}

// CGAL's sample mesh `name` (fandisk, armadillo, ...) from Debian's tarball
// (libcgal-dev), extracted into `dir`; "" when the tarball is not installed.
inline std::string cgal_mesh(const TempDir& dir, const std::string& name) {
  const char* tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(tarball)) return "";
  const std::filesystem::path file = dir.root() / "data" / "meshes" / (name + ".off");
  if (!std::filesystem::exists(file)) {
    const std::string cmd = "tar -xzf " + std::string(tarball) + " -C '" + dir.root().string() + "' data/meshes/" + name + ".off";
    if (std::system(cmd.c_str()) != 0) return "";
  }
  return file.string();
}

}  // namespace jetridge::testing
