#include "summary.hpp"

#include <jetridge/warnings.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

std::size_t fitted_vertices(std::span<const jetridge::MongeForm> q) {
  std::size_t n = 0;
  for (const jetridge::MongeForm& m : q) n += std::isfinite(m.k1) && std::isfinite(m.k2);
  return n;
}

void print_summary(std::FILE* out, const RunSummary& s, std::span<const jetridge::MongeForm> q) {
  using namespace jetridge;
  std::size_t lowered = 0, added = 0, ill = 0, failed = 0, isolated = 0;
  double kmin = std::numeric_limits<double>::infinity(), kmax = -kmin, cond_sum = 0;
  std::size_t ok = 0;
  for (const MongeForm& m : q) {
    lowered += (m.flags & monge_flag::degree_lowered) != 0;
    added += (m.flags & monge_flag::points_added) != 0;
    ill += (m.flags & monge_flag::ill_conditioned) != 0;
    failed += (m.flags & monge_flag::failed) != 0;
    isolated += (m.flags & monge_flag::isolated) != 0;
    if (std::isfinite(m.k1) && std::isfinite(m.k2)) {
      kmin = std::min(kmin, m.k2);
      kmax = std::max(kmax, m.k1);
      cond_sum += m.condition;
      ++ok;
    }
  }
  const auto rule = resolved_neighborhood(s.options);
  const char* kind = s.point_cloud ? "nearest"
                     : rule.kind == NeighborhoodRule::Kind::rings ? "rings"
                     : rule.kind == NeighborhoodRule::Kind::exactly ? "exactly"
                                                                    : "more than";
  const int amount = s.point_cloud ? (s.options.neighborhood.count > 0 ? s.options.neighborhood.count
                                                                       : default_point_cloud_k(s.options.jet))
                     : rule.kind == NeighborhoodRule::Kind::rings ? rule.rings
                                                                  : rule.count;
  std::fprintf(out, "input      %s: %zu vertices, %zu faces\n", s.input.c_str(), s.vertices, s.faces);
  std::fprintf(out, "jet        degree %d, Monge order %d, %s, frame %s, neighbourhood %s %d\n", s.options.jet.degree,
               s.options.jet.monge_degree, s.options.jet.scheme == FitScheme::interpolation ? "interpolation" : "approximation",
               s.options.jet.frame == FitFrame::axis ? "axis" : "pca", kind, amount);
  if (ok == 0)
    std::fprintf(out, "curvature  none: no vertex has curvatures (%zu failed, %zu with a plane fit: a normal only)\n",
                 failed, q.size() - failed - isolated);
  else
    std::fprintf(out, "curvature  k2 min %.6g, k1 max %.6g, mean condition %.3g, over %zu of %zu vertices\n", kmin, kmax,
                 cond_sum / ok, ok, q.size());
  std::fprintf(out, "flags      %zu degree lowered, %zu points added, %zu ill-conditioned, %zu failed, %zu isolated\n",
               lowered, added, ill, failed, isolated);
  std::fprintf(out, "time       read %.3fs, fit %.3fs (%.2f us/vertex, %.0f vertices/s), write %.3fs\n", s.read_s, s.fit_s,
               s.vertices ? 1e6 * s.fit_s / s.vertices : 0.0, s.fit_s > 0 ? s.vertices / s.fit_s : 0.0, s.write_s);
  std::fprintf(out, "output     %s\n", s.output.c_str());
}

void print_warning(const char* command, const std::string& w) {
  const std::string_view id = jetridge::warning_id(w);
  const std::string text = id.empty() ? w : w.substr(id.size() + 2);
  std::fprintf(stderr, "jetridge %s: warning [%s]: %s\n", command, id.empty() ? "?" : std::string(id).c_str(), text.c_str());
}
