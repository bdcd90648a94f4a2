// Part 2's certified umbilics against the ch. 5 mesh pipeline on a fine grid of the same (4,4)
// patch. The certified boxes are ~1e-6 wide, far below the mesh's accuracy, so "the mesh umbilic
// sits in the box" is read as: within one grid step h of the certified point, one to one, with the
// same 1-/3-ridge kind. Measured at 245^2 vertices: at most 0.55 h apart. Purple points (S_p) are
// not compared here yet.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace ps = jetridge::polysurf;
using ps::Rational;

namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

struct Pt {
  double u, v;
  int ridges;
};

}  // namespace

TEST(MeshAgreement, BezierPatchMeshUmbilicsAtTheCertifiedOnes) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  const int n = 244;
  const double h = 1.0 / n;
  const jetridge::TriMesh m =
      jetridge::height_field_grid(jetridge::HeightField{jetridge::HeightField::Kind::bezier44}, 0, 1, 0, 1, n, n);
  // The mesh samples the surface file's height: vertex (i/n, j/n, h(i/n, j/n)).
  for (std::size_t k = 0; k < m.num_vertices(); ++k) {
    const double* p = &m.positions[3 * k];
    const long i = std::lround(p[0] * n), j = std::lround(p[1] * n);
    ASSERT_NEAR(p[0], static_cast<double>(i) / n, 1e-14);
    ASSERT_NEAR(p[1], static_cast<double>(j) / n, 1e-14);
    ASSERT_NEAR(p[2], s.z.evaluate(Rational(i, n), Rational(j, n)).to_double(), 1e-12) << i << ", " << j;
  }
  const std::vector<jetridge::MongeForm> monge = jetridge::estimate_mesh(m, jetridge::EstimateOptions{});
  const jetridge::RidgeReport rep = jetridge::extract_ridges(jetridge::view(m), monge, jetridge::RidgeOptions{});
  std::vector<Pt> mesh, certified;
  for (const jetridge::Umbilic& u : rep.umbilics) mesh.push_back({u.position[0], u.position[1], u.ridges});
  for (const ps::Umbilic& u : ps::umbilics(s).umbilics) {
    EXPECT_LT((u.box.u1 - u.box.u0).to_double(), 1e-5);
    EXPECT_LT((u.box.v1 - u.box.v0).to_double(), 1e-5);
    certified.push_back({((u.box.u0 + u.box.u1) / Rational(2)).to_double(),
                         ((u.box.v0 + u.box.v1) / Rational(2)).to_double(), u.ridges});
  }
  ASSERT_EQ(certified.size(), 8u);
  ASSERT_EQ(mesh.size(), 8u);
  // Every point of each side has exactly one of the other side within h, of the same kind.
  auto check = [&](const std::vector<Pt>& a, const std::vector<Pt>& b, const char* what) {
    int threes = 0;
    for (const Pt& p : a) {
      int near = 0;
      for (const Pt& q : b)
        if (std::hypot(p.u - q.u, p.v - q.v) < h) {
          ++near;
          EXPECT_EQ(p.ridges, q.ridges) << what << " umbilic at " << p.u << ", " << p.v;
        }
      EXPECT_EQ(near, 1) << what << " umbilic at " << p.u << ", " << p.v;
      threes += p.ridges == 3;
    }
    EXPECT_EQ(threes, 3) << what;
  };
  check(certified, mesh, "certified");
  check(mesh, certified, "mesh");
}
