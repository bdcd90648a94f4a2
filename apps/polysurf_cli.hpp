// Shared pieces of the `jetridge polysurf ...` subcommands (cmd_polysurf*.cpp):
// reading a surface, progress lines for long steps, atomic outputs, stats JSON.
#pragma once

#include <jetridge/io.hpp>
#include <jetridge/polysurf.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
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
  std::thread watcher_;  // last: starts after the members it reads
};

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
