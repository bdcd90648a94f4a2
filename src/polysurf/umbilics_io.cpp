// The exact umbilics' JSON (polysurf_io.hpp).
#include <jetridge/polysurf_io.hpp>

#include <nlohmann/json.hpp>

namespace jetridge::polysurf {

namespace {

using json = nlohmann::json;

// [lo, hi] as two JSON numbers (doubles rounded outward) and as exact rational strings.
json interval(const Rational& lo, const Rational& hi) {
  const auto [l, h] = enclosing_doubles(lo, hi);
  return json::array({l, h});
}
json exact_interval(const Rational& lo, const Rational& hi) { return json::array({lo.str(), hi.str()}); }

const char* kind_name(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::height: return "height";
    case SurfaceKind::parametric: return "parametric";
    case SurfaceKind::bezier: return "bezier";
  }
  return "?";
}

}  // namespace

std::string umbilics_json(const UmbilicSet& u, const Surface& surface, const std::string& source, const Rational& width) {
  json list = json::array();
  const Rational two(2);
  for (const Umbilic& m : u.umbilics) {
    json j;
    j["u_box"] = interval(m.box.u0, m.box.u1);
    j["v_box"] = interval(m.box.v0, m.box.v1);
    j["u"] = ((m.box.u0 + m.box.u1) / two).to_double();
    j["v"] = ((m.box.v0 + m.box.v1) / two).to_double();
    if (m.ridges != 0)
      j["ridges"] = m.ridges;
    else
      j["ridges"] = nullptr;  // delta(P3) = 0 to the precision tried: not generic
    j["u_box_exact"] = exact_interval(m.box.u0, m.box.u1);
    j["v_box_exact"] = exact_interval(m.box.v0, m.box.v1);
    list.push_back(std::move(j));
  }
  const Domain& d = surface.domain;
  const json out = {{"surface", source},
                    {"kind", kind_name(surface.kind)},
                    {"domain", {d.u0.str(), d.u1.str(), d.v0.str(), d.v1.str()}},
                    {"width", width.str()},
                    {"complex", u.complex_solutions},
                    {"real", u.real_solutions},
                    {"in_domain", u.in_domain},
                    {"umbilics", std::move(list)},
                    {"method", u.method},
                    {"resultant_degree", u.resultant_degree},
                    {"eliminant_degree", u.eliminant_degree},
                    {"seconds", u.seconds}};
  return out.dump(2) + "\n";
}

}  // namespace jetridge::polysurf
