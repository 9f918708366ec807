// Scalar values to colours: colormaps, value ranges and the normal map.
//
//   Colorized shaded = colorize(meanCurvature, {.colormap = Colormap::coolwarm, .symmetric = true});
//
// Colormaps, t in [0, 1] (t outside clamps):
//   viridis   matplotlib's viridis (van der Walt, Smith & Firing 2015; CC0): its
//             256 canonical entries at t = i/255, linear in between. Perceptually
//             uniform, lightness increasing.
//   coolwarm  Moreland's diverging map ("Diverging Color Maps for Scientific
//             Visualization", ISVC 2009): the paper's Msh interpolation from
//             (59, 76, 192) through the unsaturated (221, 221, 221) at t = 0.5 to
//             (180, 4, 38), with sRGB and CIELAB (D65 white 0.9505, 1, 1.089) as
//             in the paper. It is evaluated exactly at t = k/1024 and linearly
//             in between (off the exact curve by under 0.01 of an 8-bit step).
//   gray      black to white, round(255 t).
#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/render/image.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class Colormap { viridis, coolwarm, gray };

// Non-finite values (NaN, ±inf) are drawn in this dark grey, which none of the
// colour maps but gray passes through.
inline constexpr Rgb kInvalidValueColor{80, 80, 80};

// "viridis", "coolwarm", "gray" (the enumerator's name).
std::string_view colormapName(Colormap colormap);
// Inverse of colormapName (case-insensitive); std::invalid_argument naming the
// valid names otherwise.
Colormap parseColormap(std::string_view name);
std::span<const std::string_view> colormapNames();

// The colour at t (clamped to [0, 1]); kInvalidValueColor for a NaN t.
Rgb colormapColor(Colormap colormap, double t);

struct ValueRange {
  double lo = 0;
  double hi = 1;
  friend bool operator==(const ValueRange&, const ValueRange&) = default;
};

// The lowPercentile-th and highPercentile-th percentiles of the finite
// values, interpolated linearly between order statistics (numpy's default:
// the p-th percentile of n values sits at rank p/100 (n - 1)). Computed with
// nth_element on a copy, so the result depends on the values only, not on
// their order. When they coincide (all values equal, say v) the range is
// widened to v ± |v|/10, or ±1 around 0; with no finite value it is [0, 1].
// std::invalid_argument unless 0 <= lowPercentile <= highPercentile <= 100.
ValueRange robustRange(std::span<const double> values, double lowPercentile = 1,
                       double highPercentile = 99);

// [-m, m] with m = max(|lo|, |hi|): a diverging map then puts 0 at its middle.
ValueRange symmetricRange(const ValueRange& range);

struct ColorizeOptions {
  Colormap colormap = Colormap::viridis;
  // The values mapped to t = 0 and t = 1 (lo > hi reverses the map); values
  // outside clamp. Unset: robustRange(values, 1, 99).
  std::optional<ValueRange> range = {};
  bool symmetric = false;       // the range (given or robust) made symmetricRange
  Rgb invalidColor = kInvalidValueColor;  // for NaN and ±inf values
};

struct Colorized {
  std::vector<Rgb> colors;      // one per value
  ValueRange range;             // the range used (for the colorbar)
  std::size_t invalidCount = 0; // values that were not finite
};

// t = (v - lo) / (hi - lo) through the colour map; when lo == hi a value
// below, at or above it gets t = 0, 0.5, 1. std::invalid_argument for a
// non-finite range bound.
Colorized colorize(std::span<const double> values, const ColorizeOptions& options = {});

// The usual normal map: each component of n mapped by n * 0.5 + 0.5 to
// [0, 255] (rounded, clamped; n should be unit); kInvalidValueColor for a
// normal with a non-finite component.
std::vector<Rgb> normalColors(std::span<const Vec3> normals);

}  // namespace pcflow
