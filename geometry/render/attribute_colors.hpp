// Colours for one per-point attribute, read the way Render reads a `color`
// column: a scalar through a colormap (with the colorbar that explains it),
// a colour as it is, any other 3-vector as a normal map.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pcflow/geometry/render/annotate.hpp"
#include "pcflow/geometry/render/colormap.hpp"

namespace pcflow {

enum class AttributeColoring {
  colormap,   // width 1: colorize(values, options)
  rgb,        // width 3 named color, colour or rgb: 0..1, or 0..255 when any value exceeds 1
  normalMap,  // any other width 3: normalColors of the normalised vectors, each
              // flipped to face `towards` when given (normals without a sign
              // then look as if oriented toward the viewer)
};

struct AttributeColors {
  std::vector<Rgb> colors;                   // one per point
  AttributeColoring coloring = AttributeColoring::colormap;
  std::optional<ColorbarOptions> colorbar;   // colormap only: labelled `name`
};

// `values` holds `width` doubles per point, point-major. Points with a
// non-finite value (or a zero vector, for a normal map) get
// options.invalidColor; for a scalar the colorbar counts them. std::invalid_argument for
// a width other than 1 or 3, or a size that is not a multiple of it.
// A 3-vector column named color, colour or rgb holds colours.
bool isColorColumnName(const std::string& name);
// What a colour column's values are out of: 255 when any finite value
// exceeds 1 (8-bit colours), else 1.
double colorColumnScale(std::span<const double> values);

AttributeColors attributeColors(const std::string& name, int width, std::span<const double> values,
                                const ColorizeOptions& options = {}, std::optional<Vec3> towards = {});

}  // namespace pcflow
