// jetridge/palette.hpp — the colours of every output: the ridge classes and umbilic kinds of the
// thesis's figures, and colour maps of the per-vertex quantities (k1, k2, mean and Gaussian
// curvature, shape index, curvedness, k1 - k2, condition number, flags).
//
// Colour maps are perceptual and readable with the common colour-vision deficiencies:
// - diverging (signed quantities, 0 in the middle): ColorBrewer's RdBu, blue for negative,
//   near white at 0, red for positive;
// - sequential (unsigned quantities): viridis, dark blue-purple (low) to yellow (high);
// - categorical (flags): the Okabe-Ito palette.
// Each is a small table of the published definition, interpolated linearly in sRGB.
// Depends only on the Monge form (usable by io, render and view).
#pragma once

#include <jetridge/monge_form.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace jetridge {

using Rgb8 = std::array<std::uint8_t, 3>;

// ---------------------------------------------------------------- ridges and markers
namespace palette {
inline constexpr Rgb8 ridge_class[4] = {{{30, 70, 255}}, {{0, 190, 40}}, {{235, 20, 20}}, {{255, 215, 0}}};
inline constexpr Rgb8 lemon = {{255, 140, 0}}, monstar = {{200, 0, 220}}, star = {{0, 210, 230}};
inline constexpr Rgb8 turning = {{255, 255, 255}}, purple = {{140, 26, 217}};
inline constexpr Rgb8 missing = {{150, 150, 150}};  // NaN values
inline constexpr Rgb8 surface = {{204, 204, 199}};  // the plain shaded mesh
// Vertices of the certified graph (polysurf topology) that are not regular; its edges take the
// ridge classes' blue and red.
inline constexpr Rgb8 umbilic3 = {{0, 190, 40}}, umbilic1 = {{255, 215, 0}}, critical = {{30, 30, 30}};
}  // namespace palette

// ---------------------------------------------------------------- per-vertex quantities
enum class Quantity : std::uint8_t {
  k1, k2, mean, gauss, shape_index, curvedness, k1_minus_k2, condition, flags
};
inline constexpr int quantity_count = 9;

enum class ColorMapKind : std::uint8_t { diverging, sequential, categorical };

struct QuantityInfo {
  Quantity quantity;
  const char* name;   // the option value: "k1", "mean", "shape-index", ...
  const char* label;  // for colour bars and scalar properties: "mean curvature H", ...
  const char* field;  // a property name without spaces: "mean_curvature", ...
  ColorMapKind map;
  bool fixed_range;   // shape index [-1, 1]; flags
};
const QuantityInfo& quantity_info(Quantity q);
// By option name; std::invalid_argument listing the names otherwise.
Quantity parse_quantity(std::string_view name);
std::string quantity_names();  // "k1, k2, mean, ..." for help texts

// The value at one vertex. mean H = (k1 + k2) / 2, Gaussian K = k1 k2, shape index
// S = (2/pi) atan2(k1 + k2, k1 - k2) in [-1, 1] (with the outward normal a convex cap is -1,
// a saddle 0, a concave cup +1), curvedness sqrt((k1^2 + k2^2) / 2), condition: log10 of
// kappa(M'), flags: the bit set. NaN where the fit gives none.
double quantity_value(const MongeForm& m, Quantity q);
std::vector<float> quantity_values(std::span<const MongeForm> forms, Quantity q);

struct ColorRange {
  double lo = 0, hi = 1;
};
// The default range: signed quantities symmetric about 0, +-(98th percentile of |value|);
// unsigned ones from the 2nd to the 98th percentile; the shape index [-1, 1]. NaNs ignored;
// a degenerate range is widened so that lo < hi.
ColorRange robust_range(std::span<const float> values, Quantity q);
// "LO,HI" (lo < hi, finite); std::invalid_argument otherwise.
ColorRange parse_range(std::string_view text);

// Colour maps at t in [0, 1] (clamped).
Rgb8 diverging_rgb(double t);
Rgb8 sequential_rgb(double t);
// Their tables (evenly spaced in t), for other renderers (the HTML viewer).
std::span<const Rgb8> diverging_table();
std::span<const Rgb8> sequential_table();
// Flags: the most serious bit set (failed, ill-conditioned, degree lowered, unoriented,
// isolated, points added, boundary), light grey when none.
Rgb8 flags_rgb(std::uint32_t flags);
struct FlagEntry {
  std::uint32_t bit;
  const char* name;
  Rgb8 rgb;
};
std::span<const FlagEntry> flag_entries();  // most serious first

// The colour of a value of q in range r (NaN: palette::missing).
Rgb8 quantity_rgb(Quantity q, double value, ColorRange r);

}  // namespace jetridge
