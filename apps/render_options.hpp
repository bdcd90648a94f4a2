// Command-line options of the pictures (`--png`) shared by `jetridge ridges` and `jetridge
// curvature`: colour map, up axis, markers.
#pragma once

#include <jetridge/monge_form.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/render.hpp>

#include "cli_checks.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

// "WxH" for --size; std::invalid_argument otherwise.
inline void parse_picture_size(const std::string& s, int& w, int& h) {
  const std::string what = "--size " + s + ": expected WxH, each 16..16384 pixels, at most 64 megapixels, e.g. 1200x900";
  const auto x = s.find_first_of("xX");
  std::size_t ua = 0, ub = 0;
  double a = 0, b = 0;
  try {
    a = std::stod(s.substr(0, x), &ua);
    b = std::stod(s.substr(x + 1), &ub);
  } catch (const std::exception&) {
    throw std::invalid_argument(what);
  }
  if (x == std::string::npos || ua != x || ub != s.size() - x - 1 || a != std::floor(a) || b != std::floor(b) || a < 16 ||
      b < 16 || a > 16384 || b > 16384 || a * b > static_cast<double>(jetridge::max_picture_pixels))
    throw std::invalid_argument(what);
  w = static_cast<int>(a), h = static_cast<int>(b);
}

// "AZ,EL" in degrees for --view; std::invalid_argument otherwise.
inline jetridge::ViewAngles parse_view_angles(const std::string& s) {
  const std::string what = "--view " + s + ": expected AZ,EL in degrees (elevation -90..90), e.g. 30,35";
  const auto comma = s.find(',');
  std::size_t ua = 0, ub = 0;
  jetridge::ViewAngles v;
  try {
    if (comma == std::string::npos) throw std::invalid_argument(what);
    v.azimuth = std::stod(s.substr(0, comma), &ua);
    v.elevation = std::stod(s.substr(comma + 1), &ub);
  } catch (const std::exception&) {
    throw std::invalid_argument(what);
  }
  if (ua != comma || ub != s.size() - comma - 1 || !std::isfinite(v.azimuth) || !(v.elevation >= -90 && v.elevation <= 90))
    throw std::invalid_argument(what);
  return v;
}

inline CLI::Validator size_check() {
  return cli_checks::format("WxH", [](const std::string& t) {
    int w = 0, h = 0;
    parse_picture_size(t, w, h);
  });
}
inline CLI::Validator view_check() {
  return cli_checks::format("AZ,EL", [](const std::string& t) { parse_view_angles(t); });
}

struct PictureCliOptions {
  std::string color, range, up;
  std::string umbilics = "auto";
  bool no_turning = false, no_purple = false;

  // `markers`: the ridge command's marker options (not for `curvature`, which draws no ridges).
  // `png`: the option the picture options need (nullptr: --color also colours another output).
  void add_to(CLI::App& cmd, CLI::Option* png, bool markers, const std::string& color_target = "the mesh in the picture") {
    auto needs = [png](CLI::Option* o) { return png ? o->needs(png) : o; };
    needs(cmd.add_option("--color", color,
                   "Colour " + color_target + " by a per-vertex quantity: " + jetridge::quantity_names() +
                       " (signed ones on a blue-white-red map symmetric about 0, unsigned ones on viridis; a colour "
                       "bar in the picture)")
              ->check(cli_checks::format("QUANTITY", [](const std::string& t) { jetridge::parse_quantity(t); })));
    cmd.add_option("--range", range,
                   "Colour range LO,HI of --color. Default: +-(98th percentile of |value|) for signed quantities, "
                   "2nd to 98th percentile otherwise, [-1, 1] for the shape index")
        ->check(cli_checks::format("LO,HI", [](const std::string& t) { jetridge::parse_range(t); }));
    needs(cmd.add_option("--up", up, "World axis drawn upward in the picture: x, y, z, -x, -y, -z (default z; y for most scans)")
              ->check(cli_checks::choice({"x", "y", "z", "-x", "-y", "-z"})));
    if (!markers) return;
    cmd.add_option("--umbilics", umbilics,
                   "Umbilic markers: all, lines (only umbilics at an end of a drawn ridge line), none, auto (all "
                   "when at most 100, else lines)")
        ->check(cli_checks::choice({"auto", "all", "lines", "none"}))
        ->needs(png)
        ->capture_default_str();
    cmd.add_flag("--no-turning", no_turning, "No turning-point markers in the picture")->needs(png);
    cmd.add_flag("--no-purple", no_purple, "No purple-point markers in the picture")->needs(png);
  }

  // Refuses bad values before any long stage; call with the other checks.
  void check() const {
    if (!color.empty()) jetridge::parse_quantity(color);
    if (!range.empty()) {
      if (color.empty()) throw std::invalid_argument("--range needs --color");
      jetridge::parse_range(range);
    }
    if (!up.empty()) jetridge::parse_up_axis(up);
  }

  // The values to colour by (empty without --color): taken before the Monge forms are freed.
  std::vector<float> values(std::span<const jetridge::MongeForm> forms) const {
    if (color.empty()) return {};
    return jetridge::quantity_values(forms, jetridge::parse_quantity(color));
  }

  // Fills the picture options; `values` must outlive the rendering.
  void apply(jetridge::RenderOptions& o, std::span<const float> colour_values) const {
    if (!up.empty()) o.up = jetridge::parse_up_axis(up);
    if (!color.empty()) {
      jetridge::SurfaceColoring c;
      c.quantity = jetridge::parse_quantity(color);
      c.values = colour_values;
      c.range = range.empty() ? jetridge::robust_range(colour_values, c.quantity) : jetridge::parse_range(range);
      o.coloring = c;
    }
    o.umbilics = umbilics == "all"     ? jetridge::UmbilicMarkers::all
                 : umbilics == "lines" ? jetridge::UmbilicMarkers::on_lines
                 : umbilics == "none"  ? jetridge::UmbilicMarkers::none
                                       : jetridge::UmbilicMarkers::automatic;
    o.turning_points = !no_turning;
    o.purple_points = !no_purple;
  }
};
