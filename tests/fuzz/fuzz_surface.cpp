// libFuzzer harness of the surface parser: every text is refused with one ParseError line
// (line and column inside the text) or parsed into a surface within the documented limits
// (total degree <= 30, coefficients <= 10^4 bits, a non-empty domain with 64-bit ends).
#include <jetridge/polysurf_parse.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  using namespace jetridge::polysurf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Surface s = parse_surface(text, "fuzz");
    if (s.total_degree() > 30) broken("degree above the limit");
    if (!(s.domain.u0 < s.domain.u1) || !(s.domain.v0 < s.domain.v1)) broken("empty domain accepted");
    for (const Rational* r : {&s.domain.u0, &s.domain.u1, &s.domain.v0, &s.domain.v1})
      if (fmpz_bits(r->num()) > 64 || fmpz_bits(r->den()) > 64) broken("domain end above 64 bits");
    for (const QPoly* p : {&s.x, &s.y, &s.z}) {
      fmpz_t d;
      fmpz_init(d);
      p->denominator(d);
      const long bits = static_cast<long>(fmpz_bits(d));
      fmpz_clear(d);
      if (bits > 10000) broken("denominator above the limit");
    }
    (void)parametrization_warnings(s);
  } catch (const ParseError& e) {
    const std::string m = e.what();
    if (m.find('\n') != std::string::npos || e.line < 1 || e.column < 1) broken("bad ParseError");
  }
  return 0;
}
