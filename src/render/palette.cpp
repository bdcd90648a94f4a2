// Colour maps and per-vertex quantities (palette.hpp).
#include <jetridge/palette.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jetridge {

namespace {

constexpr double pi = 3.14159265358979323846;

constexpr QuantityInfo infos[quantity_count] = {
    {Quantity::k1, "k1", "k1 (max. principal curvature)", "k1", ColorMapKind::diverging, false},
    {Quantity::k2, "k2", "k2 (min. principal curvature)", "k2", ColorMapKind::diverging, false},
    {Quantity::mean, "mean", "mean curvature H", "mean_curvature", ColorMapKind::diverging, false},
    {Quantity::gauss, "gauss", "Gaussian curvature K", "gaussian_curvature", ColorMapKind::diverging, false},
    {Quantity::shape_index, "shape-index", "shape index", "shape_index", ColorMapKind::diverging, true},
    {Quantity::curvedness, "curvedness", "curvedness", "curvedness", ColorMapKind::sequential, false},
    {Quantity::k1_minus_k2, "k1-k2", "k1 - k2", "k1_minus_k2", ColorMapKind::sequential, false},
    {Quantity::condition, "condition", "log10 condition number", "log10_condition", ColorMapKind::sequential, false},
    {Quantity::flags, "flags", "flags", "flags", ColorMapKind::categorical, true},
};

// ColorBrewer RdBu (9 classes), from blue (negative) through near white to red.
constexpr Rgb8 rdbu[] = {{{33, 102, 172}},  {{67, 147, 195}},  {{146, 197, 222}}, {{209, 229, 240}}, {{247, 247, 247}},
                         {{253, 219, 199}}, {{244, 165, 130}}, {{214, 96, 77}},   {{178, 24, 43}}};
// viridis at 9 evenly spaced points.
constexpr Rgb8 viridis[] = {{{68, 1, 84}},    {{71, 45, 123}},  {{59, 82, 139}},  {{44, 114, 142}}, {{33, 144, 140}},
                            {{39, 173, 129}}, {{93, 200, 99}},  {{170, 220, 50}}, {{253, 231, 37}}};
// Okabe-Ito colours for the flag bits, most serious first.
constexpr FlagEntry flag_table[] = {
    {monge_flag::failed, "failed", {{213, 94, 0}}},                  // vermillion
    {monge_flag::ill_conditioned, "ill-conditioned", {{230, 159, 0}}},  // orange
    {monge_flag::degree_lowered, "degree lowered", {{240, 228, 66}}},  // yellow
    {monge_flag::unoriented, "unoriented", {{204, 121, 167}}},         // reddish purple
    {monge_flag::isolated, "isolated", {{0, 0, 0}}},                   // black
    {monge_flag::points_added, "points added", {{86, 180, 233}}},      // sky blue
    {monge_flag::boundary, "boundary", {{0, 114, 178}}},               // blue
};
constexpr Rgb8 no_flag = {{215, 215, 210}};

template <std::size_t N>
Rgb8 interpolate(const Rgb8 (&table)[N], double t) {
  if (!(t >= 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double x = t * (N - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), N - 2);
  const double f = x - static_cast<double>(i);
  Rgb8 c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(std::lround(table[i][k] + f * (table[i + 1][k] - table[i][k])));
  return c;
}

double parse_double(std::string_view s, const std::string& what) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) throw std::invalid_argument(what);
  return v;
}

}  // namespace

const QuantityInfo& quantity_info(Quantity q) { return infos[static_cast<int>(q) % quantity_count]; }

Quantity parse_quantity(std::string_view name) {
  for (const QuantityInfo& i : infos)
    if (name == i.name) return i.quantity;
  // Accepted spellings of the same quantities.
  if (name == "H" || name == "mean-curvature") return Quantity::mean;
  if (name == "K" || name == "gaussian" || name == "gaussian-curvature") return Quantity::gauss;
  if (name == "shape_index") return Quantity::shape_index;
  if (name == "k1_minus_k2" || name == "anisotropy") return Quantity::k1_minus_k2;
  if (name == "cond") return Quantity::condition;
  throw std::invalid_argument("unknown quantity '" + std::string(name) + "': expected one of " + quantity_names());
}

std::string quantity_names() {
  std::string s;
  for (const QuantityInfo& i : infos) s += (s.empty() ? "" : ", ") + std::string(i.name);
  return s;
}

double quantity_value(const MongeForm& m, Quantity q) {
  const double k1 = m.k1, k2 = m.k2;
  switch (q) {
    case Quantity::k1: return k1;
    case Quantity::k2: return k2;
    case Quantity::mean: return 0.5 * (k1 + k2);
    case Quantity::gauss: return k1 * k2;
    case Quantity::shape_index:
      if (std::isnan(k1) || std::isnan(k2)) return std::numeric_limits<double>::quiet_NaN();
      return 2 / pi * std::atan2(k1 + k2, k1 - k2);
    case Quantity::curvedness: return std::sqrt(0.5 * (k1 * k1 + k2 * k2));
    case Quantity::k1_minus_k2: return k1 - k2;
    case Quantity::condition: return m.condition > 0 ? std::log10(m.condition) : std::numeric_limits<double>::quiet_NaN();
    case Quantity::flags: return static_cast<double>(m.flags);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<float> quantity_values(std::span<const MongeForm> forms, Quantity q) {
  std::vector<float> v(forms.size());
  for (std::size_t i = 0; i < forms.size(); ++i) v[i] = static_cast<float>(quantity_value(forms[i], q));
  return v;
}

ColorRange robust_range(std::span<const float> values, Quantity q) {
  const QuantityInfo& info = quantity_info(q);
  if (q == Quantity::shape_index) return {-1, 1};
  if (q == Quantity::flags) return {0, 255};
  const bool is_signed = info.map == ColorMapKind::diverging;
  std::vector<float> v;
  v.reserve(values.size());
  for (float x : values)
    if (std::isfinite(x)) v.push_back(is_signed ? std::abs(x) : x);
  if (v.empty()) return is_signed ? ColorRange{-1, 1} : ColorRange{0, 1};
  auto percentile = [&](double p) {
    const std::size_t k = static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return static_cast<double>(v[k]);
  };
  ColorRange r;
  if (is_signed) {
    const double a = percentile(0.98);
    r = {-a, a};
  } else {
    r.lo = percentile(0.02);
    r.hi = percentile(0.98);
  }
  if (!(r.hi > r.lo)) {  // constant (or nearly): a range around the value
    const double c = 0.5 * (r.lo + r.hi), w = std::max(std::abs(c) * 1e-3, 1e-12);
    r = {c - w, c + w};
  }
  return r;
}

ColorRange parse_range(std::string_view text) {
  const std::string what = "range '" + std::string(text) + "': expected LO,HI with LO < HI, e.g. -2,2";
  const auto comma = text.find(',');
  if (comma == std::string_view::npos) throw std::invalid_argument(what);
  ColorRange r{parse_double(text.substr(0, comma), what), parse_double(text.substr(comma + 1), what)};
  if (!(r.lo < r.hi)) throw std::invalid_argument(what);
  return r;
}

Rgb8 diverging_rgb(double t) { return interpolate(rdbu, t); }
Rgb8 sequential_rgb(double t) { return interpolate(viridis, t); }
std::span<const Rgb8> diverging_table() { return rdbu; }
std::span<const Rgb8> sequential_table() { return viridis; }

Rgb8 flags_rgb(std::uint32_t flags) {
  for (const FlagEntry& e : flag_table)
    if (flags & e.bit) return e.rgb;
  return no_flag;
}

std::span<const FlagEntry> flag_entries() { return flag_table; }

Rgb8 quantity_rgb(Quantity q, double value, ColorRange r) {
  if (std::isnan(value)) return palette::missing;
  const QuantityInfo& info = quantity_info(q);
  if (info.map == ColorMapKind::categorical) return flags_rgb(static_cast<std::uint32_t>(value));
  const double t = (value - r.lo) / (r.hi - r.lo);
  return info.map == ColorMapKind::diverging ? diverging_rgb(t) : sequential_rgb(t);
}

}  // namespace jetridge
