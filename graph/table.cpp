#include "pcflow/graph/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace pcflow {

Table& Table::addRow(std::vector<Cell> row) {
  if (row.size() != header_.size())
    throw std::invalid_argument("table row has " + std::to_string(row.size()) + " cells; the header has " +
                                std::to_string(header_.size()));
  rows_.push_back(std::move(row));
  return *this;
}

std::size_t Table::columnIndex(const std::string& name) const {
  auto found = std::find(header_.begin(), header_.end(), name);
  if (found == header_.end()) throw std::invalid_argument("table has no column '" + name + "'");
  return static_cast<std::size_t>(found - header_.begin());
}

const Cell& Table::at(std::size_t row, const std::string& column) const {
  return rows_.at(row).at(columnIndex(column));
}

double Table::number(std::size_t row, const std::string& column) const {
  const Cell& cell = at(row, column);
  if (const double* value = std::get_if<double>(&cell)) return *value;
  throw std::invalid_argument("table cell '" + column + "' of row " + std::to_string(row) +
                              " is text, not a number");
}

TableFormat parseTableFormat(const std::string& name) {
  if (name == "markdown") return TableFormat::markdown;
  if (name == "csv") return TableFormat::csv;
  if (name == "json") return TableFormat::json;
  throw std::invalid_argument("unknown table format '" + name + "' (markdown, csv, json)");
}

// Numbers in full precision, integers without a decimal point.
static std::string exactNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Six significant digits: what a person reads in a report.
static std::string readableNumber(double value) {
  if (!std::isfinite(value) || (value == std::floor(value) && std::abs(value) < 1e15))
    return exactNumber(value);
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// A cell's text inside a Markdown table row: '|' escaped, line breaks as spaces.
static std::string markdownText(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return out;
}

static std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

static nlohmann::json cellJson(const Cell& cell) {
  if (const double* value = std::get_if<double>(&cell)) {
    if (std::isfinite(*value)) return *value;
    return exactNumber(*value);  // JSON has no NaN / inf
  }
  return std::get<std::string>(cell);
}

std::string formatTable(const Table& table, TableFormat format) {
  std::ostringstream out;
  switch (format) {
    case TableFormat::markdown: {
      std::vector<std::vector<std::string>> cells;
      std::vector<std::size_t> widths;
      for (const auto& name : table.header()) widths.push_back(std::max<std::size_t>(name.size(), 3));
      for (const auto& row : table.rows()) {
        auto& texts = cells.emplace_back();
        for (std::size_t c = 0; c < row.size(); ++c) {
          const double* number = std::get_if<double>(&row[c]);
          texts.push_back(number ? readableNumber(*number) : markdownText(std::get<std::string>(row[c])));
          widths[c] = std::max(widths[c], texts.back().size());
        }
      }
      auto line = [&](const std::vector<std::string>& texts) {
        out << '|';
        for (std::size_t c = 0; c < texts.size(); ++c)
          out << ' ' << texts[c] << std::string(widths[c] - texts[c].size(), ' ') << " |";
        out << '\n';
      };
      line(table.header());
      out << '|';
      for (std::size_t width : widths) out << std::string(width + 2, '-') << '|';
      out << '\n';
      for (const auto& texts : cells) line(texts);
      break;
    }
    case TableFormat::csv: {
      for (std::size_t c = 0; c < table.header().size(); ++c)
        out << (c ? "," : "") << csvField(table.header()[c]);
      out << '\n';
      for (const auto& row : table.rows()) {
        for (std::size_t c = 0; c < row.size(); ++c) {
          const double* number = std::get_if<double>(&row[c]);
          out << (c ? "," : "") << (number ? exactNumber(*number) : csvField(std::get<std::string>(row[c])));
        }
        out << '\n';
      }
      break;
    }
    case TableFormat::json: {
      // ordered: records keep the header's column order
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const auto& row : table.rows()) {
        nlohmann::ordered_json record = nlohmann::ordered_json::object();
        for (std::size_t c = 0; c < row.size(); ++c) record[table.header()[c]] = cellJson(row[c]);
        rows.push_back(std::move(record));
      }
      nlohmann::ordered_json document;
      document["columns"] = table.header();
      document["rows"] = std::move(rows);
      out << document.dump(2) << '\n';
      break;
    }
  }
  return out.str();
}

// ---- TypeInfo -------------------------------------------------------------

template <>
const TypeInfo& typeOf<Table>() {
  static const TypeInfoFor<Table> info("Table");
  return info;
}

void serializeValue(const Table& table, ByteWriter& out) {
  out.put<std::uint64_t>(table.header().size());
  for (const auto& name : table.header()) out.text(name);
  out.put<std::uint64_t>(table.rows().size());
  for (const auto& row : table.rows()) {
    for (const auto& cell : row) {
      if (const double* value = std::get_if<double>(&cell)) {
        out.put<std::uint8_t>(0);
        out.put(*value);
      } else {
        out.put<std::uint8_t>(1);
        out.text(std::get<std::string>(cell));
      }
    }
  }
}

Digest digestValue(const Table& table) {
  ByteWriter bytes;
  serializeValue(table, bytes);
  Hasher hasher;
  hasher.text("Table").text(bytes.bytes());
  return hasher.finish();
}

std::shared_ptr<const void> deserializeValue(TypeTag<Table>, ByteReader& in) {
  const auto columns = in.get<std::uint64_t>();
  if (columns > 1'000'000) throw CorruptData("table column count is implausible");
  std::vector<std::string> header;
  for (std::uint64_t c = 0; c < columns; ++c) header.push_back(in.text());
  auto table = std::make_shared<Table>(std::move(header));
  const auto rows = in.get<std::uint64_t>();
  // Rows of a table without columns take no bytes, so running out of data
  // cannot stop a corrupt row count: without this check it loops (and
  // allocates) up to 2^64 times.
  if (columns == 0 && rows > 1'000'000) throw CorruptData("table row count is implausible");
  for (std::uint64_t r = 0; r < rows; ++r) {
    std::vector<Cell> row;
    for (std::uint64_t c = 0; c < columns; ++c) {
      const auto kind = in.get<std::uint8_t>();
      if (kind == 0)
        row.emplace_back(in.get<double>());
      else if (kind == 1)
        row.emplace_back(in.text());
      else
        throw CorruptData("unknown table cell kind");
    }
    table->addRow(std::move(row));
  }
  return table;
}

nlohmann::json summarizeValue(const Table& table) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : table.rows()) {
    nlohmann::json record = nlohmann::json::array();
    for (const auto& cell : row) record.push_back(cellJson(cell));
    rows.push_back(std::move(record));
  }
  return {{"columns", table.header()}, {"rows", std::move(rows)}};
}

CompareReport compareValues(const Table& expected, const Table& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.header() != actual.header()) {
    report.fail("table columns differ");
    return report;
  }
  if (expected.rows().size() != actual.rows().size()) {
    report.fail("table rows: expected " + std::to_string(expected.rows().size()) + ", got " +
                std::to_string(actual.rows().size()));
    return report;
  }
  for (std::size_t r = 0; r < expected.rows().size(); ++r) {
    for (std::size_t c = 0; c < expected.header().size(); ++c) {
      const Cell& a = expected.rows()[r][c];
      const Cell& b = actual.rows()[r][c];
      const double* x = std::get_if<double>(&a);
      const double* y = std::get_if<double>(&b);
      bool same;
      if (x && y) {
        same = *x == *y || (std::isnan(*x) && std::isnan(*y)) ||
               std::abs(*x - *y) <= tolerance.relative * std::max(std::abs(*x), std::abs(*y)) +
                                        tolerance.absolute;
      } else {
        same = a == b;
      }
      if (!same) {
        std::ostringstream line;
        line << "table row " << r << ", column '" << expected.header()[c] << "': expected "
             << (x ? exactNumber(*x) : std::get<std::string>(a)) << ", got "
             << (y ? exactNumber(*y) : (std::holds_alternative<std::string>(b) ? std::get<std::string>(b) : ""));
        report.fail(line.str());
      }
    }
  }
  return report;
}

std::size_t byteSizeOf(const Table& table) {
  std::size_t bytes = 0;
  for (const auto& row : table.rows())
    for (const auto& cell : row)
      bytes += sizeof(Cell) + (std::holds_alternative<std::string>(cell) ? std::get<std::string>(cell).size() : 0);
  return bytes;
}

}  // namespace pcflow
