// An output file that appears only when completely written: data goes to a
// temporary file in the same directory (so the final rename is atomic), which
// is removed if anything fails before commit().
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
  // Flushes, closes and renames onto the final path; throws on any failure.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string path_, temp_path_;
  std::FILE* file_ = nullptr;
};

}  // namespace jetridge::io_detail
