// Measured convergence orders: least-squares slopes of log(error) against log(h).
#include <jetridge/study.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <tuple>

namespace jetridge {

const char* quantity_name(StudyQuantity q) {
  switch (q) {
    case StudyQuantity::normal: return "normal";
    case StudyQuantity::kmin: return "kmin";
    case StudyQuantity::kmax: return "kmax";
  }
  return "?";
}

double least_squares_slope(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : kNaN;
}

namespace {

std::pair<double, double> errors(const ConvergenceRow& r, StudyQuantity q) {
  switch (q) {
    case StudyQuantity::normal: return {r.err_normal_avg, r.err_normal_max};
    case StudyQuantity::kmin: return {r.err_kmin_avg, r.err_kmin_max};
    case StudyQuantity::kmax: return {r.err_kmax_avg, r.err_kmax_max};
  }
  return {kNaN, kNaN};
}

}  // namespace

std::vector<ConvergenceSlope> convergence_slopes(std::span<const ConvergenceRow> rows, int h_exponent_min,
                                                 int h_exponent_max, double noise_floor) {
  // Group the sweep rows, keeping the order in which groups first appear.
  using Key = std::tuple<std::string, FitScheme, int>;
  std::map<Key, std::vector<const ConvergenceRow*>> groups;
  std::vector<Key> order;
  for (const ConvergenceRow& r : rows) {
    if (r.h_exponent < h_exponent_min || r.h_exponent > h_exponent_max) continue;
    Key k{r.surface, r.scheme, r.degree};
    auto [it, fresh] = groups.try_emplace(k);
    if (fresh) order.push_back(k);
    it->second.push_back(&r);
  }
  std::vector<ConvergenceSlope> out;
  for (const Key& k : order) {
    const auto& group = groups[k];
    for (StudyQuantity q : {StudyQuantity::normal, StudyQuantity::kmin, StudyQuantity::kmax}) {
      ConvergenceSlope s;
      std::tie(s.surface, s.scheme, s.degree) = k;
      s.quantity = q;
      s.expected = s.degree - (q == StudyQuantity::normal ? 1 : 2) + 1;
      if (s.expected < 1) continue;  // a degree-1 jet has no curvature
      std::vector<double> x, y, xm, ym;
      for (const ConvergenceRow* r : group) {
        if (!r->valid()) continue;
        const auto [avg, max] = errors(*r, q);
        if (std::isfinite(avg) && avg >= noise_floor) {
          x.push_back(std::log(r->h));
          y.push_back(std::log(avg));
          s.h_min = std::isnan(s.h_min) ? r->h : std::min(s.h_min, r->h);
          s.h_max = std::isnan(s.h_max) ? r->h : std::max(s.h_max, r->h);
        }
        if (std::isfinite(max) && max >= noise_floor) xm.push_back(std::log(r->h)), ym.push_back(std::log(max));
      }
      s.num_h = static_cast<int>(x.size());
      s.slope = least_squares_slope(x, y);
      s.slope_max = least_squares_slope(xm, ym);
      out.push_back(s);
    }
  }
  return out;
}

void write_slopes_csv(std::ostream& out, std::span<const ConvergenceSlope> slopes) {
  out << "surface,scheme,quantity,degree,expected,slope_avg,slope_max,num_h,h_min,h_max\n";
  auto num = [](double v, const char* fmt) {
    if (!std::isfinite(v)) return std::string("nan");
    char buf[40];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  for (const ConvergenceSlope& s : slopes)
    out << s.surface << ',' << scheme_name(s.scheme) << ',' << quantity_name(s.quantity) << ',' << s.degree << ','
        << s.expected << ',' << num(s.slope, "%.3f") << ',' << num(s.slope_max, "%.3f") << ',' << s.num_h << ','
        << num(s.h_min, "%.10g") << ',' << num(s.h_max, "%.10g") << '\n';
}

}  // namespace jetridge
