// An output file that appears only when completely written: data goes to a
// temporary file in the target's directory (so the final rename is atomic),
// which is removed if anything fails before commit(), and on SIGINT/SIGTERM.
// The target keeps its mode (a new file gets 0666 less the umask), a symbolic
// link is followed (its target is replaced, the link stays), and the data and
// the directory entry are fsync'ed before commit() returns.
// While an OutputSet (jetridge/io.hpp) is open on the thread, commit() only
// prepares the file; the set renames all its files together.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace jetridge::io_detail {

class AtomicFile {
 public:
  // Throws std::runtime_error when the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  // Flushes, fsyncs, closes and renames onto the final path; throws on any failure.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string path_;    // as given, for messages
  std::string target_;  // the file replaced: path_ with symbolic links resolved
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;  // in the registry of temporaries removed on a signal
};

// Renames a prepared temporary onto its target and fsyncs the directory.
// Throws std::runtime_error (naming `path`) on failure.
void rename_into_place(const std::string& temp, const std::string& target, const std::string& path);

// Buffered writes to an AtomicFile in chunks, so that output of any size costs
// little memory: append to buffer(), call maybe_flush() between records.
class ChunkedWriter {
 public:
  explicit ChunkedWriter(const std::string& path) : file_(path) { buffer_.reserve(chunk + 4096); }
  std::string& buffer() { return buffer_; }
  void maybe_flush() {
    if (buffer_.size() >= chunk) flush();
  }
  void commit() {
    flush();
    file_.commit();
  }

 private:
  static constexpr std::size_t chunk = 1 << 20;
  void flush() {
    file_.write(buffer_);
    buffer_.clear();
  }
  AtomicFile file_;
  std::string buffer_;
};

}  // namespace jetridge::io_detail
