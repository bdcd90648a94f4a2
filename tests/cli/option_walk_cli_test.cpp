// Every option of every subcommand, taken from the CLI's own definition (`jetridge --dump-options`
// walks CLI11's get_subcommands() / get_options()), fed out-of-range, non-finite and malformed
// values: each must be refused when parsed, in one readable line naming the option, with a
// non-zero exit, no crash and no file left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <climits>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

struct OptionSpec {
  std::string path;   // "jetridge polysurf plot"
  std::string name;   // "--resolution", or "INPUT" for a positional
  std::string kind;   // "integer:1:8192", "output:.png", ...
  bool required = false;
  bool positional() const { return name.empty() || name[0] != '-'; }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// The longest name among "-d,--degree".
std::string long_name(const std::string& names) {
  std::string best;
  for (const std::string& n : split(names, ','))
    if (n.size() > best.size()) best = n;
  return best;
}

std::vector<OptionSpec> dumped_options() {
  TempDir dir;
  const CliRun r = run_cli(dir, "--dump-options");
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<OptionSpec> out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> f = split(line, '\t');
    if (f.size() != 4) {
      ADD_FAILURE() << "bad line in --dump-options: " << line;
      continue;
    }
    out.push_back({f[0], long_name(f[1]), f[2], f[3] == "required"});
  }
  return out;
}

// Scratch inputs every base command line can use.
struct Inputs {
  TempDir dir;
  std::string mesh, surface;
  Inputs() {
    mesh = dir.write("tetra.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
    surface = dir.write("small.surf", "domain 0 1 0 1\nheight u^2 + 2*v^2 + u^3\n");
  }
};

// A valid value for an option of `kind` (inputs from `in`, outputs into `out`).
std::string valid_value(const std::string& kind, const Inputs& in, const TempDir& out) {
  if (kind.rfind("input:surface", 0) == 0) return in.surface;
  if (kind.rfind("input:", 0) == 0) return in.mesh;
  if (kind.rfind("output:", 0) == 0) return out.path("out" + split(kind.substr(7), ',')[0]);
  ADD_FAILURE() << "no valid value known for a required option of kind " << kind;
  return "x";
}

std::string number_text(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// Values an option of `kind` must refuse (`out`: the scratch folder outputs go to).
std::vector<std::string> bad_values(const std::string& kind, const TempDir& out, const std::string& a_file) {
  const std::vector<std::string> nonfinite = {"nan", "inf", "-inf", "1e308", "-1e308", "abc", ""};
  std::vector<std::string> v;
  const std::vector<std::string> f = split(kind, ':');
  if (f[0] == "integer") {
    v = nonfinite;
    const long long lo = std::stoll(f[1]);
    v.push_back("2.5");
    v.push_back("1,2");
    v.push_back("1e3");
    v.push_back(std::to_string(lo - 1));
    if (f[2].size() < 19) v.push_back(std::to_string(std::stoll(f[2]) + 1));
    else v.push_back("99999999999999999999999");
  } else if (f[0] == "number") {
    v = nonfinite;
    const double lo = std::stod(f[1]), hi = std::stod(f[2]);
    v.push_back(number_text(lo - 1 - std::abs(lo)));
    v.push_back(number_text(2 * hi + 1));
    v.push_back("1x");
    v.push_back("1,2");
    if (f.size() > 3 && f[3] == "open") v.push_back(number_text(lo));
  } else if (f[0] == "choice" || f[0] == "format") {
    v = nonfinite;
    v.push_back("-1");
    v.push_back("1e6x1e6");
    if (f[0] == "choice") v.push_back("1,2");
  } else if (f[0] == "input") {
    v = {out.path("no-such-file.off"), out.root().string(), ""};
  } else if (f[0] == "output") {
    v = {out.path("nan"), out.path("out.wrong"), out.path("no-such-folder/out" + split(f[1], ',')[0]),
         out.root().string(), ""};
  } else if (f[0] == "directory") {
    v = {a_file, a_file + "/sub", ""};
  }
  return v;
}

TEST(cli_option_walk, EveryOptionHasACheck) {
  const std::vector<OptionSpec> options = dumped_options();
  ASSERT_GT(options.size(), 100u);  // every subcommand's options, not a handful
  std::set<std::string> paths;
  for (const OptionSpec& o : options) {
    paths.insert(o.path);
    EXPECT_NE(o.kind, "unchecked") << o.path << " " << o.name << " has no parse-time check";
  }
  for (const char* p : {"jetridge curvature", "jetridge ridges", "jetridge view", "jetridge demo",
                        "jetridge generate bezier", "jetridge generate blend", "jetridge study convergence",
                        "jetridge polysurf curve", "jetridge polysurf turning", "jetridge polysurf plot",
                        "jetridge polysurf umbilics", "jetridge polysurf study", "jetridge polysurf topology"})
    EXPECT_TRUE(paths.count(p)) << p << " missing from --dump-options";
}

TEST(cli_option_walk, BadValuesRefusedInOneLine) {
  const std::vector<OptionSpec> options = dumped_options();
  Inputs in;
  std::map<std::string, std::vector<const OptionSpec*>> by_path;
  for (const OptionSpec& o : options) by_path[o.path].push_back(&o);
  std::atomic<std::size_t> runs{0};
  // One subcommand per task, three at a time: each run is mostly process start-up.
  auto walk = [&](const std::string& path, const std::vector<const OptionSpec*>& opts) {
    TempDir out;
    const std::string a_file = out.write("a-file.txt", "not a folder\n");
    // The base command line: the required options with valid values.
    std::string sub = path.substr(std::string("jetridge").size());
    std::map<std::string, std::string> base;  // name -> value
    for (const OptionSpec* o : opts)
      if (o->required) base[o->name] = valid_value(o->kind, in, out);
    auto command = [&](const OptionSpec* changed, const std::string& value) {
      std::string c = sub;
      for (const OptionSpec* o : opts) {
        if (!o->positional()) continue;
        if (o == changed) c += " " + shell_quoted(value);
        else if (base.count(o->name)) c += " " + shell_quoted(base[o->name]);
      }
      for (const auto& [name, v] : base)
        if (name[0] == '-' && (!changed || name != changed->name)) c += " " + name + "=" + shell_quoted(v);
      if (changed && !changed->positional()) c += " " + changed->name + "=" + shell_quoted(value);
      return c;
    };
    std::vector<std::string> before = out.entries();
    std::sort(before.begin(), before.end());
    for (const OptionSpec* o : opts) {
      if (o->kind == "flag") continue;
      for (const std::string& value : bad_values(o->kind, out, a_file)) {
        if (o->positional() && !value.empty() && value[0] == '-') continue;
        const std::string args = command(o, value);
        const CliRun r = run_cli(out, "JETRIDGE_HUGE_PAGES=0 " + args);
        ++runs;
        const std::string what = path + " " + o->name + "=" + shell_quoted(value) + " [" + o->kind + "]";
        EXPECT_GT(r.status, 0) << what << ": accepted (status " << r.status << ")\n" << r.out << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": not one line:\n" << r.err;
        std::string line = r.err.substr(0, r.err.find('\n'));
        EXPECT_LE(line.size(), 200u) << what << ": too long:\n" << line;
        // An option is named; a positional input's message starts with the path, as the readers' do.
        EXPECT_NE(line.find(o->positional() ? ": cannot read: " : o->name), std::string::npos)
            << what << ": the option is not named:\n" << line;
        EXPECT_EQ(line.rfind("jetridge: ", 0), 0u) << line;
        // No bound written out in hundreds of digits.
        std::size_t digits = 0, longest = 0;
        for (char ch : line) digits = std::isdigit(static_cast<unsigned char>(ch)) ? digits + 1 : 0, longest = std::max(longest, digits);
        EXPECT_LE(longest, 24u) << what << ": " << line;
        std::vector<std::string> after = out.entries();
        std::sort(after.begin(), after.end());
        EXPECT_EQ(after, before) << what << ": left a file behind";
      }
    }
  };
  std::vector<std::pair<std::string, std::vector<const OptionSpec*>>> work(by_path.begin(), by_path.end());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < 3; ++t)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < work.size();) walk(work[i].first, work[i].second);
    });
  for (std::thread& w : workers) w.join();
  std::size_t valued = 0;
  for (const OptionSpec& o : options) valued += o.kind != "flag";
  std::printf("%zu bad values refused over %zu options with a value, in %zu subcommands\n", runs.load(), valued,
              by_path.size());
  EXPECT_GT(runs.load(), 500u);
}

}  // namespace
}  // namespace jetridge
