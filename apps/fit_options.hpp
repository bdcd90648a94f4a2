// Command-line options shared by the commands that fit jets.
#pragma once

#include <jetridge/differential_quantities.hpp>

#include "cli_checks.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

struct FitCliOptions {
  int degree = 4;
  int monge_degree = -1;  // -1: min(degree, 4)
  std::string fit = "approx";
  std::string frame = "pca";
  int rings = 0;
  int neighbors = 0;
  std::string radius = "auto";  // "R" (model units), "Rx" (mean edge lengths) or "auto"
  CLI::Option* radius_option = nullptr;
  bool radius_given() const { return radius_option && radius_option->count() > 0; }
  int threads = 0;

  void add_to(CLI::App& cmd) {
    cmd.add_option("--degree,-d", degree, "Degree n of the fitted jet, 1..9 (thesis §4.2)")
        ->check(cli_checks::integer(1, 9))
        ->capture_default_str();
    cmd.add_option("--monge-degree,-m", monge_degree,
                   "Order M of the Monge coefficients, 1..4, at most the degree "
                   "(2: normal and curvatures; 3: b0..b3; 4: c0..c4, P1, P2). Default: min(degree, 4)")
        ->check(cli_checks::integer(1, 4));
    cmd.add_option("--fit", fit,
                   "approx: least squares on N > N_n points; interp: interpolation on exactly N_n = (n+1)(n+2)/2 "
                   "points (§4.2.2)")
        ->check(cli_checks::choice({"approx", "interp"}))
        ->capture_default_str();
    cmd.add_option("--frame", frame,
                   "Fitting frame: pca (z = PCA normal of the neighbourhood) or axis (z = the world axis nearest "
                   "to it, the thesis's choice, §4.6.2)")
        ->check(cli_checks::choice({"pca", "axis"}))
        ->capture_default_str();
    auto* r = cmd.add_option("--rings,-r", rings,
                             "Use exactly R whole rings of neighbours (mesh). Default: whole rings until more than "
                             "N_n points (approx) or exactly N_n points (interp)")
                  ->check(cli_checks::integer(1, 64, "rings"));
    auto* k = cmd.add_option("--neighbors,-k", neighbors,
                             "Use exactly K points: whole rings, then the nearest of the next ring (mesh, §4.6.1); "
                             "the K nearest neighbours (point cloud; default 2 N_n approx, N_n interp)")
                  ->check(cli_checks::integer(3, 100000, "points"));
    auto* rad = cmd.add_option("--radius", radius,
                               "Metric neighbourhood (mesh): the points within distance R of the vertex, reached on "
                               "the mesh inside that ball. R in model units, Rx in mean edge lengths (e.g. 3x), or "
                               "auto: the noise is measured from the fit residual and, when there is any, the largest "
                               "radius whose residual is still that of the noise is used (scans, irregular meshes); on "
                               "exact data the default rings are kept. The scale used is reported. off: the default "
                               "rings (whole rings until more than N_n points), noise or not")
                   ->check(cli_checks::format("R|Rx|auto|off", [](const std::string& t) {
                     jetridge::EstimateOptions o;
                     jetridge::apply_radius_option(t, o);
                   }))
                   ->capture_default_str();
    radius_option = rad;
    r->excludes(k);
    k->excludes(r);
    rad->excludes(r)->excludes(k);
    r->excludes(rad);
    k->excludes(rad);
    cmd.add_option("--threads,-t", threads, "Threads (0: all cores)")->check(cli_checks::integer(0, 1024, "threads"))->capture_default_str();
  }

  bool scheme_is_interp() const { return fit == "interp"; }

  jetridge::EstimateOptions resolve() const {
    jetridge::EstimateOptions o;
    o.jet.degree = degree;
    if (monge_degree > degree)
      throw std::invalid_argument("--monge-degree " + std::to_string(monge_degree) + " exceeds --degree " +
                                  std::to_string(degree) + ": a degree-n jet gives Monge coefficients up to order n");
    o.jet.monge_degree = monge_degree < 0 ? std::min(degree, 4) : monge_degree;
    o.jet.scheme = fit == "interp" ? jetridge::FitScheme::interpolation : jetridge::FitScheme::approximation;
    // Interpolation fits exactly N_n points; a rule giving another number would be cut to its first N_n
    // points in ring order, which is neither the rule asked for nor the nearest points.
    if (fit == "interp") {
      const int n_n = (degree + 1) * (degree + 2) / 2;
      if (rings > 0)
        throw std::invalid_argument("--fit interp uses exactly N_n = " + std::to_string(n_n) + " points (degree " +
                                    std::to_string(degree) + "), not --rings " + std::to_string(rings) +
                                    ": use --fit approx --rings " + std::to_string(rings) + ", or --fit interp alone");
      if (neighbors > 0 && neighbors != n_n)
        throw std::invalid_argument("--fit interp uses exactly N_n = " + std::to_string(n_n) + " points (degree " +
                                    std::to_string(degree) + "), not --neighbors " + std::to_string(neighbors) +
                                    ": use --fit approx --neighbors " + std::to_string(neighbors) +
                                    ", or --fit interp alone");
    }
    o.jet.frame = frame == "axis" ? jetridge::FitFrame::axis : jetridge::FitFrame::pca;
    if (rings > 0) o.neighborhood = {jetridge::NeighborhoodRule::Kind::rings, 0, rings};
    if (neighbors > 0) o.neighborhood = {jetridge::NeighborhoodRule::Kind::exactly, neighbors, 0};
    // The automatic scale is the default, unless a rule of its own is asked for.
    const bool own_rule = rings > 0 || neighbors > 0 || fit == "interp";
    if (!radius.empty() && (radius_given() || !own_rule)) {
      jetridge::apply_radius_option(radius, o);
      if (scheme_is_interp() && radius_given() && radius != "off")
        throw std::invalid_argument("--radius needs --fit approx: interpolation uses exactly N_n points");
    }
    o.threads = threads;
    return o;
  }
};
