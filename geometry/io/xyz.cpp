#include "pcflow/geometry/io/xyz.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string_view>
#include <utility>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/write_points.hpp"

namespace pcflow {

namespace {

constexpr char kComment = '#';

std::vector<FieldSpec> namedFields(const std::vector<std::string>& names) {
  std::vector<FieldSpec> fields;
  fields.reserve(names.size());
  for (const std::string& name : names) fields.push_back({name, 1, ColumnType::f64, false});
  return fields;
}

// The layout of rows of `width` values: options.columns, else the two
// conventional layouts.
ColumnLayout xyzLayout(std::size_t width, const ReadOptions& options, const std::string& file,
                       std::size_t line) {
  if (!options.columns.empty()) return layoutColumns(namedFields(options.columns), true, file, line);
  if (width == 3) return layoutColumns(namedFields({"x", "y", "z"}), true, file, line);
  if (width == 6)
    return layoutColumns(namedFields({"x", "y", "z", "nx", "ny", "nz"}), true, file, line);
  throw FormatError(file,
                    std::to_string(width) +
                        " values per row: without a 'columns' option a text point file needs "
                        "3 (x y z) or 6 (x y z nx ny nz)",
                    line);
}

// Rows of numbers, one per data line.
class RowReader {
 public:
  RowReader(std::string_view text, const std::string& file) : text_(text), scanner_(text, file) {
    scanner_.setCommaSeparates(true);
  }
  bool next() {
    if (!scanner_.nextDataLine(kComment)) return false;
    row_.clear();
    double value = 0;
    while (scanner_.number(value)) row_.push_back(value);
    return true;
  }
  // The .pts convention: a first row holding only the point count.
  bool isCountRow() const {
    return row_.size() == 1 && row_[0] >= 0 && row_[0] == std::floor(row_[0]);
  }
  const std::vector<double>& row() const { return row_; }
  TextScanner& scanner() { return scanner_; }
  // At least the number of rows left, the current one included: one per
  // newline after it, plus a last line without one.
  std::size_t rowBound() const {
    return 2 + static_cast<std::size_t>(std::count(
                   text_.begin() + static_cast<std::ptrdiff_t>(scanner_.offset()), text_.end(), '\n'));
  }
  // Stores the current row and every following one into `builder`; each row
  // must have as many values as the current one. Returns the row count.
  std::size_t readAll(TableBuilder& builder) {
    const std::size_t width = row_.size();
    const std::size_t firstLine = scanner_.lineNumber();
    std::size_t rows = 0;
    do {
      if (row_.size() != width)
        scanner_.fail("the row has " + std::to_string(row_.size()) + " values, the first row (line " +
                      std::to_string(firstLine) + ") has " + std::to_string(width));
      for (std::size_t c = 0; c < width; ++c) builder.set(rows, c, row_[c]);
      ++rows;
    } while (next());
    return rows;
  }

 private:
  std::string_view text_;
  TextScanner scanner_;
  std::vector<double> row_;
};

}  // namespace

PointTable readXyz(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  const std::string text = readFileBytes(file);
  RowReader reader(text, name);
  bool haveRow = reader.next();
  std::optional<std::size_t> declaredCount;
  if (haveRow && reader.isCountRow() && options.columns.size() != 1) {
    declaredCount = static_cast<std::size_t>(reader.row()[0]);
    haveRow = reader.next();
  }
  PointTable table;
  if (!haveRow) {
    table = TableBuilder(xyzLayout(3, options, name, 0), 0).take(0);
  } else {
    const std::size_t width = reader.row().size();
    if (!options.columns.empty() && width != options.columns.size())
      reader.scanner().fail("the row has " + std::to_string(width) +
                            " values but the 'columns' option names " +
                            std::to_string(options.columns.size()));
    TableBuilder builder(xyzLayout(width, options, name, reader.scanner().lineNumber()),
                         reader.rowBound());
    const std::size_t rows = reader.readAll(builder);
    table = builder.take(rows);
  }
  if (declaredCount && *declaredCount != table.positions.size())
    table.warnings.push_back("the count line says " + std::to_string(*declaredCount) +
                             " points, the file has " + std::to_string(table.positions.size()));
  checkFiniteCoordinates(table, file, options);
  return table;
}

std::vector<std::string> probeXyzColumns(const std::filesystem::path& file,
                                         const ReadOptions& options) {
  const std::string name = file.string();
  if (!options.columns.empty()) return xyzLayout(0, options, name, 0).names();
  auto probe = [&](std::string_view text) -> std::optional<std::vector<std::string>> {
    RowReader reader(text, name);
    bool haveRow = reader.next();
    if (haveRow && reader.isCountRow()) haveRow = reader.next();
    if (!haveRow) return std::nullopt;
    return xyzLayout(reader.row().size(), options, name, reader.scanner().lineNumber()).names();
  };
  const FileHead head = readFileHead(file);
  std::optional<std::vector<std::string>> names = probe(head.text);
  if (!names && !head.complete) names = probe(readFileBytes(file));
  return names ? *names : std::vector<std::string>{};
}

void writeXyz(const PointsView& points, std::ostream& out, const std::string& outputName,
              const ProgressFn& progress) {
  const std::size_t pointCount = points.positions.size();
  const ColumnView* normal = nullptr;
  for (const ColumnView& column : points.columns)
    if (column.name == "normal" && column.width == 3) normal = &column;
  if (normal && normal->rows != pointCount)
    throw FormatError(outputName, "column 'normal' has " + std::to_string(normal->rows) + " rows for " +
                                      std::to_string(pointCount) + " points");
  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  std::string buffer;
  std::size_t reported = 0;
  for (std::size_t i = 0; i < pointCount; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis > 0) buffer += ' ';
      appendDecimal(buffer, points.positions[i][axis]);
    }
    if (normal) {
      for (std::size_t c = 0; c < 3; ++c) {
        buffer += ' ';
        appendColumnValue(buffer, *normal, i, static_cast<int>(c));
      }
    }
    buffer += '\n';
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
      if (progress) progress(i + 1 - std::exchange(reported, i + 1));
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  if (!out) throw FormatError(outputName, "writing the XYZ data failed");
  if (progress) progress(pointCount - reported);
}

std::vector<ColumnData> readColumnsText(const std::filesystem::path& file,
                                        const std::vector<std::string>& names) {
  const std::string name = file.string();
  if (names.empty()) throw FormatError(name, "readColumnsText needs the column names");
  ColumnLayout layout = layoutColumns(namedFields(names), false, name, 0);
  const std::string text = readFileBytes(file);
  RowReader reader(text, name);
  if (!reader.next()) return TableBuilder(std::move(layout), 0).take(0).columns;
  if (reader.row().size() != names.size())
    reader.scanner().fail("the row has " + std::to_string(reader.row().size()) + " values, " +
                          std::to_string(names.size()) + " column names were given");
  TableBuilder builder(std::move(layout), reader.rowBound());
  const std::size_t rows = reader.readAll(builder);
  return builder.take(rows).columns;
}

}  // namespace pcflow
