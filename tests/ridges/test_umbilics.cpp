// Umbilics on triangle meshes (§5.4.2): counts, indices, positions against the
// exact umbilics of the test surfaces, classification against the Monge cubic
// fitted to exact samples, disjoint disk-shaped patches, sum of indices, rigid
// motions, thread independence.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/jet_fitting.hpp>
#include <jetridge/ridges.hpp>
#include <jetridge/surfaces.hpp>

#include "ridges/umbilic_detail.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>

using namespace jetridge;

namespace {

double distance(const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

struct Detection {
  TriMesh mesh;
  EdgeTopology topo;
  std::vector<MongeForm> monge;
  std::vector<Umbilic> umbilics;
  std::vector<index_t> patch_of_face;
  double size = 0;
  double seconds = 0;  // find_umbilics alone
};

Detection detect(TriMesh mesh, const RidgeOptions& options = {}) {
  Detection r;
  r.mesh = std::move(mesh);
  r.topo = edge_topology(view(r.mesh));
  r.monge = estimate_mesh(r.mesh, EstimateOptions{});
  r.size = bounding_box_diagonal(r.mesh.positions);
  const auto t0 = std::chrono::steady_clock::now();
  r.umbilics = find_umbilics(view(r.mesh), r.topo, r.monge, options, r.patch_of_face);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

double index_sum(const std::vector<Umbilic>& u) {
  double s = 0;
  for (const Umbilic& x : u) s += x.index;
  return s;
}

// Patches are disjoint, patch_of_face agrees with them, each patch starts at
// its centre, is connected by edges, and is a topological disk: V - E + F = 1,
// every edge on at most two of its faces, and its boundary edges one cycle.
void expect_disjoint_disks(const Detection& r) {
  std::vector<index_t> owner(r.mesh.num_faces(), -1);
  for (std::size_t u = 0; u < r.umbilics.size(); ++u) {
    const Umbilic& x = r.umbilics[u];
    ASSERT_FALSE(x.patch.empty());
    EXPECT_EQ(x.patch.front(), x.triangle);
    for (const index_t f : x.patch) {
      EXPECT_EQ(owner[f], -1) << "face " << f << " in two patches";
      owner[f] = static_cast<index_t>(u);
    }
    EXPECT_EQ(detail::euler_characteristic(view(r.mesh), x.patch), 1) << "patch " << u;
    std::map<std::pair<index_t, index_t>, int> edges;
    for (const index_t f : x.patch)
      for (int k = 0; k < 3; ++k) {
        const index_t a = r.mesh.triangles[3 * f + k], b = r.mesh.triangles[3 * f + (k + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    std::map<index_t, std::vector<index_t>> boundary;
    for (const auto& [e, count] : edges) {
      EXPECT_LE(count, 2);
      if (count == 1) boundary[e.first].push_back(e.second), boundary[e.second].push_back(e.first);
    }
    std::size_t boundary_edges = 0;
    for (const auto& [e, count] : edges) boundary_edges += count == 1;
    for (const auto& [v, l] : boundary) EXPECT_EQ(l.size(), 2u) << "pinched patch " << u;
    // One cycle through all boundary vertices.
    ASSERT_FALSE(boundary.empty());
    index_t prev = -1, cur = boundary.begin()->first;
    std::size_t steps = 0;
    do {
      const auto& l = boundary[cur];
      if (l.size() != 2) break;
      const index_t next = l[0] != prev ? l[0] : l[1];
      prev = cur, cur = next, ++steps;
    } while (cur != boundary.begin()->first && steps <= boundary_edges);
    EXPECT_EQ(steps, boundary_edges) << "patch " << u << " has a boundary of several cycles";
    // Connected across edges.
    std::vector<index_t> todo{x.patch.front()}, seen{x.patch.front()};
    while (!todo.empty()) {
      const index_t f = todo.back();
      todo.pop_back();
      for (int k = 0; k < 3; ++k) {
        const index_t g = r.topo.opposite_face(f, k);
        if (g >= 0 && owner[g] == static_cast<index_t>(u) && std::find(seen.begin(), seen.end(), g) == seen.end())
          seen.push_back(g), todo.push_back(g);
      }
    }
    EXPECT_EQ(seen.size(), x.patch.size());
  }
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) EXPECT_EQ(r.patch_of_face[f], owner[f]);
}

// S = (b0 - b2) b2 - b1 (b1 - b3) of the centre's mean Monge cubic: its sign
// is a third-order reading of the index (§3.3.1, §5.4.2: < 0 for -1/2).
double centre_S(const Detection& r, const Umbilic& u) {
  double n[3], e1[3], e2[3];
  detail::face_frame(view(r.mesh), r.monge, u.triangle, n, e1, e2);
  return detail::cubic_S(detail::mean_cubic(view(r.mesh), r.monge, u.triangle, e1, e2));
}

// For each exact umbilic, the distance to the nearest detected one; each
// detected one serves one exact umbilic at most (-1 when none is left).
std::vector<std::pair<double, index_t>> match(const std::vector<Umbilic>& found,
                                              const std::vector<std::array<double, 3>>& exact) {
  std::vector<std::pair<double, index_t>> m;
  std::vector<bool> used(found.size(), false);
  for (const auto& p : exact) {
    double best = 1e300;
    index_t at = -1;
    for (std::size_t i = 0; i < found.size(); ++i)
      if (!used[i] && distance(found[i].position.data(), p.data()) < best)
        best = distance(found[i].position.data(), p.data()), at = static_cast<index_t>(i);
    if (at >= 0) used[at] = true;
    m.emplace_back(best, at);
  }
  return m;
}

// The umbilics of a height field over [u0, u1]^2 to rounding: Newton's method
// on the traceless part W of the shape operator, in the tangent frame (e1 = the
// x axis projected, e2 = n x e1), as a function of (u, v), from a grid of
// seeds; the index is the sign of det dW/d(u, v) over 2 (the principal
// directions turn by half the turning of W).
struct ExactUmbilic {
  std::array<double, 3> position;
  double index;
};
void traceless(const HeightField& f, double u, double v, double w[2]) {
  const ExactQuantities q = exact_quantities(f, u, v);
  const double* n = q.n;
  double e1[3] = {1 - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= l;
  const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
  const double c = q.d1[0] * e1[0] + q.d1[1] * e1[1] + q.d1[2] * e1[2];
  const double s = q.d1[0] * e2[0] + q.d1[1] * e2[1] + q.d1[2] * e2[2];
  const double g = (q.k1 - q.k2) / 2;
  w[0] = g * (c * c - s * s);
  w[1] = g * 2 * c * s;
}
std::vector<ExactUmbilic> exact_umbilics(const HeightField& f, double u0, double u1) {
  std::vector<ExactUmbilic> found;
  const int seeds = 40;
  for (int i = 0; i <= seeds; ++i)
    for (int j = 0; j <= seeds; ++j) {
      const double pad = 0.05 * (u1 - u0);
      double u = u0 - pad + (u1 - u0 + 2 * pad) * i / seeds, v = u0 - pad + (u1 - u0 + 2 * pad) * j / seeds;
      bool converged = false;
      double det = 0;
      for (int it = 0; it < 50 && !converged; ++it) {
        double w[2], a[2], b[2], c[2], d[2];
        const double h = 1e-6;
        traceless(f, u, v, w);
        traceless(f, u + h, v, a), traceless(f, u - h, v, b), traceless(f, u, v + h, c), traceless(f, u, v - h, d);
        const double J[4] = {(a[0] - b[0]) / (2 * h), (c[0] - d[0]) / (2 * h), (a[1] - b[1]) / (2 * h),
                             (c[1] - d[1]) / (2 * h)};
        det = J[0] * J[3] - J[1] * J[2];
        if (std::hypot(w[0], w[1]) < 1e-11) converged = true;
        double du = -(J[3] * w[0] - J[1] * w[1]) / det, dv = -(-J[2] * w[0] + J[0] * w[1]) / det;
        const double step = std::hypot(du, dv), most = 0.05 * (u1 - u0);
        if (step > most) du *= most / step, dv *= most / step;
        if (!converged) u += du, v += dv;
      }
      if (!converged || u < u0 || u > u1 || v < u0 || v > u1) continue;
      if (std::none_of(found.begin(), found.end(), [&](const ExactUmbilic& e) {
            return std::hypot(e.position[0] - u, e.position[1] - v) < 1e-7;
          }))
        found.push_back({{u, v, f.value(u, v)}, det > 0 ? 0.5 : -0.5});
    }
  return found;
}

// The Monge cubic at (u, v) of a height field, from a degree-4 jet fitted to
// exact samples on a tiny grid around it (degree 6, step 5e-4: converged to
// about 6 digits): a reference for the classification.
detail::Cubic exact_cubic(const HeightField& f, double u, double v, double& index_check) {
  std::vector<double> pts{u, v, f.value(u, v)};
  const double h = 5e-4;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (i || j) pts.insert(pts.end(), {u + i * h, v + j * h, f.value(u + i * h, v + j * h)});
  JetOptions o;
  o.degree = 6;
  JetFitter fitter(o);
  MongeForm m;
  const double up[3] = {0, 0, 1};
  fitter.fit(pts, up, m);
  index_check = m.k1 - m.k2;
  return {m.b[0], m.b[1], m.b[2], m.b[3]};
}

TriMesh moved(const TriMesh& m) {
  // A rotation (unit quaternion) and a translation.
  const double q[4] = {0.8, 0.2, -0.4, 0.4};
  const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / l, x = q[1] / l, y = q[2] / l, z = q[3] / l;
  const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  TriMesh out = m;
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    for (int i = 0; i < 3; ++i)
      out.positions[3 * v + i] = R[3 * i] * m.positions[3 * v] + R[3 * i + 1] * m.positions[3 * v + 1] +
                                 R[3 * i + 2] * m.positions[3 * v + 2] + (i == 0 ? 0.3 : i == 1 ? -1.1 : 2.0);
  return out;
}

}  // namespace

// ------------------------------------------------------------------ cubics
TEST(UmbilicCubics, InvariantsDoNotDependOnTheTangentFrame) {
  const detail::Cubic b{0.7, -1.3, 0.4, 2.1};
  for (const double phi : {0.3, 1.7, 3.0, -2.2}) {
    const double c = std::cos(phi), s = std::sin(phi);
    for (const double flip : {1.0, -1.0}) {  // a rotation, then also a reflection
      const detail::Cubic r = detail::substitute(b, c, s, -flip * s, flip * c);
      EXPECT_NEAR(detail::cubic_discriminant(r), detail::cubic_discriminant(b), 1e-12);
      EXPECT_NEAR(detail::cubic_discriminant(detail::jacobian_cubic(r)),
                  detail::cubic_discriminant(detail::jacobian_cubic(b)), 1e-12);
      EXPECT_NEAR(detail::cubic_S(r), detail::cubic_S(b), 1e-12);
      EXPECT_NEAR(detail::cubic_T(r), detail::cubic_T(b), 1e-12);
    }
  }
  // x^3 - 3 x y^2 = Re(zeta^3): three real factor lines (D4-, a star, symmetric).
  const detail::UmbilicClass star = detail::classify_umbilic({1, 0, -1, 0}, -0.5);
  EXPECT_EQ(star.ridges, 3);
  EXPECT_LT(star.S, 0);
  EXPECT_EQ(star.kind, UmbilicKind::star);
  // x^3 + 3 x y^2: one real factor line.
  EXPECT_EQ(detail::classify_umbilic({1, 0, 1, 0}, 0.5).ridges, 1);
}

// ------------------------------------------------------------------ ellipsoid
TEST(FindUmbilics, EllipsoidFourLemonsAtTheClosedForm) {
  const Ellipsoid e(1, 0.8, 0.6);
  const auto exact = e.umbilics();
  for (const std::size_t vertices : {10000u, 40000u}) {
    const Detection r = detect(ellipsoid_mesh(e, ellipsoid_frequency(vertices)));
    SCOPED_TRACE(r.mesh.num_vertices());
    ASSERT_EQ(r.umbilics.size(), 4u);
    const auto m = match(r.umbilics, exact);
    double worst = 0;
    for (const auto& [d, i] : m) {
      ASSERT_GE(i, 0);
      EXPECT_LT(d, 0.01 * r.size);
      worst = std::max(worst, d / r.size);
    }
    for (const Umbilic& u : r.umbilics) {
      EXPECT_EQ(u.index, 0.5);
      EXPECT_EQ(u.kind, UmbilicKind::lemon);
      EXPECT_EQ(u.ridges, 1);
    }
    EXPECT_EQ(index_sum(r.umbilics), 2.0);
    expect_disjoint_disks(r);
    std::printf("[ ellipsoid %zu vertices ] 4 umbilics, worst position error %.3g %% of the size, %.3f s\n",
                r.mesh.num_vertices(), 100 * worst, r.seconds);
  }
}

// ------------------------------------------------------------------ Bézier
TEST(FindUmbilics, BezierEightUmbilicsThreeOfThemThreeRidge) {
  const HeightField f = HeightField::from_name("bezier");
  TriMesh mesh = height_field_grid(f, 0, 1, 0, 1, 245, 245);
  // The exact umbilics in [0,1]^2 (Table 7.1: 8 real roots of S_u in the domain).
  const std::vector<ExactUmbilic> reference = exact_umbilics(f, 0, 1);
  std::vector<std::array<double, 3>> exact;
  for (const ExactUmbilic& u : reference) exact.push_back(u.position);
  ASSERT_EQ(exact.size(), 8u);

  const Detection r = detect(std::move(mesh));
  ASSERT_EQ(r.umbilics.size(), 8u);
  const auto m = match(r.umbilics, exact);
  int three = 0, exact_three = 0, exact_symmetric = 0;
  double worst = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    const auto [d, i] = m[k];
    ASSERT_GE(i, 0);
    EXPECT_LT(d, 0.01 * r.size) << "umbilic at " << exact[k][0] << ", " << exact[k][1];
    worst = std::max(worst, d / r.size);
    const Umbilic& u = r.umbilics[i];
    EXPECT_EQ(u.index, reference[k].index);
    double gap = 0;
    const detail::UmbilicClass c =
        detail::classify_umbilic(exact_cubic(f, exact[k][0], exact[k][1], gap), reference[k].index);
    EXPECT_LT(gap, 1e-4);
    EXPECT_EQ(u.ridges, c.ridges) << "umbilic at " << exact[k][0] << ", " << exact[k][1];
    EXPECT_EQ(u.kind, c.kind) << "umbilic at " << exact[k][0] << ", " << exact[k][1];
    // The symmetry only where T is clearly away from 0 (relative to |b|^2).
    const detail::Cubic b = exact_cubic(f, exact[k][0], exact[k][1], gap);
    const double b2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3];
    if (c.ridges == 3 && std::abs(c.T) > 0.05 * b2) EXPECT_EQ(u.symmetric, c.symmetric);
    EXPECT_EQ(c.S < 0, reference[k].index < 0);  // S and the index agree, exactly
    EXPECT_EQ(centre_S(r, u) < 0, u.index < 0);  // and on the mesh
    three += u.ridges == 3;
    exact_three += c.ridges == 3;
    exact_symmetric += c.symmetric;
    std::printf("[ bezier ] exact (%.4f, %.4f) index %+.1f %s %d-ridge%s (D %.3g U %.3g S %.3g T %.3g) | found: "
                "error %.2g %% of the size, %s %d-ridge%s\n",
                exact[k][0], exact[k][1], reference[k].index, to_string(c.kind), c.ridges,
                c.ridges == 3 ? (c.symmetric ? " symmetric" : " unsymmetric") : "", c.D, c.U, c.S, c.T, 100 * d / r.size,
                to_string(u.kind), u.ridges, u.ridges == 3 ? (u.symmetric ? " symmetric" : " unsymmetric") : "");
  }
  EXPECT_EQ(exact_three, 3);  // the thesis's counts (§7.9.1): 3 of 8 are 3-ridge,
  EXPECT_EQ(exact_symmetric, 2);  // the bottom-left one unsymmetric (Fig. 7.6)
  EXPECT_EQ(three, 3);
  expect_disjoint_disks(r);

  // Timings, and results independent of the number of threads.
  for (const int threads : {1, 2}) {
    RidgeOptions o;
    o.threads = threads;
    std::vector<index_t> pof;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Umbilic> u = find_umbilics(view(r.mesh), r.topo, r.monge, o, pof);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ bezier %zu vertices ] find_umbilics with %d thread(s): %.4f s\n", r.mesh.num_vertices(), threads, s);
    ASSERT_EQ(u.size(), r.umbilics.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      EXPECT_EQ(u[i].triangle, r.umbilics[i].triangle);
      EXPECT_EQ(u[i].patch, r.umbilics[i].patch);
    }
    EXPECT_EQ(pof, r.patch_of_face);
  }
  std::printf("[ bezier ] worst position error %.3g %% of the size\n", 100 * worst);

  // A coarser grid, its points moved at random by up to 0.9 of a step (§4.7.1).
  const Detection p = detect(height_field_grid(f, 0, 1, 0, 1, 120, 120, 0.9, 7));
  ASSERT_EQ(p.umbilics.size(), 8u);
  const auto mp = match(p.umbilics, exact);
  double worst_p = 0;
  int three_p = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    ASSERT_GE(mp[k].second, 0);
    EXPECT_LT(mp[k].first, 0.01 * p.size);
    EXPECT_EQ(p.umbilics[mp[k].second].index, reference[k].index);
    worst_p = std::max(worst_p, mp[k].first / p.size);
    three_p += p.umbilics[mp[k].second].ridges == 3;
  }
  EXPECT_EQ(three_p, 3);
  expect_disjoint_disks(p);
  std::printf("[ bezier perturbed %zu vertices ] 8 umbilics, worst position error %.3g %% of the size\n",
              p.mesh.num_vertices(), 100 * worst_p);
}

// ------------------------------------------------------------------ blend
TEST(FindUmbilics, BlendSixPlusHalfTwoMinusHalfAndRigidMotion) {
  const EllipsoidBlend b;
  const TriMesh mesh = blend_mesh(b, blend_criteria(40000));
  std::vector<std::array<double, 3>> exact;
  std::vector<double> exact_index;
  for (const ImplicitUmbilic& u : find_umbilics(b, mesh)) exact.push_back(u.position), exact_index.push_back(u.index);
  ASSERT_EQ(exact.size(), 8u);

  const Detection r = detect(mesh);
  int plus = 0, minus = 0;
  for (const Umbilic& u : r.umbilics) (u.index > 0 ? plus : minus) += 1;
  EXPECT_EQ(plus, 6);
  EXPECT_EQ(minus, 2);
  EXPECT_EQ(index_sum(r.umbilics), 2.0);
  const auto m = match(r.umbilics, exact);
  double worst = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    ASSERT_GE(m[k].second, 0);
    EXPECT_LT(m[k].first, 0.01 * r.size);
    const Umbilic& u = r.umbilics[m[k].second];
    EXPECT_EQ(u.index, exact_index[k]);
    EXPECT_EQ(centre_S(r, u) < 0, u.index < 0);
    worst = std::max(worst, m[k].first / r.size);
    std::printf("[ blend ] exact (%.4f, %.4f, %.4f) index %+.1f | found: error %.2g %% of the size, %s %d-ridge, S %.3g\n",
                exact[k][0], exact[k][1], exact[k][2], exact_index[k], 100 * m[k].first / r.size, to_string(u.kind),
                u.ridges, centre_S(r, u));
  }
  expect_disjoint_disks(r);
  std::printf("[ blend %zu vertices ] %d umbilics +1/2, %d -1/2, worst position error %.3g %% of the size, %.3f s\n",
              r.mesh.num_vertices(), plus, minus, 100 * worst, r.seconds);

  // The alternative ranking (zero of the interpolated traceless shape
  // operator) finds the same umbilics, nearer: the mean of k1 - k2 is biased
  // where it grows much faster in one direction than in the other.
  {
    std::vector<index_t> pof;
    const std::vector<Umbilic> u =
        detail::find_umbilics(view(r.mesh), r.topo, r.monge, RidgeOptions{}, detail::UmbilicCriterion::interpolated_zero, pof);
    ASSERT_EQ(u.size(), 8u);
    const auto mi = match(u, exact);
    double worst_i = 0;
    for (std::size_t k = 0; k < exact.size(); ++k) {
      ASSERT_GE(mi[k].second, 0);
      EXPECT_EQ(u[mi[k].second].index, exact_index[k]);
      worst_i = std::max(worst_i, mi[k].first / r.size);
    }
    EXPECT_LT(worst_i, 0.005);
    std::printf("[ blend ] interpolated-zero ranking: worst position error %.3g %% of the size\n", 100 * worst_i);
  }

  // A rigid motion of the mesh moves the umbilics with it.
  const Detection s = detect(moved(mesh));
  ASSERT_EQ(s.umbilics.size(), r.umbilics.size());
  std::vector<std::array<double, 3>> expected;
  for (const Umbilic& u : r.umbilics) {
    TriMesh p;
    p.positions.assign(u.position.begin(), u.position.end());
    const TriMesh q = moved(p);
    expected.push_back({q.positions[0], q.positions[1], q.positions[2]});
  }
  const auto mm = match(s.umbilics, expected);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_GE(mm[k].second, 0);
    EXPECT_LT(mm[k].first, 1e-9 * r.size);
    EXPECT_EQ(s.umbilics[mm[k].second].index, r.umbilics[k].index);
    EXPECT_EQ(s.umbilics[mm[k].second].ridges, r.umbilics[k].ridges);
  }
}

// ------------------------------------------------------------------ torus
TEST(FindUmbilics, TorusIndicesSumToZero) {
  const Torus t(1, 0.4);
  const auto res = torus_resolution(t, 20000);
  const Detection r = detect(torus_mesh(t, res[0], res[1]));
  EXPECT_EQ(index_sum(r.umbilics), 0.0);
  expect_disjoint_disks(r);
  std::printf("[ torus %zu vertices ] %zu umbilics\n", r.mesh.num_vertices(), r.umbilics.size());
}

// ------------------------------------------------------------------ contracts
TEST(FindUmbilics, PatchesAreDisksAndUnusableVerticesDisqualify) {
  const Ellipsoid e(1, 0.8, 0.6);
  Detection r = detect(ellipsoid_mesh(e, 12));
  ASSERT_EQ(r.umbilics.size(), 4u);
  // Every triangle's patch is a disk, whatever the size.
  const detail::UmbilicFaceData data = detail::umbilic_face_data(view(r.mesh), r.monge, 1);
  detail::PatchGrower grower(view(r.mesh), r.topo, data.centroid);
  std::vector<index_t> cycle;
  for (const double size : {1.0, 3.0, 6.0})
    for (std::size_t t = 0; t < r.mesh.num_faces(); t += 7) {
      ASSERT_TRUE(grower.grow(static_cast<index_t>(t), size));
      EXPECT_EQ(detail::euler_characteristic(view(r.mesh), grower.faces()), 1);
      EXPECT_TRUE(grower.contour(cycle));
    }
  // A failed vertex at an umbilic's centre removes that umbilic.
  const index_t v = r.mesh.triangles[3 * r.umbilics[0].triangle];
  set_nan(r.monge[v]);
  r.monge[v].flags = monge_flag::failed;
  std::vector<index_t> pof;
  const std::vector<Umbilic> u = find_umbilics(view(r.mesh), r.topo, r.monge, RidgeOptions{}, pof);
  for (const Umbilic& x : u)
    for (const index_t f : x.patch)
      for (int k = 0; k < 3; ++k) EXPECT_NE(r.mesh.triangles[3 * f + k], v);
  EXPECT_THROW(find_umbilics(view(r.mesh), r.topo, std::span<const MongeForm>(r.monge).first(3), RidgeOptions{}, pof),
               std::invalid_argument);
}

TEST(FindUmbilics, NonManifoldEdgesActAsBoundary) {
  // Fins (a third triangle on an edge) on every 40th face away from the
  // umbilics; the Monge forms are those of the clean mesh, the apex copying
  // one of its base vertices. A fin's base edge is non-manifold: the two
  // surface triangles on it are no longer glued. The patches stay disks, never
  // glue across such an edge, and the umbilics are still found.
  const Ellipsoid e(1, 0.8, 0.6);
  Detection r;
  r.mesh = ellipsoid_mesh(e, ellipsoid_frequency(10000));
  r.monge = estimate_mesh(r.mesh, EstimateOptions{});
  const auto exact = e.umbilics();
  r.size = bounding_box_diagonal(r.mesh.positions);
  const std::size_t nf = r.mesh.num_faces();
  for (std::size_t f = 0; f < nf; f += 40) {
    const index_t a = r.mesh.triangles[3 * f], b = r.mesh.triangles[3 * f + 1];
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = (r.mesh.positions[3 * a + k] + r.mesh.positions[3 * b + k]) / 2;
    bool near = false;
    for (const auto& p : exact) near |= distance(c, p.data()) < 0.05 * r.size;
    if (near) continue;
    for (int k = 0; k < 3; ++k) r.mesh.positions.push_back(1.05 * c[k]);
    r.monge.push_back(r.monge[a]);
    r.mesh.triangles.insert(r.mesh.triangles.end(), {b, a, static_cast<index_t>(r.mesh.num_vertices() - 1)});
  }
  r.topo = edge_topology(view(r.mesh));
  r.umbilics = find_umbilics(view(r.mesh), r.topo, r.monge, RidgeOptions{}, r.patch_of_face);
  std::size_t fins = 0;
  for (const unsigned char x : r.topo.non_manifold) fins += x;
  EXPECT_GT(fins, 100u);
  expect_disjoint_disks(r);
  for (const Umbilic& u : r.umbilics) {
    std::map<index_t, int> on;  // patch faces per non-manifold edge
    for (const index_t f : u.patch)
      for (int k = 0; k < 3; ++k)
        if (const index_t x = r.topo.face_edges[3 * f + k]; r.topo.non_manifold[x]) ++on[x];
    for (const auto& [x, count] : on) EXPECT_EQ(count, 1) << "a patch glued across a non-manifold edge";
  }
  ASSERT_EQ(r.umbilics.size(), 4u);
  const auto mt = match(r.umbilics, exact);
  for (const auto& [d, i] : mt) {
    ASSERT_GE(i, 0);
    EXPECT_LT(d, 0.01 * r.size);
    EXPECT_EQ(r.umbilics[i].index, 0.5);
  }
  // The patch of every triangle (fins included), of several sizes.
  const detail::UmbilicFaceData data = detail::umbilic_face_data(view(r.mesh), r.monge, 1);
  detail::PatchGrower grower(view(r.mesh), r.topo, data.centroid);
  std::vector<index_t> cycle;
  std::size_t crossing = 0;
  for (const double size : {3.0, 6.0})
    for (std::size_t t = 0; t < r.mesh.num_faces(); t += 5) {
      ASSERT_TRUE(grower.grow(static_cast<index_t>(t), size));
      const auto& pf = grower.faces();
      ASSERT_EQ(detail::euler_characteristic(view(r.mesh), pf), 1);
      ASSERT_TRUE(grower.contour(cycle));
      std::map<index_t, int> on;
      for (const index_t f : pf)
        for (int k = 0; k < 3; ++k)
          if (const index_t x = r.topo.face_edges[3 * f + k]; r.topo.non_manifold[x]) ++on[x];
      for (const auto& [x, count] : on) ASSERT_EQ(count, 1);
      crossing += !on.empty();
    }
  EXPECT_GT(crossing, 1000u);  // many patches reach a fin's edge
}
