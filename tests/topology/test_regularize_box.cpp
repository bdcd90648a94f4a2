// regularize_box (step 2, thesis §7.7.4) on the umbilics of the thesis's (4,4) patch, whose
// boxes the umbilics module refines on demand (Umbilic::refine): each box becomes regular with
// the umbilic's half-branches (6 for the 3-ridge ones, 2 for the 1-ridge ones) leaving by the
// top and bottom sides only, and still holds the umbilic. The other study boxes are the other
// umbilics' (S_p and S_c are not computed on this patch yet).
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include "topology/topology_detail.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace ps = jetridge::polysurf;
using ps::Rational;
using ps::VertexKind;

namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

bool inside(const ps::Box& a, const ps::Box& b) { return b.u0 <= a.u0 && a.u1 <= b.u1 && b.v0 <= a.v0 && a.v1 <= b.v1; }
bool meet(const ps::Box& a, const ps::Box& b) { return !(a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0); }

}  // namespace

TEST(RegularizeBox, BezierPatchUmbilicsBecomeRegular) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  const ps::RidgeCurve r = ps::ridge_curve(s);
  const ps::UmbilicSet us = ps::umbilics(s);
  ASSERT_EQ(us.umbilics.size(), 8u);
  std::vector<ps::StudyBox> study;
  for (const ps::Umbilic& u : us.umbilics) {
    ASSERT_TRUE(u.ridges == 1 || u.ridges == 3);
    ASSERT_TRUE(u.refine);
    study.push_back({u.box, u.ridges == 3 ? VertexKind::umbilic3 : VertexKind::umbilic1, u.refine});
  }
  const ps::Box d = ps::to_box(s.domain);
  int threes = 0;
  for (std::size_t i = 0; i < study.size(); ++i) {
    std::vector<ps::StudyBox> others = study;
    others.erase(others.begin() + static_cast<long>(i));
    const ps::topology::RegularBox rb = ps::topology::regularize_box(r.P, d, study[i], 48, false, others);
    const ps::Box& b = rb.study.box;
    std::cout << ps::to_string(study[i].kind) << " at (" << ((b.u0 + b.u1) / Rational(2)).to_double() << ", "
              << ((b.v0 + b.v1) / Rational(2)).to_double() << "): below " << rb.below << ", above " << rb.above
              << ", " << rb.rounds << " rounds, box " << (b.u1 - b.u0).to_double() << " x "
              << (b.v1 - b.v0).to_double() << "\n";
    const bool three = study[i].kind == VertexKind::umbilic3;
    threes += three;
    // Half the branches leave downward, half upward (no branch is horizontal at an umbilic of
    // this patch), and the exact counts on the sides say so, apart from regularize_box's.
    const std::size_t half = three ? 3 : 1;
    EXPECT_EQ(rb.below, static_cast<int>(half));
    EXPECT_EQ(rb.above, static_cast<int>(half));
    EXPECT_EQ(ps::topology::fibre_roots(r.P, ps::var_v, b.v0, b.u0, b.u1).size(), half);
    EXPECT_EQ(ps::topology::fibre_roots(r.P, ps::var_v, b.v1, b.u0, b.u1).size(), half);
    EXPECT_TRUE(ps::topology::fibre_roots(r.P, ps::var_u, b.u0, b.v0, b.v1).empty());
    EXPECT_TRUE(ps::topology::fibre_roots(r.P, ps::var_u, b.u1, b.v0, b.v1).empty());
    // The regular box holds a certified box of the umbilic, and meets its first one.
    EXPECT_TRUE(inside(study[i].refine(Rational(1, 1L << 62)), b));
    EXPECT_TRUE(meet(us.umbilics[i].box, b));
    for (const ps::StudyBox& o : others) EXPECT_FALSE(meet(o.box, b));
  }
  EXPECT_EQ(threes, 3);
}
