// Shared pieces of the `jetridge polysurf ...` subcommands (cmd_polysurf*.cpp):
// reading a surface, progress lines for long steps, atomic outputs, stats JSON.
#pragma once

#include "cli_checks.hpp"
#include "summary.hpp"

#include <jetridge/io.hpp>
#include <jetridge/polysurf.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace polysurf_cli {

// Prints "jetridge polysurf: <step> ..." on stderr when a step has run for more than
// `after` seconds, then every 10 s while it keeps running. Steps are announced with
// step() (from the computing thread); the watcher thread only reads them.
class StepTicker {
 public:
  explicit StepTicker(double after = 1.0) : after_(after), watcher_([this] { watch(); }) {}
  ~StepTicker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    watcher_.join();
  }
  StepTicker(const StepTicker&) = delete;
  StepTicker& operator=(const StepTicker&) = delete;

  // A hard time limit (--time-limit of curve, turning): once `deadline` passes while a step
  // runs, the watcher prints one line, removes unfinished outputs and ends the process (exit 1).
  void set_deadline(std::chrono::steady_clock::time_point deadline, std::string limit_text) {
    std::lock_guard<std::mutex> lock(mutex_);
    deadline_ = deadline;
    limit_text_ = std::move(limit_text);
  }

  void step(std::string_view name) {
    std::lock_guard<std::mutex> lock(mutex_);
    name_ = name;
    started_ = Clock::now();
    reported_ = 0;
  }
  // A progress callback for polysurf::ComputeOptions.
  auto callback() {
    return [this](std::string_view name) { step(name); };
  }

 private:
  using Clock = std::chrono::steady_clock;
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      wake_.wait_for(lock, std::chrono::milliseconds(100));
      if (done_ || name_.empty()) continue;
      if (deadline_ && Clock::now() >= *deadline_) {
        std::fprintf(stderr, "jetridge: time limit of %s s reached during %s; nothing written\n", limit_text_.c_str(),
                     name_.c_str());
        std::fflush(stderr);
        jetridge::remove_unfinished_outputs();
        std::_Exit(1);
      }
      const double s = std::chrono::duration<double>(Clock::now() - started_).count();
      const double next = reported_ == 0 ? after_ : 10.0 * reported_;
      if (s >= next) {
        if (reported_ == 0)
          std::fprintf(stderr, "jetridge polysurf: %s ...\n", name_.c_str());
        else
          std::fprintf(stderr, "jetridge polysurf: %s ... still running (%.0f s)\n", name_.c_str(), s);
        std::fflush(stderr);
        ++reported_;
      }
    }
  }
  double after_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string name_;
  Clock::time_point started_;
  int reported_ = 0;
  bool done_ = false;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::string limit_text_;
  std::thread watcher_;  // last: starts after the members it reads
};

// --time-limit SECONDS: empty for none; otherwise a finite number of seconds in (0, 1e7]
// (1e7 s is about 116 days), refused with a one-line message. The deadline is `start` + SECONDS.
inline std::optional<std::chrono::steady_clock::time_point> parse_time_limit(
    const std::string& text, std::chrono::steady_clock::time_point start) {
  if (text.empty()) return std::nullopt;
  constexpr double max_seconds = 1e7;
  char* end = nullptr;
  errno = 0;
  const double seconds = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(seconds) || !(seconds > 0) || seconds > max_seconds)
    throw std::invalid_argument("--time-limit must be a number of seconds greater than 0 and at most 1e7, not '" +
                                text + "'");
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

// The surface file, its parametrization's doubts printed as warnings on stderr.
inline jetridge::polysurf::Surface read_surface(const std::string& path) {
  jetridge::polysurf::Surface s = jetridge::polysurf::read_surface_file(path);
  for (const std::string& w : jetridge::polysurf::parametrization_warnings(s))
    print_warning("polysurf", w + " (" + path + ")");
  return s;
}

// The checks of the options every polysurf subcommand shares.
inline CLI::Validator surface_file() { return cli_checks::input("surface"); }
inline CLI::Validator time_limit() { return cli_checks::number(0, 1e7, "seconds", true); }
inline CLI::Validator threads() { return cli_checks::integer(0, 1024, "threads"); }
// --width: an exact decimal or fraction in (0, 1e9].
inline CLI::Validator box_width() {
  return cli_checks::format("WIDTH", [](const std::string& t) {
    const std::optional<jetridge::polysurf::Rational> w = jetridge::polysurf::Rational::parse(t);
    if (!w || w->sign() <= 0 || (*w - jetridge::polysurf::Rational(1000000000)).sign() > 0)
      throw std::invalid_argument("expected an exact decimal or fraction greater than 0 and at most 1e9, e.g. 1e-6 or 1/1024");
  });
}

inline jetridge::polysurf::SelfCheck parse_check(const std::string& s) {
  using jetridge::polysurf::SelfCheck;
  if (s == "none") return SelfCheck::none;
  if (s == "modular") return SelfCheck::modular;
  return SelfCheck::exact;
}

inline const char* kind_name(jetridge::polysurf::SurfaceKind k) {
  switch (k) {
    case jetridge::polysurf::SurfaceKind::height: return "height";
    case jetridge::polysurf::SurfaceKind::parametric: return "parametric";
    case jetridge::polysurf::SurfaceKind::bezier: return "bezier";
  }
  return "?";
}

// The size figures of --stats.
inline nlohmann::json stats_json(const jetridge::polysurf::ZPoly& p) {
  const jetridge::polysurf::PolyStats s = jetridge::polysurf::stats(p);
  return {{"terms", s.terms},
          {"total_degree", s.total_degree},
          {"degree_u", s.degree_u},
          {"degree_v", s.degree_v},
          {"max_coeff_digits", s.max_coeff_digits}};
}

// A polynomial as one line "c*u^i*v^j + ...", to a file (atomically) or to stdout ("-").
inline void write_polynomial(const std::string& path, const jetridge::polysurf::ZPoly& p) {
  const std::string text = p.str() + "\n";
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
  } else {
    jetridge::write_file_atomic(path, text);
  }
}

inline void write_json(const std::string& path, const nlohmann::json& j) {
  jetridge::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace polysurf_cli
