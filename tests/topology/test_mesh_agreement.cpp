// Part 2's certified umbilics and purple points against the ch. 5 mesh pipeline on a fine grid of
// the same (4,4) patch (245^2 vertices, h = 1/244). The certified boxes are ~1e-6 wide, far below
// the mesh's accuracy, so "the mesh point sits in the box" is read as: within one grid step h of
// the certified point, one to one.
// Umbilics: 8 and 8, at most 0.55 h apart, same 1-/3-ridge kind.
// Purple points: the mesh's are crossings of a blue and a red line segment in one triangle outside
// the umbilic patches (extract_ridges); the certified ones are S_p (study_points without S_c:
// the test takes 20-38 s on a busy 2-core machine). Measured (the test prints them), at 245^2 /
// 345^2 / 489^2 vertices:
//   - 15 of the 17 certified points have exactly one mesh crossing within 0.30 / 0.37 / 0.16 h;
//   - the other 2 are 0.05 h and 0.57 h (at 245^2) from the 3-ridge umbilic at (0.145, 0.099)
//     (the unsymmetric one of Fig. 7.6), inside its mesh patch, where no crossing is looked for
//     (none within 13 h);
//   - the other 14 / 14 / 10 mesh crossings are all within 2.00 h of the border, in pairs where
//     the same blue and red lines cross twice (twins at most 1.78 / 2.21 / 2.22 h apart), one of
//     the two lines short (0.02-0.12 long at 245^2): folds of lines traced from one-sided jets.
//     Refining does not remove them; they stay within 2 h of the border. Strength or sharpness does
//     not single them out (a matched crossing has a weaker line, strength 0.03). Four of them
//     are ~0.023 (5.6-7 h at 245^2) from a certified purple point just outside D, (1.021, 0.337)
//     (study_points on [-1, 2]^2 finds 12 outside D); the others are at least 0.06 from one.
// Reproduce the refinements by changing n below (344, 488: the same rule holds).
#include <jetridge/differential_quantities.hpp>
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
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

Pt centre(const ps::Box& b, int ridges) {
  return {((b.u0 + b.u1) / Rational(2)).to_double(), ((b.v0 + b.v1) / Rational(2)).to_double(), ridges};
}

// The mesh of the surface file's height on [0, 1]^2 with n + 1 vertices a side, checked to sample it.
jetridge::TriMesh bezier_grid(const ps::Surface& s, int n) {
  jetridge::TriMesh m =
      jetridge::height_field_grid(jetridge::HeightField{jetridge::HeightField::Kind::bezier44}, 0, 1, 0, 1, n, n);
  // The mesh samples the surface file's height: vertex (i/n, j/n, h(i/n, j/n)).
  for (std::size_t k = 0; k < m.num_vertices(); ++k) {
    const double* p = &m.positions[3 * k];
    const long i = std::lround(p[0] * n), j = std::lround(p[1] * n);
    EXPECT_NEAR(p[0], static_cast<double>(i) / n, 1e-14);
    EXPECT_NEAR(p[1], static_cast<double>(j) / n, 1e-14);
    EXPECT_NEAR(p[2], s.z.evaluate(Rational(i, n), Rational(j, n)).to_double(), 1e-12) << i << ", " << j;
    if (::testing::Test::HasFailure()) break;  // one vertex says enough
  }
  return m;
}

// Distance from p to the segment [a, b] (3D).
double segment_distance(const double* p, const double* a, const double* b) {
  double d[3], e[3];
  for (int k = 0; k < 3; ++k) d[k] = b[k] - a[k], e[k] = p[k] - a[k];
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double t = dd > 0 ? std::clamp((e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / dd, 0.0, 1.0) : 0.0;
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (p[k] - a[k] - t * d[k]) * (p[k] - a[k] - t * d[k]);
  return std::sqrt(s);
}

// The ch. 5 pipeline on that mesh (jets with the default options, then extract_ridges), run
// once for both tests.
struct MeshRun {
  jetridge::TriMesh mesh;
  jetridge::RidgeReport report;
  bool mesh_samples_the_surface = false;
};
const int n = 244;
const ps::Surface& surface() {
  static const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  return s;
}
const MeshRun& run() {
  static const MeshRun r = [] {
    MeshRun x;
    x.mesh = bezier_grid(surface(), n);
    x.mesh_samples_the_surface = !::testing::Test::HasFailure();
    const std::vector<jetridge::MongeForm> monge = jetridge::estimate_mesh(x.mesh, jetridge::EstimateOptions{});
    x.report = jetridge::extract_ridges(jetridge::view(x.mesh), monge, jetridge::RidgeOptions{});
    return x;
  }();
  return r;
}

}  // namespace

TEST(MeshAgreement, BezierPatchMeshUmbilicsAtTheCertifiedOnes) {
  const ps::Surface& s = surface();
  const double h = 1.0 / n;
  ASSERT_TRUE(run().mesh_samples_the_surface);
  const jetridge::TriMesh& m = run().mesh;
  const jetridge::RidgeReport& rep = run().report;
  std::vector<Pt> mesh, certified;
  for (const jetridge::Umbilic& u : rep.umbilics) mesh.push_back({u.position[0], u.position[1], u.ridges});
  for (const ps::Umbilic& u : ps::umbilics(s).umbilics) {
    EXPECT_LT((u.box.u1 - u.box.u0).to_double(), 1e-5);
    EXPECT_LT((u.box.v1 - u.box.v0).to_double(), 1e-5);
    certified.push_back(centre(u.box, u.ridges));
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

TEST(MeshAgreement, BezierPatchMeshPurplePointsAtTheCertifiedOnes) {
  const ps::Surface& s = surface();
  const double h = 1.0 / n;
  ASSERT_TRUE(run().mesh_samples_the_surface);
  const jetridge::TriMesh& m = run().mesh;
  const jetridge::RidgeReport& rep = run().report;
  ps::StudyOptions opt;
  opt.critical = false;  // S_p is localized by S_u only; S_c is the expensive system
  opt.threads = 2;       // for the modular subresultants
  const auto t0 = std::chrono::steady_clock::now();
  const ps::StudyPoints st = ps::study_points(s, opt);
  std::printf("S_u, S_p: %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  ASSERT_TRUE(st.S_p.computed);
  std::vector<Pt> certified;
  for (const ps::StudyPoint& p : st.S_p.points) {
    EXPECT_LT((p.box.u1 - p.box.u0).to_double(), 1e-5);
    EXPECT_LT((p.box.v1 - p.box.v0).to_double(), 1e-5);
    certified.push_back(centre(p.box, 0));
  }
  ASSERT_EQ(certified.size(), 17u);  // Fig. 6.2 / 7.4

  // The mesh does not look for crossings inside its umbilic patches (ridge_segments.cpp): a
  // certified point in a patch's triangles (xy, the parameter plane) is not expected there.
  auto in_patch = [&](const Pt& p) {
    for (const jetridge::Umbilic& u : rep.umbilics)
      for (const jetridge::index_t f : u.patch) {
        const double* a = &m.positions[3 * m.triangles[3 * f]];
        const double* b = &m.positions[3 * m.triangles[3 * f + 1]];
        const double* c = &m.positions[3 * m.triangles[3 * f + 2]];
        auto side = [&](const double* x, const double* y) {
          return (y[0] - x[0]) * (p.v - x[1]) - (y[1] - x[1]) * (p.u - x[0]);
        };
        const double s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
        if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return true;
      }
    return false;
  };
  // Rule 1: every certified purple point outside the umbilic patches has exactly one mesh
  // crossing within h (measured: at most 0.30 h), and those inside a patch have none.
  std::vector<int> matched(rep.purple_points.size(), -1);
  int in_patches = 0;
  double worst = 0;
  for (std::size_t i = 0; i < certified.size(); ++i) {
    const Pt& p = certified[i];
    int near = 0;
    for (std::size_t j = 0; j < rep.purple_points.size(); ++j) {
      const double d = std::hypot(rep.purple_points[j][0] - p.u, rep.purple_points[j][1] - p.v);
      if (d < h) {
        ++near;
        EXPECT_EQ(matched[j], -1) << "mesh purple point " << j << " near two certified ones";
        matched[j] = static_cast<int>(i);
        worst = std::max(worst, d / h);
      }
    }
    if (in_patch(p)) {
      ++in_patches;
      EXPECT_EQ(near, 0) << "certified purple point in an umbilic patch at " << p.u << ", " << p.v;
    } else {
      EXPECT_EQ(near, 1) << "certified purple point at " << p.u << ", " << p.v;
    }
  }
  // Measured: two, 0.05 h and 0.57 h from the bottom-left 3-ridge umbilic (Fig. 7.6).
  EXPECT_EQ(in_patches, 2);

  // Rule 2: every other mesh crossing is within 3 h of the border (measured: at most 2.00 h,
  // where the jets are one-sided) and one of a pair: the same blue and red lines cross again
  // within 3 h (measured: at most 1.78 h), a fold of two border lines, not a transversal crossing.
  auto lines_through = [&](const std::array<double, 3>& x) {
    std::vector<std::size_t> out;
    for (std::size_t l = 0; l < rep.lines.size(); ++l) {
      const jetridge::RidgeLine& line = rep.lines[l];
      for (std::size_t k = 0; k + 1 < line.num_points(); ++k)
        if (segment_distance(x.data(), &line.points[3 * k], &line.points[3 * k + 3]) < 1e-9) {
          out.push_back(l);
          break;
        }
    }
    return out;
  };
  int extra = 0;
  double worst_border = 0, worst_pair = 0;
  for (std::size_t j = 0; j < rep.purple_points.size(); ++j) {
    if (matched[j] >= 0) continue;
    ++extra;
    const std::array<double, 3>& x = rep.purple_points[j];
    const double border = std::min({x[0], 1 - x[0], x[1], 1 - x[1]});
    worst_border = std::max(worst_border, border / h);
    EXPECT_LT(border, 3 * h) << "mesh purple point " << j << " at " << x[0] << ", " << x[1];
    const std::vector<std::size_t> lines = lines_through(x);
    EXPECT_EQ(lines.size(), 2u) << "mesh purple point " << j;
    double twin = 1e9;
    for (std::size_t k = 0; k < rep.purple_points.size(); ++k)
      if (k != j && matched[k] < 0 && lines_through(rep.purple_points[k]) == lines)
        twin = std::min(twin, std::hypot(rep.purple_points[k][0] - x[0], rep.purple_points[k][1] - x[1]));
    worst_pair = std::max(worst_pair, twin / h);
    EXPECT_LT(twin, 3 * h) << "mesh purple point " << j << " at " << x[0] << ", " << x[1] << " has no twin";
  }
  std::printf("%zu mesh purple points: %zu matched within %.2f h, %d others (border <= %.2f h, twins <= %.2f h); "
              "%d certified in umbilic patches\n",
              rep.purple_points.size(), rep.purple_points.size() - extra, worst, extra, worst_border, worst_pair,
              in_patches);
}
