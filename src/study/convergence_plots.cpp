// The study's figures, one SVG per thesis figure (Figs. 4.6–4.23).
#include <jetridge/study.hpp>

#include "study/svg_plot.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace jetridge {
namespace {

double error_of(const ConvergenceRow& r, StudyQuantity q, bool max) {
  switch (q) {
    case StudyQuantity::normal: return max ? r.err_normal_max : r.err_normal_avg;
    case StudyQuantity::kmin: return max ? r.err_kmin_max : r.err_kmin_avg;
    case StudyQuantity::kmax: return max ? r.err_kmax_max : r.err_kmax_avg;
  }
  return kNaN;
}

const char* scheme_word(FitScheme s) { return s == FitScheme::interpolation ? "interpolation" : "approximation"; }
const char* model_word(const std::string& surface) { return surface == "poly" ? "Polynomial" : "Exponential"; }
const char* quantity_title(StudyQuantity q) {
  return q == StudyQuantity::normal ? "normal" : q == StudyQuantity::kmin ? "k_min" : "k_max";
}

std::string fig_name(int number) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "fig4_%02d", number);
  return buf;
}

// Error vs h, one line per degree (Figs. 4.6–4.11).
svg::Plot error_vs_h(std::span<const ConvergenceRow> rows, std::span<const ConvergenceSlope> slopes,
                     const std::string& surface, FitScheme scheme, StudyQuantity q, int h_min, int h_max) {
  svg::Plot p;
  p.x = {"grid step h", true, {}, {}};
  p.y = {q == StudyQuantity::normal ? "average sin(n, n^)" : "average relative error", true, {}, {}};
  for (int e = h_min; e <= h_max; ++e) {
    p.x.ticks.push_back(std::ldexp(1.0, -e));
    p.x.tick_labels.push_back("2^-" + std::to_string(e));
  }
  for (int n = 1; n <= max_jet_degree; ++n) {
    svg::Series s;
    for (const ConvergenceRow& r : rows)
      if (r.surface == surface && r.scheme == scheme && r.degree == n && r.h_exponent >= h_min && r.h_exponent <= h_max) {
        s.x.push_back(r.h);
        s.y.push_back(error_of(r, q, false));
      }
    if (s.x.empty()) continue;
    char label[64];
    std::snprintf(label, sizeof label, "n=%d", n);
    for (const ConvergenceSlope& sl : slopes)
      if (sl.surface == surface && sl.scheme == scheme && sl.quantity == q && sl.degree == n && std::isfinite(sl.slope))
        std::snprintf(label, sizeof label, "n=%d  slope %.2f (%d)", n, sl.slope, sl.expected);
    s.label = label;
    s.color = n - 1;
    p.series.push_back(std::move(s));
  }
  return p;
}

// Errors vs degree at the fixed h (Figs. 4.12, 4.13, 4.18, 4.19).
svg::Plot errors_vs_degree(std::span<const ConvergenceRow> rows, const std::string& surface, FitScheme scheme, int e) {
  svg::Plot p;
  p.x = {"degree n", false, {}, {}};
  p.y = {"error (sin angle / relative)", true, {}, {}};
  for (int n = 1; n <= max_jet_degree; ++n) p.x.ticks.push_back(n), p.x.tick_labels.push_back(std::to_string(n));
  int color = 0;
  for (StudyQuantity q : {StudyQuantity::normal, StudyQuantity::kmin, StudyQuantity::kmax}) {
    for (bool max : {false, true}) {
      svg::Series s;
      s.label = std::string(quantity_title(q)) + (max ? " max" : " average");
      s.color = color;
      s.dashed = max;
      for (const ConvergenceRow& r : rows)
        if (r.surface == surface && r.scheme == scheme && r.h_exponent == e) {
          s.x.push_back(r.degree);
          s.y.push_back(error_of(r, q, max));
        }
      if (!s.x.empty()) p.series.push_back(std::move(s));
    }
    ++color;
  }
  return p;
}

// Conditioning or least singular value vs degree (Figs. 4.14–4.17, 4.20–4.23).
svg::Plot conditioning_vs_degree(std::span<const ConvergenceRow> rows, const std::string& surface, FitScheme scheme,
                                 int e, bool sigma) {
  svg::Plot p;
  p.x = {"degree n", false, {}, {}};
  p.y = {sigma ? "average least singular value" : "average condition number", true, {}, {}};
  for (int n = 1; n <= max_jet_degree; ++n) p.x.ticks.push_back(n), p.x.tick_labels.push_back(std::to_string(n));
  svg::Series s;
  s.label = sigma ? "sigma_min" : "kappa";
  for (const ConvergenceRow& r : rows)
    if (r.surface == surface && r.scheme == scheme && r.h_exponent == e) {
      s.x.push_back(r.degree);
      s.y.push_back(sigma ? r.sigma_min_avg : r.cond_avg);
    }
  if (!s.x.empty()) p.series.push_back(std::move(s));
  return p;
}

bool has_data(const svg::Plot& p) {
  for (const auto& s : p.series)
    for (double y : s.y)
      if (std::isfinite(y) && y > 0) return true;
  return false;
}

}  // namespace

std::vector<std::string> write_convergence_plots(std::span<const ConvergenceRow> rows,
                                                 std::span<const ConvergenceSlope> slopes, const std::string& dir,
                                                 int h_min, int h_max) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  auto emit = [&](svg::Plot p, int number, const std::string& stem, const std::string& caption) {
    if (!has_data(p)) return;
    p.title = "Fig. 4." + std::to_string(number) + ": " + caption;
    const std::string path = (std::filesystem::path(dir) / (fig_name(number) + "_" + stem + ".svg")).string();
    svg::write(p, path);
    written.push_back(path);
  };

  int number = 6;
  for (StudyQuantity q : {StudyQuantity::normal, StudyQuantity::kmin, StudyQuantity::kmax})
    for (FitScheme scheme : {FitScheme::interpolation, FitScheme::approximation}) {
      const std::string caption = std::string("Exponential model, ") + quantity_title(q) + " vs h, " +
                                  scheme_word(scheme) + " (slope, Thm 12 order)";
      emit(error_vs_h(rows, slopes, "exp", scheme, q, h_min, h_max), number++,
           std::string("exp_") + quantity_name(q) + "_" + scheme_name(scheme), caption);
    }

  // Fixed h, against the degree: g (Figs. 4.12–4.17), then f (Figs. 4.18–4.23).
  for (const std::string surface : {"poly", "exp"}) {
    const int e = fixed_h_exponent(surface);
    const std::string h = ", h=2^-" + std::to_string(e);
    const std::string model = std::string(model_word(surface)) + " model";
    int base = surface == "poly" ? 12 : 18;
    for (FitScheme scheme : {FitScheme::interpolation, FitScheme::approximation}) {
      const int off = scheme == FitScheme::interpolation ? 0 : 1;
      const std::string sch = scheme_name(scheme);
      emit(errors_vs_degree(rows, surface, scheme, e), base + off, surface + "_errors_vs_degree_" + sch,
           model + ", errors vs degree, " + scheme_word(scheme) + h);
      emit(conditioning_vs_degree(rows, surface, scheme, e, false), base + 2 + off, surface + "_condition_" + sch,
           model + ", conditioning vs degree, " + scheme_word(scheme) + h);
      emit(conditioning_vs_degree(rows, surface, scheme, e, true), base + 4 + off, surface + "_sigma_min_" + sch,
           model + ", least singular value vs degree, " + scheme_word(scheme) + h);
    }
  }
  return written;
}

}  // namespace jetridge
