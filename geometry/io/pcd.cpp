#include "pcflow/geometry/io/pcd.hpp"

#include <liblzf/lzf.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

namespace {

enum class PcdData { ascii, binary, binaryCompressed };

struct PcdField {
  std::string name;
  ScalarType type = ScalarType::float32;
  int count = 1;
  std::size_t bytes() const { return scalarSize(type) * static_cast<std::size_t>(count); }
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t points = 0;
  PcdData data = PcdData::ascii;
  std::size_t fieldsLine = 0;  // for errors about the fields
  std::size_t dataOffset = 0;  // first byte after the DATA line
  std::size_t lineCount = 0;   // lines up to and including DATA

  std::size_t recordBytes() const {
    std::size_t total = 0;
    for (const PcdField& field : fields) total += field.bytes();
    return total;
  }
  std::size_t valuesPerPoint() const {
    std::size_t total = 0;
    for (const PcdField& field : fields) total += static_cast<std::size_t>(field.count);
    return total;
  }
};

std::optional<ScalarType> pcdType(char type, std::size_t size) {
  if (type == 'F') {
    if (size == 4) return ScalarType::float32;
    if (size == 8) return ScalarType::float64;
  } else if (type == 'I' || type == 'U') {
    const bool isSigned = type == 'I';
    if (size == 1) return isSigned ? ScalarType::int8 : ScalarType::uint8;
    if (size == 2) return isSigned ? ScalarType::int16 : ScalarType::uint16;
    if (size == 4) return isSigned ? ScalarType::int32 : ScalarType::uint32;
    if (size == 8) return isSigned ? ScalarType::int64 : ScalarType::uint64;
  }
  return std::nullopt;
}

PcdHeader parseHeader(std::string_view text, const std::string& file) {
  TextScanner scanner(text, file);
  PcdHeader header;
  std::vector<std::string> names;
  std::vector<std::size_t> sizes;
  std::vector<std::string> types;
  std::vector<std::size_t> counts;
  std::size_t sizeLine = 0, typeLine = 0, countLine = 0, pointsLine = 0;
  std::optional<std::size_t> width, height, points;
  bool haveData = false;
  auto restAsCounts = [&](const char* what) {
    std::vector<std::size_t> values;
    while (!scanner.atLineEnd()) values.push_back(scanner.count(what));
    return values;
  };
  while (!haveData && scanner.nextLine()) {
    std::string_view keyword;
    if (!scanner.token(keyword) || keyword.front() == '#') continue;
    if (keyword == "VERSION" || keyword == "VIEWPOINT") {
      // .5, .6, .7 and 0.7 headers differ only in which lines they have;
      // the viewpoint is a sensor pose pcflow does not apply.
      continue;
    } else if (keyword == "FIELDS") {
      std::string_view name;
      while (scanner.token(name)) names.emplace_back(name);
      header.fieldsLine = scanner.lineNumber();
    } else if (keyword == "SIZE") {
      sizes = restAsCounts("SIZE");
      sizeLine = scanner.lineNumber();
    } else if (keyword == "TYPE") {
      std::string_view type;
      while (scanner.token(type)) types.emplace_back(type);
      typeLine = scanner.lineNumber();
    } else if (keyword == "COUNT") {
      counts = restAsCounts("COUNT");
      countLine = scanner.lineNumber();
    } else if (keyword == "WIDTH") {
      width = scanner.count("WIDTH");
    } else if (keyword == "HEIGHT") {
      height = scanner.count("HEIGHT");
    } else if (keyword == "POINTS") {
      points = scanner.count("POINTS");
      pointsLine = scanner.lineNumber();
    } else if (keyword == "DATA") {
      std::string_view data;
      scanner.token(data);
      if (data == "ascii") {
        header.data = PcdData::ascii;
      } else if (data == "binary") {
        header.data = PcdData::binary;
      } else if (data == "binary_compressed") {
        header.data = PcdData::binaryCompressed;
      } else {
        scanner.fail("unknown DATA type '" + std::string(data) +
                     "' (expected ascii, binary or binary_compressed)");
      }
      haveData = true;
    } else {
      scanner.fail("not a PCD header line: '" + std::string(scanner.line()) +
                   "' (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
                   "VIEWPOINT, POINTS or DATA)");
    }
  }
  if (!haveData) throw FormatError(file, "not a PCD file: the header has no DATA line");
  if (names.empty()) throw FormatError(file, "the PCD header has no FIELDS line");
  auto requireOnePerField = [&](std::size_t listed, const char* what, std::size_t line) {
    if (listed != names.size())
      throw FormatError(file, std::string(what) + " lists " + std::to_string(listed) +
                                  " entries for " + std::to_string(names.size()) + " fields",
                        line);
  };
  requireOnePerField(sizes.size(), "SIZE", sizeLine);
  requireOnePerField(types.size(), "TYPE", typeLine);
  if (counts.empty()) counts.assign(names.size(), 1);  // COUNT is optional (.5 headers)
  requireOnePerField(counts.size(), "COUNT", countLine);
  for (std::size_t f = 0; f < names.size(); ++f) {
    const std::optional<ScalarType> type =
        types[f].size() == 1 ? pcdType(types[f][0], sizes[f]) : std::nullopt;
    if (!type)
      throw FormatError(file, "field '" + names[f] + "': TYPE " + types[f] + " with SIZE " +
                                  std::to_string(sizes[f]) +
                                  " is not supported (F takes SIZE 4 or 8; I and U take 1, 2, 4 or 8)",
                        typeLine);
    if (counts[f] < 1 || counts[f] > 1u << 20)
      throw FormatError(file, "field '" + names[f] + "' has COUNT " + std::to_string(counts[f]),
                        countLine);
    header.fields.push_back({names[f], *type, static_cast<int>(counts[f])});
  }
  if (width && points && *width * height.value_or(1) != *points)
    throw FormatError(file, "POINTS " + std::to_string(*points) + " differs from WIDTH x HEIGHT = " +
                                std::to_string(*width) + " x " + std::to_string(height.value_or(1)),
                      pointsLine);
  if (!points && !width) throw FormatError(file, "the PCD header has neither POINTS nor WIDTH");
  header.points = points ? *points : *width * height.value_or(1);
  header.dataOffset = scanner.offset();
  header.lineCount = scanner.lineNumber();
  return header;
}

ColumnLayout pcdLayout(const PcdHeader& header, const std::string& file) {
  std::vector<FieldSpec> fields;
  for (const PcdField& field : header.fields) {
    // `_` marks padding. `rgb`/`rgba` need no special case: they stay one
    // scalar column holding the packed value as stored (a float whose bytes
    // are b, g, r, a, or a uint), which a colour node can unpack.
    fields.push_back({field.name, field.count, columnTypeFor(field.type), field.name == "_"});
  }
  return layoutColumns(fields, true, file, header.fieldsLine);
}

std::string truncatedMessage(std::size_t expected, std::size_t complete) {
  return "expected " + std::to_string(expected) + " points, data ends after " +
         std::to_string(complete);
}

void readAscii(std::string_view text, const PcdHeader& header, TableBuilder& builder,
               const std::string& file) {
  TextScanner scanner(text, file, header.dataOffset, header.lineCount);
  const std::size_t values = builder.valueCount();
  for (std::size_t i = 0; i < header.points; ++i) {
    if (!scanner.nextDataLine()) throw FormatError(file, truncatedMessage(header.points, i));
    for (std::size_t v = 0; v < values; ++v) {
      double value = 0;
      if (!scanner.number(value))
        scanner.fail("too few values: the FIELDS line (line " + std::to_string(header.fieldsLine) +
                     ") declares " + std::to_string(values) + " per point");
      builder.setFromText(i, v, value, scanner);
    }
    if (!scanner.atLineEnd())
      scanner.fail("more values than the FIELDS line (line " + std::to_string(header.fieldsLine) +
                   ") declares");
  }
  if (scanner.nextDataLine())
    scanner.fail("data after the last point (POINTS is " + std::to_string(header.points) + ")");
}

// Point-major records: every field of point 0, then of point 1, ...
void readBinary(const char* data, const PcdHeader& header, TableBuilder& builder) {
  const bool swapBytes = std::endian::native != std::endian::little;  // PCD is little-endian
  const std::size_t record = header.recordBytes();
  for (std::size_t i = 0; i < header.points; ++i) {
    const char* cursor = data + i * record;
    std::size_t v = 0;
    for (const PcdField& field : header.fields) {
      const std::size_t size = scalarSize(field.type);
      for (int c = 0; c < field.count; ++c, ++v, cursor += size)
        builder.set(i, v, loadScalar(field.type, cursor, swapBytes));
    }
  }
}

// Field-major blocks, as binary_compressed stores them after decompression:
// all values of field 0, then of field 1, ...
void readFieldMajor(const char* data, const PcdHeader& header, TableBuilder& builder) {
  const bool swapBytes = std::endian::native != std::endian::little;
  std::size_t blockStart = 0;
  std::size_t v = 0;
  for (const PcdField& field : header.fields) {
    const std::size_t size = scalarSize(field.type);
    const std::size_t stride = field.bytes();
    for (int c = 0; c < field.count; ++c, ++v) {
      const char* cursor = data + blockStart + static_cast<std::size_t>(c) * size;
      for (std::size_t i = 0; i < header.points; ++i, cursor += stride)
        builder.set(i, v, loadScalar(field.type, cursor, swapBytes));
    }
    blockStart += header.points * stride;
  }
}

std::uint32_t loadUint32(const char* bytes) {
  return static_cast<std::uint32_t>(loadScalar(ScalarType::uint32, bytes,
                                               std::endian::native != std::endian::little));
}

}  // namespace

PointTable readPcd(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  const std::string bytes = readFileBytes(file);
  const PcdHeader header = parseHeader(bytes, name);
  ColumnLayout layout = pcdLayout(header, name);
  const char* data = bytes.data() + header.dataOffset;
  const std::size_t dataBytes = bytes.size() - header.dataOffset;
  const std::size_t record = header.recordBytes();
  PointTable table;

  switch (header.data) {
    case PcdData::ascii: {
      // A line of k values has at least 2k - 1 characters plus its newline;
      // the bound keeps a lying POINTS from allocating more than the file holds.
      const std::size_t bound = (dataBytes + 1) / (2 * header.valuesPerPoint());
      TableBuilder builder(std::move(layout), std::min(header.points, bound));
      readAscii(bytes, header, builder, name);
      table = builder.take(header.points);
      break;
    }
    case PcdData::binary: {
      if (dataBytes / record < header.points)
        throw FormatError(name, truncatedMessage(header.points, dataBytes / record));
      TableBuilder builder(std::move(layout), header.points);
      readBinary(data, header, builder);
      table = builder.take(header.points);
      break;
    }
    case PcdData::binaryCompressed: {
      // uint32 compressed size, uint32 uncompressed size, then the LZF stream.
      if (dataBytes < 8)
        throw FormatError(name, "binary_compressed data ends before its two size fields");
      const std::uint32_t compressedSize = loadUint32(data);
      const std::uint32_t uncompressedSize = loadUint32(data + 4);
      if (compressedSize > dataBytes - 8)
        throw FormatError(name, "compressed data is " + std::to_string(compressedSize) +
                                    " bytes but the file has " + std::to_string(dataBytes - 8) +
                                    " after the size fields (truncated)");
      const std::size_t expected = header.points * record;
      if (uncompressedSize != expected)
        throw FormatError(name, "uncompressed size " + std::to_string(uncompressedSize) +
                                    " differs from POINTS x record size = " +
                                    std::to_string(header.points) + " x " +
                                    std::to_string(record));
      std::vector<char> decompressed(expected);
      if (expected > 0) {
        errno = 0;
        const unsigned int produced =
            lzf_decompress(data + 8, compressedSize, decompressed.data(), uncompressedSize);
        if (produced != uncompressedSize)
          throw FormatError(name, "LZF decompression failed (" +
                                      std::string(errno == E2BIG    ? "output larger than declared"
                                                  : errno == EINVAL ? "corrupt stream"
                                                                    : "output shorter than declared") +
                                      ")");
      }
      TableBuilder builder(std::move(layout), header.points);
      readFieldMajor(decompressed.data(), header, builder);
      table = builder.take(header.points);
      break;
    }
  }
  checkFiniteCoordinates(table, file, options);
  return table;
}

std::vector<std::string> probePcdColumns(const std::filesystem::path& file) {
  const FileHead head = readFileHead(file);
  std::optional<PcdHeader> header;
  try {
    header = parseHeader(head.text, file.string());
  } catch (const FormatError&) {
    if (head.complete) throw;
    header = parseHeader(readFileBytes(file), file.string());
  }
  return pcdLayout(*header, file.string()).names();
}

}  // namespace pcflow
