// A minimal SVG line-plot writer: no external plotting library is needed for the study figures.
#include "study/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace jetridge::svg {
namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// Maps data values to pixels along one axis; works in log10 space on a log axis.
struct Scale {
  bool log = false;
  double lo = 0, hi = 1;     // in (log-)data space
  double p0 = 0, p1 = 1;     // pixels of lo and hi
  double t(double v) const { return log ? std::log10(v) : v; }
  double operator()(double v) const { return p0 + (t(v) - lo) / (hi - lo) * (p1 - p0); }
};

struct Tick {
  double value;
  std::string label;  // "" for a minor tick
};

std::vector<Tick> auto_ticks(const Scale& s) {
  std::vector<Tick> ticks;
  if (s.log) {
    const int d0 = static_cast<int>(std::ceil(s.lo - 1e-9)), d1 = static_cast<int>(std::floor(s.hi + 1e-9));
    const int step = std::max(1, (d1 - d0) / 8 + 1);
    for (int d = d0; d <= d1; ++d) {
      if ((d - d0) % step == 0) ticks.push_back({std::pow(10.0, d), "10^" + std::to_string(d)});
      if (step == 1 && d1 - d0 <= 3)  // few decades: minor ticks at 2..9
        for (int m = 2; m <= 9; ++m) {
          const double v = m * std::pow(10.0, d);
          if (std::log10(v) <= s.hi) ticks.push_back({v, ""});
        }
    }
    return ticks;
  }
  const double raw = (s.hi - s.lo) / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(s.lo / step - 1e-9) * step; v <= s.hi + 1e-9 * step; v += step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 * step ? 0.0 : v);
    ticks.push_back({v, buf});
  }
  return ticks;
}

// Data range of an axis over all usable points, padded a little.
void fit_range(Scale& s, const std::vector<Series>& series, bool x_axis, bool other_log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& sr : series)
    for (std::size_t i = 0; i < sr.x.size() && i < sr.y.size(); ++i) {
      const double v = x_axis ? sr.x[i] : sr.y[i], w = x_axis ? sr.y[i] : sr.x[i];
      if (!usable(v, s.log) || !usable(w, other_log)) continue;
      lo = std::min(lo, s.t(v));
      hi = std::max(hi, s.t(v));
    }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
  if (s.log && !x_axis) {  // whole decades on a log y axis read best
    lo = std::floor(lo);
    hi = std::ceil(hi);
    if (hi == lo) hi += 1;
  } else {
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  s.lo = lo;
  s.hi = hi;
}

void text(std::ostringstream& o, double x, double y, const std::string& s, const char* anchor, int size = 12,
          const char* extra = "") {
  o << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" text-anchor=\"" << anchor << "\" font-size=\"" << size
    << "\"" << extra << ">";
  const auto caret = s.find('^');
  if (caret != std::string::npos && caret > 0 && s.find(' ') == std::string::npos)  // a power: superscript exponent
    o << escape(s.substr(0, caret)) << "<tspan dy=\"-5\" font-size=\"" << size - 3 << "\">"
      << escape(s.substr(caret + 1)) << "</tspan>";
  else
    o << escape(s);
  o << "</text>\n";
}

void marker(std::ostringstream& o, int shape, double x, double y, const char* color) {
  const double r = 3.5;
  switch (shape % 4) {
    case 0: o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << r << "\""; break;
    case 1:
      o << "<rect x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\"" << 2 * r << "\" height=\"" << 2 * r
        << "\"";
      break;
    case 2:
      o << "<polygon points=\"" << num(x) << "," << num(y - r - 1) << " " << num(x - r - 1) << "," << num(y + r) << " "
        << num(x + r + 1) << "," << num(y + r) << "\"";
      break;
    default:
      o << "<polygon points=\"" << num(x) << "," << num(y - r - 1) << " " << num(x + r + 1) << "," << num(y) << " "
        << num(x) << "," << num(y + r + 1) << " " << num(x - r - 1) << "," << num(y) << "\"";
  }
  o << " fill=\"" << color << "\"/>\n";
}

}  // namespace

std::string render(const Plot& plot) {
  const double left = 80, right = 190, top = 48, bottom = 62;
  Scale xs{plot.x.log}, ys{plot.y.log};
  fit_range(xs, plot.series, true, plot.y.log);
  fit_range(ys, plot.series, false, plot.x.log);
  xs.p0 = left;
  xs.p1 = plot.width - right;
  ys.p0 = plot.height - bottom;  // y grows downwards in SVG
  ys.p1 = top;

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
    << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  text(o, (xs.p0 + xs.p1) / 2, 24, plot.title, "middle", 14, " font-weight=\"bold\"");

  // Ticks and grid lines.
  auto draw_ticks = [&](const Axis& axis, const Scale& s, bool is_x) {
    std::vector<Tick> ticks;
    if (axis.ticks.empty())
      ticks = auto_ticks(s);
    else
      for (std::size_t i = 0; i < axis.ticks.size(); ++i)
        ticks.push_back({axis.ticks[i], i < axis.tick_labels.size() ? axis.tick_labels[i] : ""});
    for (const Tick& t : ticks) {
      if (!usable(t.value, s.log)) continue;
      const double p = s(t.value);
      if (p < std::min(s.p0, s.p1) - 0.5 || p > std::max(s.p0, s.p1) + 0.5) continue;
      const bool major = !t.label.empty();
      const char* grid = major ? "#dddddd" : "#f0f0f0";
      if (is_x) {
        o << "<line x1=\"" << num(p) << "\" y1=\"" << num(ys.p1) << "\" x2=\"" << num(p) << "\" y2=\"" << num(ys.p0)
          << "\" stroke=\"" << grid << "\"/>\n";
        o << "<line x1=\"" << num(p) << "\" y1=\"" << num(ys.p0) << "\" x2=\"" << num(p) << "\" y2=\""
          << num(ys.p0 + (major ? 6 : 3)) << "\" stroke=\"black\"/>\n";
        if (major) text(o, p, ys.p0 + 20, t.label, "middle");
      } else {
        o << "<line x1=\"" << num(xs.p0) << "\" y1=\"" << num(p) << "\" x2=\"" << num(xs.p1) << "\" y2=\"" << num(p)
          << "\" stroke=\"" << grid << "\"/>\n";
        o << "<line x1=\"" << num(xs.p0 - (major ? 6 : 3)) << "\" y1=\"" << num(p) << "\" x2=\"" << num(xs.p0)
          << "\" y2=\"" << num(p) << "\" stroke=\"black\"/>\n";
        if (major) text(o, xs.p0 - 9, p + 4, t.label, "end");
      }
    }
  };
  draw_ticks(plot.x, xs, true);
  draw_ticks(plot.y, ys, false);
  o << "<rect x=\"" << num(xs.p0) << "\" y=\"" << num(ys.p1) << "\" width=\"" << num(xs.p1 - xs.p0) << "\" height=\""
    << num(ys.p0 - ys.p1) << "\" fill=\"none\" stroke=\"black\"/>\n";
  text(o, (xs.p0 + xs.p1) / 2, plot.height - 18, plot.x.label, "middle", 13);
  o << "<g transform=\"translate(22," << num((ys.p0 + ys.p1) / 2) << ") rotate(-90)\">\n";
  text(o, 0, 0, plot.y.label, "middle", 13);
  o << "</g>\n";

  // Series, clipped to the plot area.
  o << "<defs><clipPath id=\"area\"><rect x=\"" << num(xs.p0) << "\" y=\"" << num(ys.p1) << "\" width=\""
    << num(xs.p1 - xs.p0) << "\" height=\"" << num(ys.p0 - ys.p1) << "\"/></clipPath></defs>\n";
  o << "<g clip-path=\"url(#area)\">\n";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    const char* color = kPalette[(s.color >= 0 ? s.color : static_cast<int>(k)) % kPaletteSize];
    const std::string dash = s.dashed ? " stroke-dasharray=\"6,4\"" : "";
    std::string points;
    int in_line = 0;
    auto flush = [&] {  // a lone point gets its marker only
      if (in_line >= 2)
        o << "<polyline points=\"" << points << "\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.8\""
          << dash << "/>\n";
      points.clear();
      in_line = 0;
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!usable(s.x[i], xs.log) || !usable(s.y[i], ys.log)) {
        flush();
        continue;
      }
      points += num(xs(s.x[i])) + "," + num(ys(s.y[i])) + " ";
      ++in_line;
    }
    flush();
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (usable(s.x[i], xs.log) && usable(s.y[i], ys.log)) marker(o, static_cast<int>(k), xs(s.x[i]), ys(s.y[i]), color);
  }
  o << "</g>\n";

  // Legend to the right of the plot area.
  double ly = ys.p1 + 8;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    bool drawn = false;  // a series with nothing to draw stays out of the legend
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) drawn |= usable(s.x[i], xs.log) && usable(s.y[i], ys.log);
    if (!drawn) continue;
    const char* color = kPalette[(s.color >= 0 ? s.color : static_cast<int>(k)) % kPaletteSize];
    const double lx = xs.p1 + 14;
    o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 26) << "\" y2=\"" << num(ly)
      << "\" stroke=\"" << color << "\" stroke-width=\"1.8\"" << (s.dashed ? " stroke-dasharray=\"6,4\"" : "")
      << "/>\n";
    marker(o, static_cast<int>(k), lx + 13, ly, color);
    text(o, lx + 32, ly + 4, s.label, "start", 11);
    ly += 18;
  }
  o << "</svg>\n";
  return o.str();
}

void write(const Plot& plot, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << render(plot);
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace jetridge::svg
