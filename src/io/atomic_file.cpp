#include "atomic_file.hpp"

#include <jetridge/io.hpp>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace jetridge::io_detail {

namespace {

// Temporaries alive in the process, removed by the SIGINT/SIGTERM/SIGHUP handler.
// Fixed storage and atomics only: the handler may run at any moment.
constexpr int registry_slots = 64;
constexpr std::size_t registry_path_max = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a temporary's path
  char path[registry_path_max];
};
Slot registry[registry_slots];
constexpr int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP};

void remove_registered() noexcept {
  for (Slot& s : registry)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
}

extern "C" void remove_temporaries_and_reraise(int sig) {
  remove_registered();
  // Then die of the signal as the process would have without the handler.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
}

// Installed once, only for signals left at their default action (an embedding
// program's own handlers, e.g. Python's SIGINT, stay in charge).
void install_signal_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : cleanup_signals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      for (int other : cleanup_signals) sigaddset(&sa.sa_mask, other);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int register_temporary(const std::string& path) {
  install_signal_cleanup();
  if (path.size() >= registry_path_max) return -1;
  for (int i = 0; i < registry_slots; ++i) {
    int expected = 0;
    if (registry[i].state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      std::memcpy(registry[i].path, path.c_str(), path.size() + 1);
      registry[i].state.store(2, std::memory_order_release);
      return i;
    }
  }
  return -1;  // more than 64 at once: still removed on failure, not on a signal
}

void unregister_temporary(int slot) {
  if (slot >= 0) registry[slot].state.store(0, std::memory_order_release);
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// The file a write to `path` replaces: symbolic links followed (a dangling
// link's target is created, as a shell redirection does).
std::string resolve_links(std::string path) {
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
    const ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size());
    if (n < 0 || static_cast<std::size_t>(n) >= buf.size()) return path;
    std::string link(buf.data(), static_cast<std::size_t>(n));
    path = link.starts_with('/') ? link : directory_of(path) + "/" + link;
  }
  errno = ELOOP;
  throw std::runtime_error("cannot write " + path + ": too many levels of symbolic links");
}

// The process's umask, without changing it (umask(2) can only be read by setting it).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.starts_with("Umask:")) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  static std::mutex m;
  std::lock_guard lock(m);
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return mask;
}

void fsync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // not fatal: the rename itself succeeded
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void rename_into_place(const std::string& temp, const std::string& target, const std::string& path) {
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error("cannot write " + path + ": rename failed: " + std::strerror(err));
  }
  fsync_directory(directory_of(target));
}

// The innermost open OutputSet of this thread.
thread_local OutputSet* current_output_set = nullptr;

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  target_ = resolve_links(path_);
  std::string pattern = target_ + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  temp_path_ = name.data();
  slot_ = register_temporary(temp_path_);
  // mkstemp makes the file private (0600): a replaced file keeps its mode, a new
  // one gets what open(2) would give it.
  struct stat st {};
  const mode_t mode = ::stat(target_.c_str(), &st) == 0 && S_ISREG(st.st_mode) ? (st.st_mode & 07777)
                                                                               : (0666 & ~current_umask());
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_path_.c_str());
    unregister_temporary(slot_);
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
  unregister_temporary(slot_);
}

void AtomicFile::fail(const std::string& what) {
  const int err = errno;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  ::unlink(temp_path_.c_str());
  temp_path_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
  throw std::runtime_error("cannot write " + path_ + ": " + what + (err ? std::string(": ") + std::strerror(err) : ""));
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) fail("file already closed");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write failed");
}

void AtomicFile::commit() {
  if (!file_) fail("file already closed");
  errno = 0;
  if (std::fflush(file_) != 0) fail("flush failed");
  if (::fsync(::fileno(file_)) != 0) fail("fsync failed");
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail("close failed");
  if (current_output_set) {
    current_output_set->add(temp_path_, target_, path_, slot_);  // renamed with the rest of the set
  } else {
    try {
      rename_into_place(temp_path_, target_, path_);
    } catch (...) {
      temp_path_.clear();
      throw;
    }
    unregister_temporary(slot_);
  }
  temp_path_.clear();
  slot_ = -1;
}

void release_temporary_slot(int slot) { unregister_temporary(slot); }

}  // namespace jetridge::io_detail

namespace jetridge {

void remove_unfinished_outputs() noexcept { io_detail::remove_registered(); }

OutputSet::OutputSet() : outer_(io_detail::current_output_set) { io_detail::current_output_set = this; }

OutputSet::~OutputSet() {
  if (io_detail::current_output_set == this) io_detail::current_output_set = outer_;
  for (const Pending& p : pending_) {
    ::unlink(p.temp.c_str());
    io_detail::release_temporary_slot(p.slot);
  }
}

void OutputSet::add(std::string temp, std::string target, std::string path, int slot) {
  pending_.push_back({std::move(temp), std::move(target), std::move(path), slot});
}

void OutputSet::commit() {
  if (io_detail::current_output_set == this) io_detail::current_output_set = outer_;
  std::vector<Pending> files = std::move(pending_);
  pending_.clear();
  if (outer_) {  // a nested set joins the enclosing one
    for (Pending& p : files) outer_->add(std::move(p.temp), std::move(p.target), std::move(p.path), p.slot);
    return;
  }
  std::size_t k = 0;
  try {
    for (; k < files.size(); ++k) {
      io_detail::rename_into_place(files[k].temp, files[k].target, files[k].path);
      io_detail::release_temporary_slot(files[k].slot);
    }
  } catch (...) {
    io_detail::release_temporary_slot(files[k].slot);
    for (std::size_t r = k + 1; r < files.size(); ++r) {
      ::unlink(files[r].temp.c_str());
      io_detail::release_temporary_slot(files[r].slot);
    }
    throw;
  }
}

}  // namespace jetridge
