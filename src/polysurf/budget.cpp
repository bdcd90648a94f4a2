// The resources of one exact computation (budget.hpp).
#include "polysurf/budget.hpp"

#include <jetridge/polysurf_poly.hpp>

#include <flint/flint.h>
#include <gmp.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

namespace jetridge::polysurf::detail {

namespace {

thread_local Budget* tls_budget = nullptr;

long now_ns() {
  return static_cast<long>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(Budget::Clock::now().time_since_epoch()).count());
}

void* throwing_malloc(size_t n) {
  void* p = std::malloc(n);
  if (!p && n) throw std::bad_alloc();
  return p;
}
void* throwing_calloc(size_t n, size_t s) {
  void* p = std::calloc(n, s);
  if (!p && n && s) throw std::bad_alloc();
  return p;
}
void* throwing_realloc(void* q, size_t n) {
  void* p = std::realloc(q, n);
  if (!p && n) throw std::bad_alloc();
  return p;
}
void* gmp_alloc(size_t n) { return throwing_malloc(n); }
void* gmp_realloc(void* q, size_t, size_t n) { return throwing_realloc(q, n); }
void gmp_free(void* q, size_t) { std::free(q); }

}  // namespace

Budget::Budget(Clock::time_point deadline, double memory_bytes, std::function<void(std::string_view)> progress)
    : deadline_(deadline), memory_(memory_bytes > 0 ? memory_bytes : 0), progress_(std::move(progress)) {}

void Budget::step(std::string_view name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = name;
  }
  if (progress_) progress_(name);
  poll();
}

std::string Budget::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

void Budget::stop(const std::string& message, bool memory) {
  stopped_ = true;
  throw LimitReached(message, stage(), memory);
}

void Budget::poll() {
  if (stopped_) throw LimitReached("stopped", stage(), false);
  const long t = now_ns();
  if (deadline_ != Clock::time_point::max() && Clock::now() > deadline_) stop("time limit reached during " + stage(), false);
  if (memory_ > 0 && t >= next_rss_check_ns_.load(std::memory_order_relaxed)) {
    next_rss_check_ns_.store(t + 20'000'000, std::memory_order_relaxed);
    const double rss = resident_bytes();
    if (rss > memory_)
      stop("memory limit of " + bytes_text(memory_) + " reached during " + stage() + " (resident " + bytes_text(rss) + ")",
           true);
  }
}

void Budget::reserve(double bytes, std::string_view what) {
  poll();
  if (memory_ <= 0) return;
  const double rss = resident_bytes();
  if (rss + bytes > memory_)
    stop(stage() + ": " + std::string(what) + " needs about " + bytes_text(bytes) + " more memory" +
             (rss > 0 ? " (" + bytes_text(rss) + " in use)" : std::string()) + ", more than the memory limit of " +
             bytes_text(memory_),
         true);
}

Budget* current_budget() { return tls_budget; }

BudgetScope::BudgetScope(Budget* b) : previous_(tls_budget) { tls_budget = b; }
BudgetScope::~BudgetScope() { tls_budget = previous_; }

void run_tasks(int threads, std::size_t n, const std::function<void(std::size_t)>& task) {
  if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(threads), n);
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  Budget* const budget = current_budget();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    try {
      for (std::size_t i; !failed && (i = next++) < n;) task(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < workers; ++t)
      pool.emplace_back([&] {
        const ThreadCacheRelease release;
        const BudgetScope scope(budget);
        work();
      });
  } catch (...) {  // no thread to be had: the ones started finish the tasks
  }
  work();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

double resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

std::string bytes_text(double bytes) {
  char text[32];
  if (bytes >= 1e9) std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  else std::snprintf(text, sizeof text, "%.3g MB", bytes / 1e6);
  return text;
}

void install_throwing_allocators() {
  static std::once_flag once;
  std::call_once(once, [] {
    __flint_set_memory_functions(throwing_malloc, throwing_calloc, throwing_realloc, std::free);
    mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);
  });
}

}  // namespace jetridge::polysurf::detail
