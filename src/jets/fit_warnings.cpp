// Warnings on a whole fit, in words a user can act on: vertices whose fit
// was lowered, ill-conditioned, failed or unoriented, and noise that the
// neighbourhood is too small for.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/warnings.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace jetridge {

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}
}  // namespace

void FitTally::add(std::span<const MongeForm> monge) {
  vertices += monge.size();
  for (const MongeForm& m : monge) {
    if (m.flags & monge_flag::isolated) continue;
    failed += (m.flags & monge_flag::failed) != 0;
    lowered += (m.flags & monge_flag::degree_lowered) != 0 && !(m.flags & monge_flag::failed);
    ill += (m.flags & monge_flag::ill_conditioned) != 0;
    unoriented += (m.flags & monge_flag::unoriented) != 0 && !(m.flags & monge_flag::failed);
  }
}

std::vector<std::string> fit_warnings(std::span<const MongeForm> monge, const EstimateOptions& used,
                                      const ScaleChoice& scale) {
  FitTally tally;
  tally.add(monge);
  return fit_warnings(tally, used, scale);
}

std::vector<std::string> fit_warnings(const FitTally& tally, const EstimateOptions& used, const ScaleChoice& scale) {
  std::vector<std::string> out;
  const double n = static_cast<double>(tally.vertices);
  if (tally.vertices == 0) return out;
  const std::size_t lowered = tally.lowered, ill = tally.ill, failed = tally.failed, unoriented = tally.unoriented;
  if (failed > 0)
    out.push_back(warning("fit-failed", format("%.0f vertices (%.2g%%) could not be fitted (fewer than 3 usable points): their values are "
                         "NaN and they take no part in umbilics or ridges",
                         static_cast<double>(failed), 100.0 * static_cast<double>(failed) / n)));
  if (lowered > 0.01 * n)
    out.push_back(warning("degree-lowered", format("the degree was lowered at %.2g%% of the vertices (degenerate or too small neighbourhoods): "
                         "their third- and fourth-order coefficients are missing; a larger neighbourhood helps",
                         100.0 * static_cast<double>(lowered) / n)));
  if (ill > 0.01 * n)
    out.push_back(warning("ill-conditioned", format("%.2g%% of the fits are ill-conditioned (condition above 1%% of --max-condition): points "
                         "nearly on a curve or clustered",
                         100.0 * static_cast<double>(ill) / n)));
  if (unoriented > 0)
    out.push_back(warning("unoriented-normals", format("%.0f normals could not be oriented from the input (no face normals or normals given): "
                         "their sign, and so the colour of their ridges, is arbitrary",
                         static_cast<double>(unoriented))));
  if (scale.samples > 0 && scale.mean_edge > 0) {
    const double noise_per_edge = scale.noise / scale.mean_edge;
    const bool metric = used.neighborhood.kind == NeighborhoodRule::Kind::radius;
    const double r = metric ? used.neighborhood.radius : 0;
    if (scale.at_max && noise_per_edge > 0.03 && metric && std::abs(r - scale.radius) <= 1e-12 * r)
      out.push_back(warning("noise-at-largest-radius", format("noise of %.2g%% of an edge: even the largest radius tried (%.3g, %.1f mean edge lengths) "
                           "still fits to the noise; results are smoothed at that scale and may miss small features",
                           100 * noise_per_edge, r, r / scale.mean_edge)));
    else if (noise_per_edge > 0.002 && (!metric || r < 0.8 * scale.radius))
      out.push_back(warning("neighbourhood-below-noise", format("the positions carry noise of about %.2g%% of an edge, and the neighbourhood is smaller than "
                           "the noise needs (about %.1f mean edge lengths): expect spurious umbilics and short ridge "
                           "lines; try --radius auto",
                           100 * noise_per_edge, scale.radius / scale.mean_edge)));
  }
  return out;
}

void require_curvatures(std::span<const MongeForm> monge, const std::string& input) {
  std::size_t with_curvatures = 0, failed = 0;
  for (const MongeForm& m : monge) {
    with_curvatures += std::isfinite(m.k1) && std::isfinite(m.k2);
    failed += (m.flags & monge_flag::failed) != 0;
  }
  if (with_curvatures > 0) return;
  const std::string n = std::to_string(monge.size());
  if (failed == monge.size())
    throw std::runtime_error(input + ": none of the " + n +
                             " vertices could be fitted (each needs at least 3 usable points around it, not all on "
                             "a line); nothing written");
  throw std::runtime_error(input + ": no curvature at any of the " + n +
                           " vertices: too few points around each for a degree-2 jet (at least 6); nothing written");
}

}  // namespace jetridge
