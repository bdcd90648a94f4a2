// Internal to polysurf and topology: the resources of one exact computation — the deadline of
// --time-limit, the memory limit of --memory and the progress hook — as one object that the
// inner loops of every stage poll (modular subresultants, Descartes bisection, fibre solving,
// boxes, the graph's fibres). The computation's thread installs it with BudgetScope; worker
// threads install the same one. A limit reached throws LimitReached from poll() on every
// thread, so each stage stops within one inner step; the callers keep what was certified.
//
// Memory: reserve(bytes) before a large step (its estimate from degrees and coefficient bits)
// refuses a step that would not fit, and poll() also reads the resident size (at most every
// 20 ms), so a limit is exceeded at most by what one inner step allocates.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

namespace jetridge::polysurf::detail {

// A limit reached: `memory` for the memory limit, otherwise the deadline; `stage` the step
// running then. The message says both.
struct LimitReached : std::runtime_error {
  LimitReached(const std::string& message, std::string stage_name, bool memory_limit)
      : std::runtime_error(message), stage(std::move(stage_name)), memory(memory_limit) {}
  std::string stage;
  bool memory = false;
};

class Budget {
 public:
  using Clock = std::chrono::steady_clock;
  // deadline: Clock::time_point::max() for none; memory_bytes <= 0 for no memory limit.
  Budget(Clock::time_point deadline, double memory_bytes, std::function<void(std::string_view)> progress = {});
  Budget(const Budget&) = delete;
  Budget& operator=(const Budget&) = delete;

  // A new step: its name for messages, and the progress hook (the computing thread only).
  void step(std::string_view name);
  // Throws LimitReached once the deadline has passed or the resident size exceeds the limit.
  void poll();
  // Refuses (LimitReached, memory) a step that needs about `bytes` more than resident now
  // when that would exceed the limit. `what` names the step in the message.
  void reserve(double bytes, std::string_view what);
  std::string stage() const;
  double memory_limit() const { return memory_; }

 private:
  [[noreturn]] void stop(const std::string& message, bool memory);
  Clock::time_point deadline_;
  double memory_;
  std::function<void(std::string_view)> progress_;
  mutable std::mutex mutex_;
  std::string stage_;
  std::atomic<bool> stopped_{false};
  std::atomic<long> next_rss_check_ns_{0};
};

// The budget installed on this thread (nullptr: none).
Budget* current_budget();
class BudgetScope {
 public:
  explicit BudgetScope(Budget* b);
  ~BudgetScope();
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

 private:
  Budget* previous_;
};

// task(0) .. task(n - 1) on up to `threads` threads (0: all cores), the calling thread one of
// them, tasks taken in order as threads get free; each worker has the caller's budget installed
// and FLINT's caches released at its end (the rule of modular_subresultants). The first exception
// (a limit, out of memory, an error) stops the other tasks from starting and is rethrown here.
void run_tasks(int threads, std::size_t n, const std::function<void(std::size_t)>& task);

// The inner loops' check: nothing without a budget.
inline void poll() {
  if (Budget* b = current_budget()) b->poll();
}
inline void reserve(double bytes, std::string_view what) {
  if (Budget* b = current_budget()) b->reserve(bytes, what);
}

// The resident size of the process, in bytes (0 when unknown).
double resident_bytes();
// "1.5 GB", "300 MB".
std::string bytes_text(double bytes);

// FLINT and GMP abort the process when an allocation fails; these allocators throw
// std::bad_alloc instead, so that the command can say so and keep its certified results.
// Installed once (thread-safe), by the entry points of the exact computations.
void install_throwing_allocators();

}  // namespace jetridge::polysurf::detail
