#include "pcflow/geometry/io/ply.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <unordered_set>
#include <ostream>
#include <string_view>
#include <utility>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/write_points.hpp"

namespace pcflow {

namespace {

enum class PlyFormat { ascii, binaryLittleEndian, binaryBigEndian };

struct TypeName {
  std::string_view name;
  ScalarType type;
};
// The original names and the sized aliases of PLY 1.0 (as rply and
// tinyply accept them).
constexpr std::array<TypeName, 16> kTypeNames{{
    {"char", ScalarType::int8},       {"uchar", ScalarType::uint8},
    {"short", ScalarType::int16},     {"ushort", ScalarType::uint16},
    {"int", ScalarType::int32},       {"uint", ScalarType::uint32},
    {"float", ScalarType::float32},   {"double", ScalarType::float64},
    {"int8", ScalarType::int8},       {"uint8", ScalarType::uint8},
    {"int16", ScalarType::int16},     {"uint16", ScalarType::uint16},
    {"int32", ScalarType::int32},     {"uint32", ScalarType::uint32},
    {"float32", ScalarType::float32}, {"float64", ScalarType::float64},
}};

struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::float32;  // the item type, for a list
  bool isList = false;
  ScalarType countType = ScalarType::uint8;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t line = 0;  // header line of its `element` keyword
  std::vector<PlyProperty> properties;

  bool hasLists() const {
    return std::any_of(properties.begin(), properties.end(),
                       [](const PlyProperty& p) { return p.isList; });
  }
  // Bytes of one binary record without list items: the exact size when
  // there are no lists, a lower bound otherwise.
  std::size_t minBinarySize() const {
    std::size_t size = 0;
    for (const PlyProperty& p : properties) size += scalarSize(p.isList ? p.countType : p.type);
    return size;
  }
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;  // first byte after the end_header line
  std::size_t lineCount = 0;   // lines up to and including end_header
};

ScalarType typeNamed(TextScanner& scanner, std::string_view name) {
  for (const TypeName& entry : kTypeNames)
    if (entry.name == name) return entry.type;
  std::string valid;
  for (const TypeName& entry : kTypeNames) valid += (valid.empty() ? "" : " ") + std::string(entry.name);
  scanner.fail("unknown property type '" + std::string(name) + "' (valid types: " + valid + ")");
}

PlyHeader parseHeader(std::string_view text, const std::string& file) {
  TextScanner scanner(text, file);
  if (!scanner.nextLine() || scanner.line() != "ply")
    throw FormatError(file, "not a PLY file: the first line is not 'ply'", 1);
  PlyHeader header;
  bool haveFormat = false;
  std::unordered_set<std::string> propertyNames;  // of the current element
  for (;;) {
    if (!scanner.nextLine())
      throw FormatError(file, "the header has no 'end_header' line", scanner.lineNumber());
    std::string_view keyword;
    if (!scanner.token(keyword)) continue;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string_view format;
      std::string_view version;
      scanner.token(format);
      if (format == "ascii") {
        header.format = PlyFormat::ascii;
      } else if (format == "binary_little_endian") {
        header.format = PlyFormat::binaryLittleEndian;
      } else if (format == "binary_big_endian") {
        header.format = PlyFormat::binaryBigEndian;
      } else {
        scanner.fail("unknown format '" + std::string(format) +
                     "' (expected ascii, binary_little_endian or binary_big_endian)");
      }
      double versionNumber = 0;
      if (!scanner.token(version) || !parseNumber(version, versionNumber) || versionNumber != 1.0)
        scanner.fail("unsupported PLY version '" + std::string(version) + "' (expected 1.0)");
      haveFormat = true;
    } else if (keyword == "element") {
      std::string_view name;
      if (!scanner.token(name)) scanner.fail("element without a name");
      const std::size_t count = scanner.count("element count");
      if (!scanner.atLineEnd()) scanner.fail("unexpected text after the element count");
      header.elements.push_back({std::string(name), count, scanner.lineNumber(), {}});
      propertyNames.clear();
    } else if (keyword == "property") {
      if (header.elements.empty()) scanner.fail("property before any element");
      PlyProperty property;
      std::string_view typeName;
      if (!scanner.token(typeName)) scanner.fail("property without a type");
      if (typeName == "list") {
        std::string_view countName;
        std::string_view itemName;
        if (!scanner.token(countName) || !scanner.token(itemName))
          scanner.fail("list property needs a count type and an item type");
        property.isList = true;
        property.countType = typeNamed(scanner, countName);
        property.type = typeNamed(scanner, itemName);
        if (!isIntegerType(property.countType))
          scanner.fail("list count type '" + std::string(countName) + "' is not an integer type");
      } else {
        property.type = typeNamed(scanner, typeName);
      }
      std::string_view name;
      if (!scanner.token(name)) scanner.fail("property without a name");
      if (!scanner.atLineEnd()) scanner.fail("unexpected text after property '" + std::string(name) + "'");
      property.name = name;
      PlyElement& element = header.elements.back();
      if (!propertyNames.insert(property.name).second)  // a set: a linear search made 80,000 properties quadratic
        scanner.fail("property '" + property.name + "' is declared twice in element '" + element.name + "'");
      element.properties.push_back(std::move(property));
    } else {
      scanner.fail("unknown header line '" + std::string(scanner.line()) + "'");
    }
  }
  if (!haveFormat) throw FormatError(file, "the header has no 'format' line", 2);
  header.dataOffset = scanner.offset();
  header.lineCount = scanner.lineNumber();
  return header;
}

const PlyElement& vertexElement(const PlyHeader& header, const std::string& file) {
  for (const PlyElement& element : header.elements)
    if (element.name == "vertex") return element;
  throw FormatError(file, "the header declares no 'vertex' element");
}

ColumnLayout vertexLayout(const PlyElement& vertex, const std::string& file,
                          std::vector<std::string>* warnings) {
  std::vector<FieldSpec> fields;
  for (const PlyProperty& property : vertex.properties) {
    fields.push_back({property.name, 1, columnTypeFor(property.type), property.isList});
    if (property.isList && warnings)
      warnings->push_back("skipped the list property '" + property.name +
                          "' of the vertex element");
  }
  return layoutColumns(fields, true, file, vertex.line);
}

std::string truncatedMessage(const PlyElement& element, std::size_t complete) {
  const std::string noun = element.name == "vertex" ? "vertices" : "'" + element.name + "' elements";
  return "expected " + std::to_string(element.count) + " " + noun + ", data ends after " +
         std::to_string(complete);
}

// The number of items a list count gives, or a failure at the scanner's line.
std::size_t listLength(double count, TextScanner& scanner) {
  if (!(count >= 0) || count != std::floor(count) || count > 1e9)
    scanner.fail("bad list count '" + std::to_string(count) + "'");
  return static_cast<std::size_t>(count);
}

// The face element's corner list: `vertex_indices` (or the older `vertex_index`).
bool isFaceCorners(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && property.isList && (property.name == "vertex_indices" || property.name == "vertex_index");
}

Index cornerIndex(double value, const std::string& file, std::size_t face) {
  if (!(value >= 0) || value != std::floor(value) || value > 4e9)
    throw FormatError(file, "face " + std::to_string(face) + " has a bad vertex index " + std::to_string(value));
  return static_cast<Index>(value);
}

void readAscii(std::string_view text, const PlyHeader& header, const PlyElement& vertex,
               TableBuilder& builder, PointTable& faces, const std::string& file) {
  TextScanner scanner(text, file, header.dataOffset, header.lineCount);
  std::vector<Index> corners;
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) continue;  // its records are empty lines
    const bool isVertex = &element == &vertex;
    auto tooFew = [&] {
      scanner.fail("too few values for element '" + element.name + "' (declared at line " +
                   std::to_string(element.line) + ")");
    };
    for (std::size_t i = 0; i < element.count; ++i) {
      if (!scanner.nextDataLine()) throw FormatError(file, truncatedMessage(element, i));
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        double value = 0;
        if (!scanner.number(value)) tooFew();
        if (element.properties[p].isList) {
          const std::size_t length = listLength(value, scanner);
          const bool keep = isFaceCorners(element, element.properties[p]);
          corners.clear();
          for (std::size_t item = 0; item < length; ++item) {
            if (!scanner.number(value)) tooFew();
            if (keep) corners.push_back(cornerIndex(value, file, i));
          }
          if (keep) faces.addFace(corners);
        } else if (isVertex) {
          builder.setFromText(i, p, value, scanner);
        }
      }
      if (!scanner.atLineEnd())
        scanner.fail("more values than element '" + element.name + "' declares (line " +
                     std::to_string(element.line) + ")");
    }
  }
  if (scanner.nextDataLine()) {
    std::string declared;
    for (const PlyElement& element : header.elements)
      declared += (declared.empty() ? "" : ", ") + std::to_string(element.count) + " " + element.name;
    scanner.fail("data after the last element (the header declares " + declared + ")");
  }
}

void readBinary(std::string_view text, const PlyHeader& header, const PlyElement& vertex,
                TableBuilder& builder, PointTable& faces, const std::string& file,
                std::vector<std::string>& warnings) {
  std::vector<Index> corners;
  const bool fileLittle = header.format == PlyFormat::binaryLittleEndian;
  const bool swapBytes = fileLittle != (std::endian::native == std::endian::little);
  const char* cursor = text.data() + header.dataOffset;
  const char* const end = text.data() + text.size();
  auto left = [&] { return static_cast<std::size_t>(end - cursor); };

  for (const PlyElement& element : header.elements) {
    const bool isVertex = &element == &vertex;
    if (!element.hasLists()) {
      const std::size_t recordSize = element.minBinarySize();
      if (recordSize == 0) continue;
      const std::size_t complete = left() / recordSize;
      if (complete < element.count) throw FormatError(file, truncatedMessage(element, complete));
      if (!isVertex) {
        cursor += element.count * recordSize;
        continue;
      }
      for (std::size_t i = 0; i < element.count; ++i) {
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const ScalarType type = element.properties[p].type;
          builder.set(i, p, loadScalar(type, cursor, swapBytes));
          cursor += scalarSize(type);
        }
      }
      continue;
    }
    for (std::size_t i = 0; i < element.count; ++i) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.isList) {
          const std::size_t countSize = scalarSize(property.countType);
          if (left() < countSize) throw FormatError(file, truncatedMessage(element, i));
          const double count = loadScalar(property.countType, cursor, swapBytes);
          cursor += countSize;
          if (count < 0)
            throw FormatError(file, "negative list length in '" + element.name + "' record " +
                                        std::to_string(i));
          const std::size_t bytes = static_cast<std::size_t>(count) * scalarSize(property.type);
          if (left() < bytes) throw FormatError(file, truncatedMessage(element, i));
          if (isFaceCorners(element, property)) {
            corners.clear();
            for (std::size_t item = 0; item < static_cast<std::size_t>(count); ++item)
              corners.push_back(cornerIndex(loadScalar(property.type, cursor + item * scalarSize(property.type), swapBytes),
                                            file, i));
            faces.addFace(corners);
          }
          cursor += bytes;
        } else {
          const std::size_t size = scalarSize(property.type);
          if (left() < size) throw FormatError(file, truncatedMessage(element, i));
          if (isVertex) builder.set(i, p, loadScalar(property.type, cursor, swapBytes));
          cursor += size;
        }
      }
    }
  }
  if (cursor != end)
    warnings.push_back("ignored " + std::to_string(left()) + " bytes after the last element");
}

// An upper bound on the vertices the data can hold, so that a header
// declaring far more than the file has fails as truncated instead of
// allocating for the declared count.
std::size_t vertexCapacity(const PlyHeader& header, const PlyElement& vertex, std::size_t bytes) {
  const std::size_t dataBytes = bytes - std::min(bytes, header.dataOffset);
  std::size_t bound = 0;
  if (header.format == PlyFormat::ascii) {
    // A line of k values has at least 2k - 1 characters (k one-character
    // values, k - 1 separators) plus its newline, the last line maybe none.
    bound = (dataBytes + 1) / (2 * vertex.properties.size());
  } else {
    bound = dataBytes / vertex.minBinarySize();
  }
  return std::min(vertex.count, bound);
}

PlyHeader parseHeaderOf(const std::filesystem::path& file) {
  const FileHead head = readFileHead(file);
  try {
    return parseHeader(head.text, file.string());
  } catch (const FormatError&) {
    if (head.complete) throw;
  }
  return parseHeader(readFileBytes(file), file.string());
}

struct OutProperty {
  std::string name;
  int column = -1;  // -1: positions
  int component = 0;
  ColumnType type = ColumnType::f64;
};

// The PLY scalar type that stores a column type as it is.
const char* plyTypeName(ColumnType type) {
  switch (type) {
    case ColumnType::u8: return "uchar";
    case ColumnType::i32: return "int";
    case ColumnType::f32: return "float";
    case ColumnType::f64: break;
  }
  return "double";
}

std::vector<OutProperty> outProperties(const PointsView& points, const std::string& outputName) {
  const std::size_t pointCount = points.positions.size();
  std::vector<OutProperty> properties{{"x", -1, 0}, {"y", -1, 1}, {"z", -1, 2}};
  for (std::size_t c = 0; c < points.columns.size(); ++c) {
    const ColumnView& column = points.columns[c];
    const std::string name(column.name);
    if (column.width < 1 || column.rows != pointCount)
      throw FormatError(outputName, "column '" + name + "' has " + std::to_string(column.rows) + " rows for " +
                                        std::to_string(pointCount) + " points");
    if (name.empty() ||
        std::any_of(name.begin(), name.end(), [](unsigned char ch) { return ch <= ' ' || ch == 127; }))
      throw FormatError(outputName, "column name '" + name + "' cannot be a PLY property name (empty or has blanks)");
    std::vector<std::string> names;
    if (column.width == 3 && name == "normal") {
      names = {"nx", "ny", "nz"};
    } else if (column.width == 3 && name == "color") {
      names = {"red", "green", "blue"};
    } else if (column.width == 3) {
      names = {name + "_x", name + "_y", name + "_z"};
    } else if (column.width == 1) {
      names = {name};
    } else {
      for (int k = 0; k < column.width; ++k) names.push_back(name + "_" + std::to_string(k));
    }
    for (std::size_t k = 0; k < names.size(); ++k)
      properties.push_back({names[k], static_cast<int>(c), static_cast<int>(k), column.type});
  }
  std::unordered_set<std::string> written;
  for (const OutProperty& property : properties)
    if (!written.insert(property.name).second)
      throw FormatError(outputName, "two columns would both write the PLY property '" + property.name + "'");
  return properties;
}

template <class T>
void appendLittleEndian(std::string& out, T value) {
  std::array<char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

}  // namespace

PointTable readPly(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  const std::string bytes = readFileBytes(file);
  const PlyHeader header = parseHeader(bytes, name);
  const PlyElement& vertex = vertexElement(header, name);
  std::vector<std::string> warnings;
  // The layout first: it rejects a vertex element without x, y and z, which
  // vertexCapacity relies on.
  ColumnLayout layout = vertexLayout(vertex, name, &warnings);
  TableBuilder builder(std::move(layout), vertexCapacity(header, vertex, bytes.size()));
  PointTable faces;
  if (header.format == PlyFormat::ascii)
    readAscii(bytes, header, vertex, builder, faces, name);
  else
    readBinary(bytes, header, vertex, builder, faces, name, warnings);
  PointTable table = builder.take(vertex.count);
  table.warnings = std::move(warnings);
  table.faceOffsets = std::move(faces.faceOffsets);
  table.faceIndices = std::move(faces.faceIndices);
  checkFiniteCoordinates(table, file, options);
  return table;
}

std::vector<std::string> probePlyColumns(const std::filesystem::path& file) {
  const PlyHeader header = parseHeaderOf(file);
  return vertexLayout(vertexElement(header, file.string()), file.string(), nullptr).names();
}

void writePly(const PointsView& points, std::ostream& out, PlyEncoding encoding,
              const std::string& outputName, const ProgressFn& progress) {
  const std::vector<OutProperty> properties = outProperties(points, outputName);
  const std::size_t pointCount = points.positions.size();
  std::string buffer = "ply\nformat ";
  buffer += encoding == PlyEncoding::ascii ? "ascii" : "binary_little_endian";
  buffer += " 1.0\ncomment written by pcflow\nelement vertex " + std::to_string(pointCount) + "\n";
  for (const OutProperty& property : properties)
    buffer += std::string("property ") + plyTypeName(property.type) + " " + property.name + "\n";
  if (!points.triangles.empty())
    buffer += "element face " + std::to_string(points.triangles.size()) + "\nproperty list uchar int vertex_indices\n";
  buffer += "end_header\n";

  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  std::size_t reported = 0;
  for (std::size_t i = 0; i < pointCount; ++i) {
    for (std::size_t p = 0; p < properties.size(); ++p) {
      const OutProperty& property = properties[p];
      if (encoding == PlyEncoding::ascii && p > 0) buffer += ' ';
      if (property.column < 0) {
        const double value = points.positions[i][property.component];
        encoding == PlyEncoding::ascii ? appendDecimal(buffer, value) : appendLittleEndian(buffer, value);
        continue;
      }
      const ColumnView& column = points.columns[static_cast<std::size_t>(property.column)];
      const std::size_t at = i * static_cast<std::size_t>(column.width) + static_cast<std::size_t>(property.component);
      if (encoding == PlyEncoding::ascii) {
        appendColumnValue(buffer, column, i, property.component);
        continue;
      }
      switch (column.type) {
        case ColumnType::u8: appendLittleEndian(buffer, static_cast<const std::uint8_t*>(column.data)[at]); break;
        case ColumnType::i32: appendLittleEndian(buffer, static_cast<const std::int32_t*>(column.data)[at]); break;
        case ColumnType::f32: appendLittleEndian(buffer, static_cast<const float*>(column.data)[at]); break;
        case ColumnType::f64: appendLittleEndian(buffer, static_cast<const double*>(column.data)[at]); break;
      }
    }
    if (encoding == PlyEncoding::ascii) buffer += '\n';
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
      if (progress) progress(i + 1 - std::exchange(reported, i + 1));
    }
  }
  for (const auto& triangle : points.triangles) {
    if (encoding == PlyEncoding::ascii) {
      buffer += "3 " + std::to_string(triangle[0]) + " " + std::to_string(triangle[1]) + " " +
                std::to_string(triangle[2]) + "\n";
    } else {
      appendLittleEndian(buffer, std::uint8_t{3});
      for (const Index corner : triangle) appendLittleEndian(buffer, static_cast<std::int32_t>(corner));
    }
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  if (!out) throw FormatError(outputName, "writing the PLY data failed");
  if (progress) progress(pointCount - reported);
}

}  // namespace pcflow
