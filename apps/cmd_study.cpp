// jetridge study convergence: the convergence experiments of thesis §4.7.1 (Figs. 4.6–4.23).
#include "cli_checks.hpp"
#include "commands.hpp"

#include <jetridge/study.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace {

struct StudyArgs {
  std::string output, plots;
  std::vector<std::string> surfaces{"exp", "poly"};
  std::string degrees = "1-9", h_exponents = "2-6", frame = "pca";
  int samples = jetridge::ConvergenceSpec{}.samples, threads = 0;
  std::uint64_t seed = 1;
  bool no_fixed = false;
};

// "a-b" or "a" -> [a, b], within [lo, hi].
std::pair<int, int> parse_range(const std::string& s, const char* what, int lo, int hi) {
  const std::string bad =
      std::string(what) + " " + s + ": expected N or A-B with " + std::to_string(lo) + " <= A <= B <= " + std::to_string(hi);
  const auto dash = s.find('-', 1);
  long long a = 0, b = 0;
  if (!cli_checks::parse_integer(s.substr(0, dash), a)) throw std::invalid_argument(bad);
  b = a;
  if (dash != std::string::npos && !cli_checks::parse_integer(s.substr(dash + 1), b)) throw std::invalid_argument(bad);
  if (a < lo || b > hi || a > b) throw std::invalid_argument(bad);
  return {static_cast<int>(a), static_cast<int>(b)};
}

// One line per (surface, scheme, quantity); a column per degree: slope [Theorem 12 order].
void print_slopes(std::FILE* out, const std::vector<jetridge::ConvergenceSlope>& slopes, int nmin, int nmax) {
  std::fprintf(out, "Least-squares slopes of log(average error) vs log(h) [Theorem 12 order n-k+1]:\n");
  std::fprintf(out, "%-5s %-7s %-7s", "surf", "scheme", "qty");
  for (int n = nmin; n <= nmax; ++n) std::fprintf(out, "  %10s", ("n=" + std::to_string(n)).c_str());
  std::fprintf(out, "\n");
  // The (surface, scheme, quantity) lines, in order of first appearance.
  std::vector<const jetridge::ConvergenceSlope*> lines;
  for (const auto& s : slopes) {
    bool seen = false;
    for (const auto* l : lines) seen |= l->surface == s.surface && l->scheme == s.scheme && l->quantity == s.quantity;
    if (!seen) lines.push_back(&s);
  }
  for (const auto* l : lines) {
    std::fprintf(out, "%-5s %-7s %-7s", l->surface.c_str(), jetridge::scheme_name(l->scheme),
                 jetridge::quantity_name(l->quantity));
    for (int n = nmin; n <= nmax; ++n) {
      char cell[32] = "-";
      for (const auto& s : slopes)
        if (s.surface == l->surface && s.scheme == l->scheme && s.quantity == l->quantity && s.degree == n &&
            std::isfinite(s.slope))
          std::snprintf(cell, sizeof cell, "%5.2f [%d]", s.slope, s.expected);
      std::fprintf(out, "  %10s", cell);
    }
    std::fprintf(out, "\n");
  }
}

void run_study(const StudyArgs& a) {
  jetridge::ConvergenceSpec spec;
  spec.surfaces = a.surfaces;
  std::tie(spec.degree_min, spec.degree_max) = parse_range(a.degrees, "--degrees", 1, 9);
  std::tie(spec.h_exponent_min, spec.h_exponent_max) = parse_range(a.h_exponents, "--h-exponents", 1, 10);
  spec.frame = a.frame == "axis" ? jetridge::FitFrame::axis : jetridge::FitFrame::pca;
  spec.samples = a.samples;
  spec.seed = a.seed;
  spec.threads = a.threads;
  spec.fixed_h_runs = !a.no_fixed;
  const bool tty = isatty(STDERR_FILENO);
  if (tty)
    spec.progress = [](const std::string& what, std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\r\033[K[%3zu/%zu] %s", done, total, what.c_str());
      std::fflush(stderr);
    };

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<jetridge::ConvergenceRow> rows = jetridge::run_convergence_study(spec);
  if (tty) std::fprintf(stderr, "\r\033[K");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ofstream csv(a.output);
  if (!csv) throw std::runtime_error("cannot write " + a.output);
  jetridge::write_convergence_csv(csv, rows);
  csv.close();
  if (!csv) throw std::runtime_error("error writing " + a.output);

  const auto slopes = jetridge::convergence_slopes(rows, spec.h_exponent_min, spec.h_exponent_max);
  std::size_t invalid = 0;
  for (const auto& r : rows) invalid += !r.valid();
  std::printf("%zu runs in %.2f s (%zu without a sample vertex whose rings fit in the grid: nan in %s)\n",
              rows.size(), seconds, invalid, a.output.c_str());
  print_slopes(stdout, slopes, spec.degree_min, spec.degree_max);

  if (!a.plots.empty()) {
    const auto files = jetridge::write_convergence_plots(rows, slopes, a.plots, spec.h_exponent_min, spec.h_exponent_max);
    const std::string path = (std::filesystem::path(a.plots) / "slopes.csv").string();
    std::ofstream s(path);
    if (!s) throw std::runtime_error("cannot write " + path);
    jetridge::write_slopes_csv(s, slopes);
    std::printf("%zu figures and slopes.csv written to %s\n", files.size(), a.plots.c_str());
  }
}

}  // namespace

void register_study_command(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Reproduce the thesis's experiments");
  study->require_subcommand(1);
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = study->add_subcommand(
      "convergence",
      "Convergence of normal and principal curvature estimates (thesis §4.7.1): jets of degree n fitted on "
      "randomly perturbed grids of step h of f = 0.1 exp(2u+v-v^2) (exp) and g = 4u^2+2v^2 (poly) over "
      "[-0.5,0.5]^2, by interpolation and approximation, against the exact values. Theorem 12 predicts errors "
      "O(h^n) for the normal and O(h^(n-1)) for the curvatures. Besides the h sweep, runs h = 2^-5 (exp) and "
      "2^-7 (poly) for the error-vs-degree figures.");
  cmd->add_option("-o,--output", args->output, "CSV of errors per (surface, scheme, degree, h)")
      ->check(cli_checks::output({".csv"}))
      ->required();
  cmd->add_option("--plots", args->plots, "Directory for SVG figures (Figs. 4.6-4.23) and slopes.csv")
      ->check(cli_checks::directory());
  cmd->add_option("--surfaces", args->surfaces, "Comma-separated height fields: exp, poly")
      ->delimiter(',')
      ->check(cli_checks::choice({"exp", "poly"}))
      ->capture_default_str();
  cmd->add_option("--degrees", args->degrees, "Fitting degrees, N or A-B within 1-9")
      ->check(cli_checks::format("N|A-B", [](const std::string& t) { parse_range(t, "--degrees", 1, 9); }))
      ->capture_default_str();
  cmd->add_option("--h-exponents", args->h_exponents, "Grid steps h = 2^-e of the sweep, e as N or A-B within 1-10")
      ->check(cli_checks::format("N|A-B", [](const std::string& t) { parse_range(t, "--h-exponents", 1, 10); }))
      ->capture_default_str();
  cmd->add_option("--samples", args->samples,
                  "Sample vertices per run: grid vertices of the central square [-1/4,1/4]^2 whose rings fit in "
                  "the grid, a seeded random subset over as many independently perturbed grids as needed; 0: "
                  "those of a single grid")
      ->check(cli_checks::integer(0, 1000000, "vertices"))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the grid perturbations and sample subsets")
      ->check(cli_checks::seed())
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Threads (0: all cores)")->check(cli_checks::integer(0, 1024, "threads"));
  cmd->add_option("--frame", args->frame, "Fitting frame: pca or axis (the thesis's, §4.6.2)")
      ->check(cli_checks::choice({"pca", "axis"}))
      ->capture_default_str();
  cmd->add_flag("--no-fixed", args->no_fixed, "Skip the fixed-h runs of Figs. 4.12-4.23");
  cmd->callback([args] { run_study(*args); });
}
