// Internal to polysurf: an owning Arb ball and the ball of a rational interval, for the
// certified evaluations of signs.cpp and elimination.hpp.
#pragma once

#include <jetridge/polysurf_poly.hpp>

#include <arb.h>

namespace jetridge::polysurf::detail {

class Ball {
 public:
  Ball() { arb_init(b_); }
  ~Ball() { arb_clear(b_); }
  Ball(const Ball&) = delete;
  Ball& operator=(const Ball&) = delete;
  arb_ptr get() { return b_; }
  arb_srcptr get() const { return b_; }

 private:
  arb_t b_;
};

// The ball holding [lo, hi] (exactly lo when lo == hi).
inline void set_interval(arb_t out, const Rational& lo, const Rational& hi, slong prec) {
  arb_set_fmpq(out, lo.get(), prec);
  if (lo == hi) return;
  Ball h;
  arb_set_fmpq(h.get(), hi.get(), prec);
  arb_union(out, out, h.get(), prec);
}

}  // namespace jetridge::polysurf::detail
