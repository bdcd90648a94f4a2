// The worker threads of the exact layer free FLINT's per-thread caches when they end:
// a thousand modular subresultant calls on 2 threads (4 threads started and ended per
// call) leave the heap as it was. Without flint_cleanup() in each thread, every call
// lost the caches of its threads (about 2.5 MB per call here).
#include <jetridge/polysurf.hpp>

#include <gtest/gtest.h>

#include <malloc.h>

#include "polysurf/bivariate_solve.hpp"

namespace ps = jetridge::polysurf;

namespace {

// Bytes the allocator has handed out and not had back (small blocks and mmap'ed ones).
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

TEST(ThreadCaches, ThousandModularSubresultantCallsLeakNothing) {
  const ps::Surface s = ps::parse_surface("domain 0 1 0 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  const ps::Weingarten w = ps::weingarten(s);
  auto F = ps::detail::to_ypoly(w.B, ps::var_v), G = ps::detail::to_ypoly(w.A_minus_D(), ps::var_v);
  if (F.degree() < G.degree()) std::swap(F, G);
  ASSERT_GT(F.degree(), G.degree());
  const auto reference = ps::detail::modular_subresultants(F, G, 2, nullptr, 1);
  for (int i = 0; i < 20; ++i) ps::detail::modular_subresultants(F, G, 2, nullptr, 2);  // warm the caches
  const std::size_t before = heap_in_use();
  for (int i = 0; i < 1000; ++i) {
    const auto S = ps::detail::modular_subresultants(F, G, 2, nullptr, 2);
    if (i == 999) {  // and the result is still right
      ASSERT_EQ(S[0].c.size(), reference[0].c.size());
      for (std::size_t k = 0; k < S[0].c.size(); ++k) EXPECT_TRUE(fmpz_poly_equal(S[0].c[k].get(), reference[0].c[k].get()));
    }
  }
  const std::size_t after = heap_in_use();
  // A leak of even 1 kB per call shows as 1 MB.
  EXPECT_LT(static_cast<double>(after) - static_cast<double>(before), 1 << 20)
      << "heap grew from " << before << " to " << after << " bytes over 1000 calls";
}

}  // namespace
