// Line and token helpers for the structure checks and the XYZ reader.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge::io_detail {

// Walks a text line by line, counting lines from 1; strips '\r' and, when
// asked, a '#' comment.
class LineScanner {
 public:
  explicit LineScanner(std::string_view text, bool strip_comments = true)
      : text_(text), strip_comments_(strip_comments) {}
  // Next line (possibly empty); false at the end of the text.
  bool next(std::string_view& line);
  // Next line holding at least one token.
  bool next_nonblank(std::string_view& line);
  std::size_t line_number() const { return line_; }
  // Byte offset just after the last line returned.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  bool strip_comments_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

// Whitespace-separated tokens of a line.
std::vector<std::string_view> tokens(std::string_view line);
// The same into `out` (cleared first), which keeps its capacity from line to line.
void tokens(std::string_view line, std::vector<std::string_view>& out);

// A token as a double: false if it is not entirely a number. Infinite or
// NaN spellings parse (the caller decides); overflow yields +-inf.
bool to_double(std::string_view token, double& value);
bool to_integer(std::string_view token, long long& value);

// A token as a finite number representable in single precision, which is
// what OpenMesh's readers store; otherwise throws Problem naming the line.
// Returns its magnitude (the smallest double when it underflows a double).
double require_float_token(std::string_view token, std::size_t line);

// The largest magnitude of a file's coordinates read in single precision. A model whose
// coordinates are all below 2^-100 (about 8e-31) would reach the reader as zeros and
// subnormals, its shape lost (at 1e-300 every vertex becomes the origin): refused.
class FloatScale {
 public:
  void add(double magnitude, std::size_t line) {
    if (magnitude > max_) max_ = magnitude, line_ = line;
  }
  void check() const;  // throws Problem
 private:
  double max_ = 0;
  std::size_t line_ = 0;
};
// A token as a finite double; otherwise throws Problem naming the line.
double require_finite_token(std::string_view token, std::size_t line);
// A token as an integer; otherwise throws Problem naming the line.
long long require_integer_token(std::string_view token, std::size_t line, const char* what);

// A short printable excerpt of file content for an error message.
std::string excerpt(std::string_view text, std::size_t max_len = 24);

}  // namespace jetridge::io_detail
