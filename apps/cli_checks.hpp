// Parse-time checks of every CLI option (CLI11 validators), in one place: numbers finite and in
// range, integers exact, choices, input files that exist, output files whose extension matches
// the format written and whose directory exists, and free formats (WxH, AZ,EL, ...). Each refusal
// is one short line in the option's own units (bounds as %g, never 300 digits).
//
// Each validator's name records its kind ("integer:LO:HI", "number:LO:HI[:open]", "choice:A|B",
// "input:WHAT", "output:.EXT,.EXT", "directory", "format:WHAT"), so that `jetridge --dump-options`
// can list every option with what it accepts, and the tests can feed each one bad values.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli_checks {

// A bound as the user would write it.
inline std::string number_text(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

// The whole of `s` as a finite double; false for "", "1x", "nan", "inf", overflow.
inline bool parse_finite(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

// The whole of `s` as a decimal integer (no exponent, no fraction); false otherwise.
inline bool parse_integer(const std::string& s, long long& v) {
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-' || s.front() == '+'))
    return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

inline std::string shown(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

// An integer in [lo, hi]; `unit` names what it counts ("threads", "pixels").
inline CLI::Validator integer(long long lo, long long hi, const std::string& unit = "") {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi) + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        long long v = 0;
        if (!parse_integer(s, v) || v < lo || v > hi) return shown(s) + " is not an integer in " + range;
        return {};
      },
      range, "integer:" + std::to_string(lo) + ":" + std::to_string(hi));
}

// A seed: any integer 0..2^64-1.
inline CLI::Validator seed() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        if (!s.empty() && std::isdigit(static_cast<unsigned char>(s.front()))) {
          (void)std::strtoull(s.c_str(), &end, 10);
          if (end == s.c_str() + s.size() && errno != ERANGE) return {};
        }
        return shown(s) + " is not an integer in 0..18446744073709551615";
      },
      "UINT", "integer:0:18446744073709551615");
}

// A finite number in [lo, hi] (in (lo, hi] when `open_low`), in `unit`.
inline CLI::Validator number(double lo, double hi, const std::string& unit = "", bool open_low = false) {
  const std::string range = std::string(open_low ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]" +
                            (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, open_low, range](std::string& s) -> std::string {
        double v = 0;
        if (!parse_finite(s, v) || (open_low ? !(v > lo) : !(v >= lo)) || !(v <= hi))
          return shown(s) + " is not a number in " + range;
        return {};
      },
      range,
      "number:" + number_text(lo) + ":" + number_text(hi) + (open_low ? ":open" : ""));
}

// One of `names`.
inline CLI::Validator choice(const std::vector<std::string>& names) {
  std::string list, bars;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n, bars += (bars.empty() ? "" : "|") + n;
  return CLI::Validator(
      [names, list](std::string& s) -> std::string {
        for (const std::string& n : names)
          if (s == n) return {};
        return shown(s) + " is not one of " + list;
      },
      "{" + list + "}", "choice:" + bars);
}

// A value checked by `parse` (which throws std::invalid_argument or another std::exception with a
// one-line message); `what` names the format for the option listing.
inline CLI::Validator format(const std::string& what, std::function<void(const std::string&)> parse) {
  return CLI::Validator(
      [parse](std::string& s) -> std::string {
        try {
          parse(s);
        } catch (const std::exception& e) {
          // The parsers' messages start "--option VALUE: "; CLI11 names the option already.
          std::string m = e.what();
          const auto colon = m.find(": ");
          if (m.rfind("--", 0) == 0 && colon != std::string::npos) m = m.substr(colon + 2);
          return shown(s) + ": " + m;
        }
        return {};
      },
      what, "format:" + what);
}

// An existing regular file to read; `what` names its kind (mesh, surface, ...).
inline CLI::Validator input(const std::string& what) {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::error_code ec;
        // As the readers say it: "PATH: cannot read: ..." (the failure line drops the positional's name).
        if (s.empty()) return "'': cannot read: no file name given";
        if (std::filesystem::is_directory(s, ec)) return s + ": cannot read: is a directory, not a file";
        if (!std::filesystem::exists(s, ec)) return s + ": cannot read: no such file";
        return {};
      },
      "FILE", "input:" + what);
}

inline std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// An output file whose extension is one of `extensions` (".csv"; the format written) and whose
// directory exists; `stdout_dash`: "-" writes to standard output.
inline CLI::Validator output(const std::vector<std::string>& extensions, bool stdout_dash = false) {
  std::string list;
  for (const std::string& e : extensions) list += (list.empty() ? "" : ",") + e;
  std::string words;
  for (std::size_t i = 0; i < extensions.size(); ++i)
    words += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  return CLI::Validator(
      [extensions, words, stdout_dash](std::string& s) -> std::string {
        if (stdout_dash && s == "-") return {};
        const std::string ext = lower_extension(s);
        bool known = false;
        for (const std::string& e : extensions) known |= ext == e;
        if (!known) return shown(s) + ": the file name must end in " + words + " (the format written)";
        const std::filesystem::path p(s);
        const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec)) return s + ": no directory " + dir.string();
        if (std::filesystem::is_directory(p, ec)) return s + " is a directory";
        return {};
      },
      "FILE(" + list + ")", "output:" + list + (stdout_dash ? ",-" : ""));
}

// A folder to write into (created when missing); refused when it is an existing file or under one.
inline CLI::Validator directory() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "no folder name given";
        std::error_code ec;
        for (std::filesystem::path p(s); !p.empty(); p = p.parent_path()) {
          if (std::filesystem::exists(p, ec) && !std::filesystem::is_directory(p, ec))
            return s + ": " + p.string() + " is a file, not a folder";
          if (p == p.parent_path()) break;
        }
        return {};
      },
      "DIR", "directory");
}

// The failure line of a parse error: "jetridge: WHAT (see jetridge SUBCOMMAND --help)", one line like
// every other error of the CLI. A positional input's name is dropped: its message starts with the path.
inline std::string failure_line(const CLI::App* app, const CLI::Error& e) {
  std::string path;
  for (const CLI::App* a = app; a;) {
    path += (path.empty() ? "" : " ") + a->get_name();
    const std::vector<CLI::App*> parsed = a->get_subcommands();
    a = parsed.empty() ? nullptr : parsed.back();
  }
  std::string what = e.what();
  for (char& c : what)
    if (c == '\n') c = ' ';
  while (!what.empty() && what.back() == ' ') what.pop_back();
  for (const char* positional : {"INPUT: ", "SURFACE: "})
    if (what.rfind(positional, 0) == 0 && what.find(": cannot read: ") != std::string::npos)
      what = what.substr(std::string(positional).size());
  return "jetridge: " + what + " (see " + path + " --help)\n";
}

// Every option of `app` and its subcommands, one per line: "PATH<TAB>NAME<TAB>KIND<TAB>required|optional",
// KIND from the validators' names ("flag" for options without a value, "unchecked" when none).
inline void dump_options(const CLI::App& app, const std::string& path, std::string& out) {
  for (const CLI::Option* o : app.get_options()) {
    if (o == app.get_help_ptr() || o == app.get_help_all_ptr() || o->get_group().empty() || o->get_name() == "--version" ||
        o->get_name() == "--dump-options")
      continue;
    std::string kind;
    if (o->get_expected_max() == 0) kind = "flag";
    for (int i = 0;; ++i) {
      const CLI::Validator* v = nullptr;
      try {
        v = const_cast<CLI::Option*>(o)->get_validator(i);
      } catch (const CLI::OptionNotFound&) {
        break;
      }
      if (!v->get_name().empty()) kind += (kind.empty() ? "" : " ") + v->get_name();
    }
    if (kind.empty()) kind = "unchecked";
    std::string name = o->get_name(false, true);  // all names, e.g. "-d,--degree"
    out += path + "\t" + name + "\t" + kind + "\t" + (o->get_required() ? "required" : "optional") + "\n";
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    dump_options(*sub, path + " " + sub->get_name(), out);
}

}  // namespace cli_checks
