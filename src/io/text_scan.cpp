#include "text_scan.hpp"

#include "io_detail.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace jetridge::io_detail {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

bool LineScanner::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  pos_ = end + 1;
  ++line_;
  if (strip_comments_) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
  }
  while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
  return true;
}

bool LineScanner::next_nonblank(std::string_view& line) {
  while (next(line))
    for (char c : line)
      if (!is_space(c)) return true;
  return false;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  tokens(line, out);
  return out;
}

void tokens(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
}

bool to_double(std::string_view token, double& value) {
  // from_chars refuses a leading '+', which files do contain.
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ptr != end || token.empty()) return false;
  if (ec == std::errc::result_out_of_range) {
    // Underflow is harmless (value near 0); overflow becomes infinity.
    const bool tiny = token.find_first_of("eE") != std::string_view::npos &&
                      token[token.find_first_of("eE") + 1] == '-';
    value = tiny ? 0.0 : (token[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return true;
  }
  return ec == std::errc();
}

bool to_integer(std::string_view token, long long& value) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return !token.empty() && ptr == end && ec == std::errc();
}

double require_finite_token(std::string_view token, std::size_t line) {
  double v;
  if (!to_double(token, v))
    throw Problem("line " + std::to_string(line) + ": '" + excerpt(token) + "' is not a number");
  if (!std::isfinite(v))
    throw Problem("line " + std::to_string(line) + ": non-finite value '" + excerpt(token) + "'");
  return v;
}

double require_float_token(std::string_view token, std::size_t line) {
  const double v = require_finite_token(token, line);
  if (std::abs(v) > std::numeric_limits<float>::max())
    throw Problem("line " + std::to_string(line) + ": value '" + excerpt(token) +
                  "' overflows single precision, which the reader uses");
  if (v == 0) {  // a double underflow ("1e-400") reads as 0: not a zero in the file
    const std::string_view mantissa = token.substr(0, token.find_first_of("eE"));
    if (mantissa.find_first_of("123456789") != std::string_view::npos) return std::numeric_limits<double>::denorm_min();
  }
  return std::abs(v);
}

void FloatScale::check() const {
  constexpr double smallest = 0x1p-100;
  if (max_ > 0 && max_ < smallest) {
    char about[32];
    std::snprintf(about, sizeof about, "%.3g", max_);
    throw Problem("every coordinate is below 2^-100 (the largest, line " + std::to_string(line_) +
                  ", is about " + about + "): too small for single precision, which the reader "
                  "uses; scale the model or write it as OFF");
  }
}

long long require_integer_token(std::string_view token, std::size_t line, const char* what) {
  long long v;
  if (!to_integer(token, v))
    throw Problem("line " + std::to_string(line) + ": " + what + " '" + excerpt(token) +
                  "' is not an integer");
  return v;
}

std::string excerpt(std::string_view text, std::size_t max_len) {
  std::string out;
  for (char c : text.substr(0, max_len)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (text.size() > max_len) out += "...";
  return out;
}

}  // namespace jetridge::io_detail
