// Progress callbacks, Ctrl-C and time limits for the library's long computations, which run
// with the GIL released. The library's progress hooks call `check`; it takes the GIL only
// for as long as it calls Python.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace jetridge_py {

namespace py = pybind11;

// The time limit ran out (raised as TimeoutError).
struct TimeLimit : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Watch {
 public:
  // progress: None or a callable; seconds <= 0: no time limit.
  Watch(py::object progress, double seconds, std::string what)
      : progress_(std::move(progress)), what_(std::move(what)) {
    if (progress_.is_none()) progress_ = py::object();
    if (seconds > 0)
      deadline_ = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    limit_s_ = seconds;
  }
  ~Watch() {
    // Python objects are released with the GIL held.
    py::gil_scoped_acquire gil;
    progress_ = py::object();
    error_.reset();
  }

  // From a hook that may not throw (inside a parallel region): records a pending
  // KeyboardInterrupt or callback error, re-raised by finish(). Returns false once stopped.
  // `final`: the last call (always made); others at most every 20 ms, so that the GIL is
  // taken rarely even when other Python threads hold it for their whole switch interval.
  template <class... Args>
  bool poll(bool final, Args&&... args) noexcept {
    if (stopped_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_ < std::chrono::milliseconds(20)) return true;
    last_ = now;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (progress_) progress_(std::forward<Args>(args)...);
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
      stopped_ = true;
    }
    if (!stopped_ && deadline_ && std::chrono::steady_clock::now() > *deadline_) timed_out_ = stopped_ = true;
    return !stopped_;
  }
  // Between stages without a progress hook: true when Ctrl-C was pressed (recorded for finish()).
  bool interrupted() noexcept {
    if (stopped_) return true;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_ = std::make_unique<py::error_already_set>();
      stopped_ = true;
    }
    return stopped_;
  }
  // From a hook that may throw (between steps): raises at once.
  template <class... Args>
  void check(Args&&... args) {
    if (!poll(true, std::forward<Args>(args)...)) finish();
  }
  // After the computation (GIL held or not): raises what poll recorded.
  void finish() {
    if (error_) {
      py::gil_scoped_acquire gil;
      auto e = std::move(error_);
      throw py::error_already_set(std::move(*e));
    }
    if (timed_out_) {
      char text[64];
      std::snprintf(text, sizeof text, "%g", limit_s_);
      throw TimeLimit(what_ + ": time limit of " + text + " s exceeded");
    }
  }
 private:
  py::object progress_;
  std::string what_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  double limit_s_ = 0;
  bool stopped_ = false, timed_out_ = false;
  std::chrono::steady_clock::time_point last_{};
  std::unique_ptr<py::error_already_set> error_;
};

}  // namespace jetridge_py
