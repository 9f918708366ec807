#include "pcflow/geometry/render/points.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/render/visibility.hpp"

namespace pcflow {

namespace {

using render_detail::kNoPrimitive;

constexpr double kMaxRadiusPixels = 256;

struct Projected {
  float x = 0;
  float y = 0;
  float depth = 0;
  bool valid = false;
};

// The rows a splat covers: pixel centres j + 0.5 within the radius of y,
// plus the row that contains y. Shared by binning and drawing, so that both
// see the same span.
struct Span {
  int first = 0;
  int last = -1;
};
Span splatRows(double y, double radius) {
  const double centreRow = std::floor(y);
  return {static_cast<int>(std::min(std::ceil(y - radius - 0.5), centreRow)),
          static_cast<int>(std::max(std::floor(y + radius - 0.5), centreRow))};
}

Rgb scaled(Rgb color, double factor) {
  auto channel = [factor](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c * factor, 0.0, 255.0)));
  };
  return {channel(color.r), channel(color.g), channel(color.b)};
}

// See PointStyle::fillGaps. Reads `keys`, returns the filled copy, so the
// result does not depend on the order pixels are visited in.
std::vector<std::uint64_t> fillGaps(const std::vector<std::uint64_t>& keys, int width, int height, double radius,
                                    double scale) {
  const int d = static_cast<int>(std::ceil(radius));
  const double gap = 2 * d / scale;
  auto depthOf = [](std::uint64_t key) { return render_detail::keyDepth(key); };
  const int offsets[8][2] = {{-d, -d}, {0, -d}, {d, -d}, {-d, 0}, {d, 0}, {-d, d}, {0, d}, {d, d}};
  std::vector<std::uint64_t> filled = keys;
  const auto rowWidth = static_cast<std::size_t>(width);
  parallelFor(static_cast<std::size_t>(height), [&](std::size_t rowIndex) {
    const int row = static_cast<int>(rowIndex);
    for (int column = 0; column < width; ++column) {
      const std::size_t pixel = rowIndex * rowWidth + static_cast<std::size_t>(column);
      const double own = static_cast<double>(depthOf(keys[pixel]));
      int nearer = 0;
      std::uint64_t nearest = ~std::uint64_t{0};
      for (const auto& offset : offsets) {
        const int x = column + offset[0], y = row + offset[1];
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        const std::uint64_t key = keys[static_cast<std::size_t>(y) * rowWidth + static_cast<std::size_t>(x)];
        if (render_detail::keyPrimitive(key) == kNoPrimitive) continue;
        if (static_cast<double>(depthOf(key)) < own - gap) {
          ++nearer;
          nearest = std::min(nearest, key);
        }
      }
      if (nearer >= 6) filled[pixel] = nearest;
    }
  }, {}, 8);
  return filled;
}

}  // namespace

PointDrawResult drawPoints(Canvas& canvas, const Camera& camera, const PointData& points,
                           const PointStyle& style) {
  const std::size_t count = points.positions.size();
  if (!points.normals.empty() && points.normals.size() != count)
    throw std::invalid_argument("drawPoints: " + std::to_string(points.normals.size()) +
                                " normals for " + std::to_string(count) + " points");
  if (!points.colors.empty() && points.colors.size() != count)
    throw std::invalid_argument("drawPoints: " + std::to_string(points.colors.size()) +
                                " colours for " + std::to_string(count) + " points");
  double radius = style.worldRadius > 0 ? camera.toPixels(style.worldRadius) : style.radiusPixels;
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("drawPoints: the splat radius must be positive and finite");
  radius = std::min(radius, kMaxRadiusPixels);
  if (!(style.ambient >= 0 && style.ambient <= 1))
    throw std::invalid_argument("drawPoints: ambient must lie in [0, 1]");
  if (!(style.edlStrength >= 0) || style.edlRadius < 1)
    throw std::invalid_argument("drawPoints: edlStrength must be >= 0 and edlRadius >= 1");

  PointDrawResult result;
  result.radiusPixels = radius;
  result.shading = style.shading;
  if (result.shading == PointShading::automatic)
    result.shading = !points.normals.empty()  ? PointShading::lambert
                     : !points.colors.empty() ? PointShading::flat
                                              : PointShading::edl;
  if (result.shading == PointShading::lambert && points.normals.empty())
    throw std::invalid_argument("drawPoints: lambert shading needs normals");

  const int width = canvas.width();
  const int height = canvas.height();
  if (width == 0 || height == 0 || count == 0) return result;

  std::vector<Projected> projected(count);
  parallelFor(count, [&](std::size_t i) {
    const Vec3 p = camera.project(points.positions[i]);
    if (!p.allFinite()) return;
    projected[i] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()), true};
  }, {}, 4096);
  for (const Projected& p : projected) result.pointsSkipped += p.valid ? 0 : 1;

  // A splat reaches at most radius + 1 pixels from its centre: points
  // farther outside the image are dropped here, which also keeps the
  // coordinates below in int range.
  const double reach = radius + 1;
  auto rowsOf = [&](std::size_t i, int& first, int& last) {
    const Projected& p = projected[i];
    if (!p.valid) return false;
    const auto x = static_cast<double>(p.x);
    const auto y = static_cast<double>(p.y);
    if (x < -reach || x > width + reach || y < -reach || y > height + reach) return false;
    const Span rows = splatRows(y, radius);
    first = std::max(rows.first, 0);
    last = std::min(rows.last, height - 1);
    return first <= last;
  };
  const render_detail::Bands bands = render_detail::binByBands(count, height, rowsOf);

  std::vector<std::uint64_t> keys = render_detail::keysFromDepth(canvas.depth);
  const double sqRadius = radius * radius;
  parallelFor(static_cast<std::size_t>(bands.count), [&](std::size_t band) {
    const int bandFirst = static_cast<int>(band) * render_detail::kBandRows;
    const int bandLast = std::min(bandFirst + render_detail::kBandRows, height) - 1;
    for (std::size_t k = bands.offsets[band]; k < bands.offsets[band + 1]; ++k) {
      const std::uint32_t i = bands.items[k];
      const Projected& p = projected[i];
      const auto x = static_cast<double>(p.x);
      const auto y = static_cast<double>(p.y);
      const std::uint64_t key = render_detail::visibilityKey(p.depth, i);
      const Span rows = splatRows(y, radius);
      const int centreRow = static_cast<int>(std::floor(y));
      const int centreColumn = static_cast<int>(std::floor(x));
      for (int row = std::max(rows.first, bandFirst); row <= std::min(rows.last, bandLast); ++row) {
        const double dy = row + 0.5 - y;
        int first = 1, last = 0;  // empty
        if (dy * dy <= sqRadius) {
          const double half = std::sqrt(sqRadius - dy * dy);
          first = static_cast<int>(std::ceil(x - half - 0.5));
          last = static_cast<int>(std::floor(x + half - 0.5));
        }
        if (row == centreRow) {
          if (first > last) first = last = centreColumn;
          first = std::min(first, centreColumn);
          last = std::max(last, centreColumn);
        }
        first = std::max(first, 0);
        last = std::min(last, width - 1);
        std::uint64_t* line = keys.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
        for (int column = first; column <= last; ++column)
          line[column] = std::min(line[column], key);
      }
    }
  }, {}, 1);

  if (style.fillGaps) {
    keys = fillGaps(keys, width, height, radius, camera.scale);
    keys = fillGaps(keys, width, height, 2 * radius, camera.scale);  // gaps up to twice as wide
  }

  // Pass 1: the depth of every won pixel, for the depth test of later calls
  // and for eye-dome lighting, which reads the neighbours' depths.
  const auto rowCount = static_cast<std::size_t>(height);
  const auto rowWidth = static_cast<std::size_t>(width);
  std::vector<std::size_t> wonPerRow(rowCount, 0);
  parallelFor(rowCount, [&](std::size_t row) {
    for (std::size_t pixel = row * rowWidth; pixel < (row + 1) * rowWidth; ++pixel) {
      const std::uint32_t i = render_detail::keyPrimitive(keys[pixel]);
      if (i == kNoPrimitive) continue;
      canvas.depth.depth[pixel] = projected[i].depth;
      ++wonPerRow[row];
    }
  }, {}, 8);
  for (std::size_t won : wonPerRow) result.pixelsDrawn += won;

  // Eye-dome lighting works on log z, z the distance from the virtual eye.
  std::vector<float> logDepth;
  const double eyeDistance = height / camera.scale;
  if (result.shading == PointShading::edl) {
    logDepth.resize(keys.size());
    const double offset = eyeDistance - camera.nearDepth;
    parallelFor(rowCount, [&](std::size_t row) {
      for (std::size_t pixel = row * rowWidth; pixel < (row + 1) * rowWidth; ++pixel) {
        const float depth = canvas.depth.depth[pixel];
        // Depths nearer than the eye (possible with a camera fitted to
        // something else) are held just in front of it.
        logDepth[pixel] = depth == DepthBuffer::kEmpty
                              ? DepthBuffer::kEmpty
                              : static_cast<float>(std::log(std::max(static_cast<double>(depth) + offset, 1e-6 * eyeDistance)));
      }
    }, {}, 8);
  }
  const int r = style.edlRadius;
  const int offsets[8][2] = {{-r, -r}, {0, -r}, {r, -r}, {-r, 0}, {r, 0}, {-r, r}, {0, r}, {r, r}};
  const double edlFactor = style.edlStrength * height / r / 8;

  // Pass 2: colours.
  parallelFor(rowCount, [&](std::size_t rowIndex) {
    const int row = static_cast<int>(rowIndex);
    for (int column = 0; column < width; ++column) {
      const std::size_t pixel = rowIndex * rowWidth + static_cast<std::size_t>(column);
      const std::uint32_t i = render_detail::keyPrimitive(keys[pixel]);
      if (i == kNoPrimitive) continue;
      const Rgb base = points.colors.empty() ? style.color : points.colors[i];
      double shade = 1;
      if (result.shading == PointShading::lambert) {
        const Vec3& n = points.normals[i];
        const double length = n.norm();
        const double cosine = length > 0 && std::isfinite(length) ? std::abs(n.dot(camera.forward)) / length : 0;
        shade = style.ambient + (1 - style.ambient) * cosine;
      } else if (result.shading == PointShading::edl) {
        const float own = logDepth[pixel];
        double sum = 0;
        for (const auto& offset : offsets) {
          const int x = column + offset[0];
          const int y = row + offset[1];
          if (x < 0 || y < 0 || x >= width || y >= height) continue;
          const float neighbour = logDepth[canvas.depth.index(x, y)];
          if (neighbour < own) sum += static_cast<double>(own - neighbour);
        }
        shade = std::exp(-edlFactor * sum);
      }
      canvas.color.set(column, row, shade == 1 ? base : scaled(base, shade));
    }
  }, {}, 8);
  return result;
}

}  // namespace pcflow
