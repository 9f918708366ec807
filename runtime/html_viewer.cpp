#include "pcflow/runtime/html_viewer.hpp"

#include "pcflow/geometry/render/attribute_colors.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "pcflow/runtime/base64.hpp"

namespace pcflow {

// runtime/viewer/viewer.{html,js,css}, made string constants of a generated
// source by CMakeLists.txt.
namespace viewer_assets {
extern const std::string_view html, js, css;
}

namespace {

using Json = nlohmann::ordered_json;

// SplitMix64's finalizer (Steele et al. 2014): a bijection of 64-bit words
// whose outputs look independent for consecutive inputs.
std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Little-endian, whatever the host: the page reads them as typed arrays.
void appendUint32(std::string& bytes, std::uint32_t word) {
  for (int shift = 0; shift < 32; shift += 8) bytes += static_cast<char>(word >> shift & 0xffu);
}
void appendFloat(std::string& bytes, double value) {
  appendUint32(bytes, std::bit_cast<std::uint32_t>(static_cast<float>(value)));
}

std::string htmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON that can sit inside <script>: '<', '>' and '&' only occur in strings
// there, where \u escapes mean the same, so no "</script>" or "<!--" can form.
// Non-ASCII is escaped too, and invalid UTF-8 replaced, so any name is safe.
std::string scriptSafeJson(const Json& json) {
  const std::string text = json.dump(-1, ' ', true, Json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  }
  return out;
}

// 2000000 -> "2,000,000"
std::string groupedCount(std::size_t count) {
  std::string digits = std::to_string(count), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string countText(std::size_t shown, std::size_t total) {
  if (shown == total) return "showing " + groupedCount(total) + " points";
  return "showing " + groupedCount(shown) + " of " + groupedCount(total) + " points";
}

// The template with each {{key}} replaced by its value, in one pass, so that
// a value containing "{{...}}" stays as it is.
std::string fillTemplate(std::string_view text, const std::map<std::string_view, std::string_view>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find("{{", at);
    const std::size_t close = open == std::string_view::npos ? open : text.find("}}", open + 2);
    if (close == std::string_view::npos) break;
    const auto value = values.find(text.substr(open + 2, close - open - 2));
    if (value == values.end()) {
      out.append(text.substr(at, open + 2 - at));
      at = open + 2;
      continue;
    }
    out.append(text.substr(at, open - at));
    out.append(value->second);
    at = close + 2;
  }
  out.append(text.substr(at));
  return out;
}

enum class ColumnKind { scalar, direction, rgb };

const char* kindName(ColumnKind kind) {
  switch (kind) {
    case ColumnKind::scalar: return "scalar";
    case ColumnKind::direction: return "direction";
    case ColumnKind::rgb: return "rgb";
  }
  return "scalar";
}


// One entry of the page's "colour by" list, with the shown values of every
// layer that has it.
struct DisplayColumn {
  std::string name;
  ColumnKind kind = ColumnKind::scalar;
  // layer index -> shown values: one per point (scalar) or three (direction, rgb)
  std::map<std::size_t, std::vector<double>> values = {};
};

// The points (and triangles, renumbered) that a layer keeps within its share.
struct Selection {
  std::vector<std::size_t> vertices;
  std::vector<std::array<Index, 3>> triangles;
};

Selection selectLayer(const ViewerLayer& layer, std::size_t share) {
  const std::size_t count = layer.positions.size();
  Selection selection;
  if (layer.triangles.empty() || share >= count) {
    selection.vertices = strideSample(count, share);
    if (share >= count) selection.triangles = layer.triangles;
    return selection;
  }
  // A mesh keeps a stride sample of its triangles and the vertices they use:
  // as many triangles as keep the vertices within the share. The fraction
  // share / count of the triangles is a first guess; a sparse sample shares
  // fewer vertices, so the guess shrinks until it fits (a triangle brings at
  // most 3 vertices, so share / 3 triangles always do).
  constexpr Index kUnused = std::numeric_limits<Index>::max();
  std::vector<Index> renumbered;
  std::vector<std::size_t> kept;
  auto usedVertices = [&](std::size_t keep) {
    kept = strideSample(layer.triangles.size(), std::max<std::size_t>(keep, 1));
    renumbered.assign(count, kUnused);
    std::size_t used = 0;
    for (const std::size_t t : kept)
      for (const Index v : layer.triangles[t])
        if (renumbered[v] == kUnused) {
          renumbered[v] = 0;
          ++used;
        }
    return used;
  };
  auto keep = static_cast<std::size_t>(static_cast<double>(layer.triangles.size()) * static_cast<double>(share) /
                                       static_cast<double>(count));
  for (std::size_t used = usedVertices(keep); used > share && keep > 1; used = usedVertices(keep))
    keep = std::min(keep - 1, std::max(share / 3, static_cast<std::size_t>(static_cast<double>(keep) *
                                                                          static_cast<double>(share) /
                                                                          static_cast<double>(used) * 0.98)));
  for (std::size_t v = 0; v < count; ++v) {
    if (renumbered[v] == kUnused) continue;
    renumbered[v] = static_cast<Index>(selection.vertices.size());
    selection.vertices.push_back(v);
  }
  selection.triangles.reserve(kept.size());
  for (const std::size_t t : kept) {
    const auto& triangle = layer.triangles[t];
    selection.triangles.push_back({renumbered[triangle[0]], renumbered[triangle[1]], renumbered[triangle[2]]});
  }
  return selection;
}

void validate(const ViewerLayer& layer) {
  const std::size_t count = layer.positions.size();
  for (std::size_t t = 0; t < layer.triangles.size(); ++t)
    for (const Index v : layer.triangles[t])
      if (v >= count)
        throw std::invalid_argument("viewerHtml: layer '" + layer.name + "': triangle " + std::to_string(t) +
                                    " uses vertex " + std::to_string(v) + " of " + std::to_string(count));
  for (const auto& column : layer.columns) {
    if (column.width < 1)
      throw std::invalid_argument("viewerHtml: layer '" + layer.name + "': column '" + column.name +
                                  "' has width " + std::to_string(column.width));
    if (column.values.size() != count * static_cast<std::size_t>(column.width))
      throw std::invalid_argument("viewerHtml: layer '" + layer.name + "': column '" + column.name + "' has " +
                                  std::to_string(column.values.size()) + " values for " + std::to_string(count) +
                                  " points of width " + std::to_string(column.width));
  }
}

// Points per layer: all of them within the budget, else shares in proportion
// (at least one point for a non-empty layer).
std::vector<std::size_t> layerShares(const std::vector<ViewerLayer>& layers, std::size_t budget) {
  std::size_t total = 0;
  for (const auto& layer : layers) total += layer.positions.size();
  std::vector<std::size_t> shares;
  for (const auto& layer : layers) {
    const std::size_t count = layer.positions.size();
    if (total <= budget) {
      shares.push_back(count);
      continue;
    }
    const auto share = static_cast<std::size_t>(static_cast<double>(budget) * static_cast<double>(count) /
                                                static_cast<double>(total));
    shares.push_back(std::min(count, std::max<std::size_t>(share, 1)));
  }
  return shares;
}

Json scalarStats(const DisplayColumn& column) {
  std::vector<double> finite;
  for (const auto& [layer, values] : column.values)
    for (const double v : values)
      if (std::isfinite(v)) finite.push_back(v);
  Json stats = {{"min", 0.0}, {"max", 0.0}, {"p01", 0.0}, {"p99", 0.0}, {"offset", 0.0}};
  if (finite.empty()) return stats;
  const auto [low, high] = std::minmax_element(finite.begin(), finite.end());
  const double min = *low, max = *high;
  stats["min"] = min;
  stats["max"] = max;
  // the range Render's `range: auto` takes, so page and picture agree
  const ValueRange range = robustRange(finite, 1, 99);
  stats["p01"] = range.lo;
  stats["p99"] = range.hi;
  stats["offset"] = min / 2 + max / 2;  // halves first: no overflow near the double range
  return stats;
}

}  // namespace

std::vector<std::size_t> strideSample(std::size_t count, std::size_t keep) {
  std::vector<std::size_t> indices;
  if (keep == 0) return indices;
  if (keep >= count) {
    indices.resize(count);
    for (std::size_t i = 0; i < count; ++i) indices[i] = i;
    return indices;
  }
  indices.reserve(keep);
  // Stride j is [floor(j count / keep), floor((j + 1) count / keep)), computed
  // as j q + floor(j r / keep) with count = q keep + r, which cannot overflow.
  const std::size_t quotient = count / keep, remainder = count % keep;
  const auto strideStart = [&](std::size_t j) { return j * quotient + j * remainder / keep; };
  for (std::size_t j = 0; j < keep; ++j) {
    const std::size_t begin = strideStart(j), length = strideStart(j + 1) - begin;
    indices.push_back(begin + static_cast<std::size_t>(splitMix64(j) % length));
  }
  return indices;
}

ViewerLayer viewerLayer(std::string name, const PointTable& table) {
  ViewerLayer layer{.name = std::move(name), .positions = table.positions};
  for (const auto& column : table.columns) {
    std::vector<double> values(column.values.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = column.values.at(i);
    layer.columns.push_back({.name = column.name, .width = column.width, .values = std::move(values)});
  }
  return layer;
}

std::string viewerHtml(const std::vector<ViewerLayer>& layers, const ViewerOptions& options, std::size_t* shownPoints) {
  if (options.upAxis != 'x' && options.upAxis != 'y' && options.upAxis != 'z')
    throw std::invalid_argument(std::string("viewerHtml: upAxis must be x, y or z, not '") + options.upAxis + "'");
  for (const auto& layer : layers) validate(layer);

  const std::vector<std::size_t> shares = layerShares(layers, options.pointBudget);
  std::vector<Selection> selections;
  for (std::size_t l = 0; l < layers.size(); ++l) selections.push_back(selectLayer(layers[l], shares[l]));

  // The frame: bounding-box centre and half diagonal of every finite position,
  // in double; the page gets (p - centre) / scale, within the unit ball.
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const auto& layer : layers)
    for (const Vec3& p : layer.positions)
      if (p.allFinite()) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
  const bool anyFinite = (low.array() <= high.array()).all();
  const Vec3 centre = anyFinite ? Vec3(low / 2 + high / 2) : Vec3::Zero();
  const double halfDiagonal = anyFinite ? (high - low).norm() / 2 : 0.0;
  const double scale = std::isfinite(halfDiagonal) && halfDiagonal > 0 ? halfDiagonal : 1.0;

  // The "colour by" list: every column name, in order of first appearance.
  std::vector<DisplayColumn> columns;
  std::map<std::string, std::size_t> columnIndex;
  const auto addValues = [&](std::string name, ColumnKind kind, std::size_t layerIndex, std::vector<double> values) {
    auto found = columnIndex.find(name);
    if (found != columnIndex.end() && columns[found->second].kind != kind) {
      name += " (" + layers[layerIndex].name + ")";  // same name, another kind: listed apart
      found = columnIndex.find(name);
    }
    if (found == columnIndex.end()) {
      found = columnIndex.emplace(name, columns.size()).first;
      columns.push_back({.name = name, .kind = kind});
    }
    columns[found->second].values[layerIndex] = std::move(values);
  };
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const std::vector<std::size_t>& shown = selections[l].vertices;
    for (const auto& column : layers[l].columns) {
      const auto width = static_cast<std::size_t>(column.width);
      if (width == 3) {
        std::vector<double> values;
        values.reserve(3 * shown.size());
        for (const std::size_t i : shown)
          for (std::size_t c = 0; c < 3; ++c) values.push_back(column.values[3 * i + c]);
        addValues(column.name, isColorColumnName(column.name) ? ColumnKind::rgb : ColumnKind::direction, l,
                  std::move(values));
        continue;
      }
      for (std::size_t c = 0; c < width; ++c) {
        std::vector<double> values;
        values.reserve(shown.size());
        for (const std::size_t i : shown) values.push_back(column.values[width * i + c]);
        addValues(width == 1 ? column.name : column.name + "[" + std::to_string(c) + "]", ColumnKind::scalar, l,
                  std::move(values));
      }
    }
  }

  Json columnsJson = Json::array();
  std::vector<double> offsets, rgbScales;
  for (const auto& column : columns) {
    Json entry = {{"name", column.name}, {"kind", kindName(column.kind)}};
    double offset = 0, rgbScale = 1;
    if (column.kind == ColumnKind::scalar) {
      entry.update(scalarStats(column));
      offset = entry["offset"].get<double>();
    } else if (column.kind == ColumnKind::rgb) {
      for (const auto& [layer, values] : column.values) rgbScale = std::max(rgbScale, colorColumnScale(values));
    }
    offsets.push_back(offset);
    rgbScales.push_back(rgbScale);
    columnsJson.push_back(std::move(entry));
  }

  std::size_t totalPoints = 0, totalShown = 0;
  Json layersJson = Json::array();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const ViewerLayer& layer = layers[l];
    const Selection& selection = selections[l];
    std::string positions;
    positions.reserve(12 * selection.vertices.size());
    for (const std::size_t i : selection.vertices)
      for (int k = 0; k < 3; ++k) appendFloat(positions, (layer.positions[i][k] - centre[k]) / scale);
    Json entry = {{"name", layer.name},
                  {"points", layer.positions.size()},
                  {"shown", selection.vertices.size()},
                  {"positions", base64Encode(positions)}};
    if (!layer.triangles.empty()) {
      std::string indices;
      indices.reserve(12 * selection.triangles.size());
      for (const auto& triangle : selection.triangles)
        for (const Index v : triangle) appendUint32(indices, v);
      entry["triangles"] = layer.triangles.size();
      entry["shownTriangles"] = selection.triangles.size();
      entry["indices"] = base64Encode(indices);
    }
    Json layerColumns = Json::array();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto found = columns[c].values.find(l);
      if (found == columns[c].values.end()) continue;
      std::string bytes;
      if (columns[c].kind == ColumnKind::rgb) {
        for (const double v : found->second)
          bytes += static_cast<char>(static_cast<std::uint8_t>(std::lround(std::clamp(v / rgbScales[c], 0.0, 1.0) * 255)));
      } else {
        bytes.reserve(4 * found->second.size());
        for (const double v : found->second) appendFloat(bytes, v - offsets[c]);
      }
      layerColumns.push_back({{"column", c}, {"data", base64Encode(bytes)}});
    }
    entry["columns"] = std::move(layerColumns);
    totalPoints += layer.positions.size();
    totalShown += selection.vertices.size();
    layersJson.push_back(std::move(entry));
  }

  std::string title = options.title;
  if (title.empty()) {
    for (const auto& layer : layers) title += (title.empty() ? "" : ", ") + layer.name;
    if (title.empty()) title = "pcflow view";
  }
  const Json data = {{"version", 1},
                     {"title", title},
                     {"up", std::string(1, options.upAxis)},
                     {"colorBy", options.colorBy},
                     {"frame", {{"centre", {centre.x(), centre.y(), centre.z()}}, {"scale", scale}}},
                     {"points", totalPoints},
                     {"shown", totalShown},
                     {"columns", std::move(columnsJson)},
                     {"layers", std::move(layersJson)}};
  if (shownPoints) *shownPoints = totalShown;
  const std::string escapedTitle = htmlEscape(title), count = htmlEscape(countText(totalShown, totalPoints));
  const std::string json = scriptSafeJson(data);
  return fillTemplate(viewer_assets::html, {{"title", escapedTitle},
                                            {"count", count},
                                            {"style", viewer_assets::css},
                                            {"script", viewer_assets::js},
                                            {"data", json}});
}

}  // namespace pcflow
