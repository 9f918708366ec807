#include "pcflow/geometry/render/attribute_colors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace pcflow {

namespace {

std::vector<Rgb> directColors(std::span<const double> values, Rgb invalidColor) {
  const double scale = 255 / colorColumnScale(values);
  std::vector<Rgb> colors(values.size() / 3);
  for (std::size_t i = 0; i < colors.size(); ++i) {
    std::array<std::uint8_t, 3> channel{};
    bool finite = true;
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = values[3 * i + c];
      finite = finite && std::isfinite(v);
      channel[c] = static_cast<std::uint8_t>(std::lround(std::clamp(finite ? v * scale : 0.0, 0.0, 255.0)));
    }
    colors[i] = finite ? Rgb{channel[0], channel[1], channel[2]} : invalidColor;
  }
  return colors;
}

std::vector<Rgb> normalMapColors(std::span<const double> values, const std::optional<Vec3>& towards,
                                 Rgb invalidColor) {
  std::vector<Vec3> directions(values.size() / 3);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Vec3 v(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
    const double norm = v.norm();
    // a zero vector has no direction: drawn as invalid, like a NaN
    directions[i] = norm > 0 ? Vec3(v / norm) : Vec3::Constant(std::nan(""));
    if (towards && directions[i].dot(*towards) < 0) directions[i] = -directions[i];
  }
  std::vector<Rgb> colors = normalColors(directions);
  for (std::size_t i = 0; i < colors.size(); ++i)
    if (!directions[i].allFinite()) colors[i] = invalidColor;
  return colors;
}

}  // namespace

bool isColorColumnName(const std::string& name) { return name == "color" || name == "colour" || name == "rgb"; }

double colorColumnScale(std::span<const double> values) {
  return std::any_of(values.begin(), values.end(), [](double v) { return std::isfinite(v) && v > 1; }) ? 255 : 1;
}

AttributeColors attributeColors(const std::string& name, int width, std::span<const double> values,
                                const ColorizeOptions& options, std::optional<Vec3> towards) {
  if (width != 1 && width != 3)
    throw std::invalid_argument("column '" + name + "' has " + std::to_string(width) +
                                " components; colours come from a scalar or a 3-vector column");
  if (values.size() % static_cast<std::size_t>(width) != 0)
    throw std::invalid_argument("column '" + name + "': " + std::to_string(values.size()) +
                                " values are not a whole number of rows of " + std::to_string(width));
  AttributeColors result;
  if (width == 3) {
    result.coloring = isColorColumnName(name) ? AttributeColoring::rgb : AttributeColoring::normalMap;
    result.colors = isColorColumnName(name) ? directColors(values, options.invalidColor)
                                            : normalMapColors(values, towards, options.invalidColor);
    return result;
  }
  Colorized colorized = colorize(values, options);
  result.colors = std::move(colorized.colors);
  result.colorbar = ColorbarOptions{.colormap = options.colormap,
                                    .range = colorized.range,
                                    .label = name,
                                    .invalidCount = colorized.invalidCount,
                                    .invalidColor = options.invalidColor};
  return result;
}

}  // namespace pcflow
