#include "pcflow/geometry/io/off.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

namespace {

constexpr char kComment = '#';

// What the OFF keyword says each vertex line carries (Geomview's
// [C][N]OFF: colour and normal prefixes; texture and 4D variants are not
// point clouds pcflow reads).
struct OffVariant {
  bool normals = false;
  bool colors = false;
};

OffVariant offVariant(TextScanner& scanner) {
  std::string_view keyword;
  if (!scanner.nextDataLine(kComment) || !scanner.token(keyword))
    throw FormatError(scanner.file(), "not an OFF file: it is empty");
  OffVariant variant;
  if (keyword == "OFF") return variant;
  if (keyword == "NOFF") variant.normals = true;
  else if (keyword == "COFF") variant.colors = true;
  else if (keyword == "CNOFF") variant = {true, true};
  else
    scanner.fail("not an OFF file: it starts with '" + std::string(keyword) +
                 "' (expected OFF, NOFF, COFF or CNOFF)");
  return variant;
}

std::vector<std::string> offFieldNames(const OffVariant& variant, std::size_t colorValues) {
  std::vector<std::string> names{"x", "y", "z"};
  if (variant.normals) names.insert(names.end(), {"nx", "ny", "nz"});
  if (colorValues >= 3) names.insert(names.end(), {"red", "green", "blue"});
  if (colorValues == 4) names.emplace_back("alpha");
  return names;
}

ColumnLayout namedLayout(const std::vector<std::string>& names, const std::string& file) {
  std::vector<FieldSpec> fields;
  for (const std::string& name : names) fields.push_back({name, 1, ColumnType::f64, false});
  return layoutColumns(fields, true, file, 0);
}

}  // namespace

PointTable readOff(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  const std::string text = readFileBytes(file);
  TextScanner scanner(text, name);
  const OffVariant variant = offVariant(scanner);
  // The counts "V F E" follow the keyword on its line or on the next.
  if (scanner.atLineEnd() && !scanner.nextDataLine(kComment))
    throw FormatError(name, "the OFF file ends before its vertex and face counts");
  const std::size_t vertexCount = scanner.count("vertex count");
  const std::size_t faceCount = scanner.count("face count");

  const std::size_t fixedValues = variant.normals ? 6 : 3;
  std::size_t colorValues = 0;  // 3 or 4 (r g b [a]), from the first vertex line
  std::optional<TableBuilder> builder;
  std::vector<double> row;
  for (std::size_t i = 0; i < vertexCount; ++i) {
    if (!scanner.nextDataLine(kComment))
      throw FormatError(name, "expected " + std::to_string(vertexCount) +
                                  " vertices, the file ends after " + std::to_string(i));
    row.clear();
    double value = 0;
    while (scanner.number(value)) row.push_back(value);
    if (!builder) {
      if (variant.colors && (row.size() == fixedValues + 3 || row.size() == fixedValues + 4))
        colorValues = row.size() - fixedValues;
      // Each later vertex line has at least 6 characters ("0 0 0\n", the
      // last maybe no newline): a bound on the allocation when the count is
      // larger than the file.
      builder.emplace(namedLayout(offFieldNames(variant, colorValues), name),
                      std::min(vertexCount, (text.size() - scanner.offset() + 1) / 6 + 1));
    }
    if (row.size() != builder->valueCount())
      scanner.fail("vertex line has " + std::to_string(row.size()) + " values, expected " +
                   std::to_string(builder->valueCount()) +
                   (variant.colors ? " (x y z, then r g b or r g b a)" : ""));
    for (std::size_t v = 0; v < row.size(); ++v) builder->set(i, v, row[v]);
  }
  PointTable table = builder ? builder->take(vertexCount)
                             : TableBuilder(namedLayout(offFieldNames(variant, 0), name), 0).take(0);
  // faces: "n i0 ... i(n-1)", maybe followed by a colour
  std::vector<Index> corners;
  for (std::size_t f = 0; f < faceCount; ++f) {
    if (!scanner.nextDataLine(kComment))
      throw FormatError(name, "expected " + std::to_string(faceCount) + " faces, the file ends after " + std::to_string(f));
    const std::size_t size = scanner.count("face size");
    corners.clear();
    for (std::size_t c = 0; c < size; ++c) {
      corners.push_back(static_cast<Index>(std::min<std::size_t>(scanner.count("vertex index"), 0xffffffffu)));
    }
    table.addFace(corners);
  }
  checkFiniteCoordinates(table, file, options);
  return table;
}

std::vector<std::string> probeOffColumns(const std::filesystem::path& file) {
  const FileHead head = readFileHead(file, 4096);
  TextScanner scanner(head.text, file.string());
  const OffVariant variant = offVariant(scanner);
  // Whether COFF colours carry alpha shows only in the vertex lines.
  return namedLayout(offFieldNames(variant, variant.colors ? 3 : 0), file.string()).names();
}

PointTable readObjVertices(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  const std::string text = readFileBytes(file);
  TextScanner scanner(text, name);
  PointTable table;
  std::vector<double> colors;       // r g b per vertex that has them
  std::size_t coloredVertices = 0;  // v lines with r g b
  std::vector<double> normals;
  std::vector<double> row;
  while (scanner.nextDataLine(kComment)) {
    std::string_view keyword;
    scanner.token(keyword);
    const bool isVertex = keyword == "v";
    if (keyword == "f") {
      // "f 1 2 3", "f 1/1 2/2 3/3", "f 1//1 ..."; 1-based, negative = from the end so far
      std::vector<Index> corners;
      for (std::string_view token; scanner.token(token);) {
        const std::string_view index = token.substr(0, token.find('/'));
        long long value = 0;
        const auto [end, error] = std::from_chars(index.data(), index.data() + index.size(), value);
        const long long count = static_cast<long long>(table.positions.size());
        const long long resolved = value < 0 ? count + value : value - 1;
        if (error != std::errc() || end != index.data() + index.size() || value == 0 || resolved < 0 || resolved >= count)
          scanner.fail("bad vertex reference '" + std::string(token) + "' in an 'f' line");
        corners.push_back(static_cast<Index>(resolved));
      }
      if (corners.size() < 3) scanner.fail("an 'f' line needs at least 3 vertices");
      table.addFace(corners);
      continue;
    }
    if (!isVertex && keyword != "vn") continue;
    row.clear();
    double value = 0;
    while (scanner.number(value)) row.push_back(value);
    if (isVertex) {
      // x y z, x y z w (w is a rational weight, not a coordinate) or
      // x y z r g b (the vertex-colour extension of many scanners' OBJ).
      if (row.size() != 3 && row.size() != 4 && row.size() != 6)
        scanner.fail("a 'v' line has " + std::to_string(row.size()) +
                     " values (expected x y z, x y z w or x y z r g b)");
      table.positions.emplace_back(row[0], row[1], row[2]);
      colors.insert(colors.end(), {0.0, 0.0, 0.0});
      if (row.size() == 6) {
        std::copy(row.begin() + 3, row.end(), colors.end() - 3);
        ++coloredVertices;
      }
    } else {
      if (row.size() != 3)
        scanner.fail("a 'vn' line has " + std::to_string(row.size()) + " values (expected 3)");
      normals.insert(normals.end(), row.begin(), row.end());
    }
  }
  const std::size_t vertexCount = table.positions.size();
  if (coloredVertices == vertexCount && vertexCount > 0) {
    table.columns.push_back({"color", 3, ColumnValues(std::move(colors))});
  } else if (coloredVertices > 0) {
    table.warnings.push_back("dropped the vertex colours: only " + std::to_string(coloredVertices) +
                             " of " + std::to_string(vertexCount) + " vertices have them");
  }
  const std::size_t normalCount = normals.size() / 3;
  if (normalCount == vertexCount && vertexCount > 0) {
    table.columns.push_back({"normal", 3, ColumnValues(std::move(normals))});
  } else if (normalCount > 0) {
    // Faces pair v and vn indices (f v//vn); without that pairing a vn list
    // of another length says nothing about which vertex a normal belongs to.
    table.warnings.push_back("ignored " + std::to_string(normalCount) +
                             " vn normals: their number differs from the " +
                             std::to_string(vertexCount) + " vertices");
  }
  checkFiniteCoordinates(table, file, options);
  return table;
}

std::vector<std::string> probeObjColumns(const std::filesystem::path& file) {
  const FileHead head = readFileHead(file);
  TextScanner scanner(head.text, file.string());
  bool colors = false;
  bool normals = false;
  while (scanner.nextDataLine(kComment)) {
    std::string_view keyword;
    scanner.token(keyword);
    if (keyword == "vn") {
      normals = true;
    } else if (keyword == "v") {
      std::size_t values = 0;
      for (std::string_view token; scanner.token(token);) ++values;
      colors = colors || values == 6;
    }
  }
  std::vector<std::string> names;
  if (colors) names.emplace_back("color");
  if (normals) names.emplace_back("normal");
  return names;
}

}  // namespace pcflow
