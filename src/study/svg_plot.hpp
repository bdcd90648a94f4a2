// svg_plot.hpp — a small self-contained SVG line-plot writer (log or linear axes).
//
// Enough for the convergence figures: several polyline series with markers,
// axes with ticks and labels, a title and a legend. Non-finite points (and
// non-positive ones on a log axis) break a line instead of being drawn.
#pragma once

#include <string>
#include <vector>

namespace jetridge::svg {

struct Series {
  std::string label;
  std::vector<double> x, y;
  int color = -1;  // palette index; -1: the series' position
  bool dashed = false;
};

struct Axis {
  std::string label;
  bool log = false;
  // Explicit ticks (value, label); empty: decades on a log axis, 1-2-5 steps on a linear one.
  // A label "B^E" (no spaces) is drawn as B with E as superscript.
  std::vector<double> ticks;
  std::vector<std::string> tick_labels;
};

struct Plot {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  int width = 760, height = 500;
};

// The SVG document of the plot.
std::string render(const Plot& plot);
// Writes render(plot) to path; throws std::runtime_error when the file cannot be written.
void write(const Plot& plot, const std::string& path);

}  // namespace jetridge::svg
