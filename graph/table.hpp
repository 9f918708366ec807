// Table: named scalar results (errors, counts, timings) for reports and
// benchmarks. Row-major; each column holds numbers or text.
#pragma once
#include <string>
#include <variant>
#include <vector>

#include "pcflow/graph/type_info.hpp"

namespace pcflow {

using Cell = std::variant<double, std::string>;

class Table {
 public:
  Table() = default;
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}

  // Appends a row; it must have one cell per header entry.
  Table& addRow(std::vector<Cell> row);

  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }
  std::size_t columnIndex(const std::string& name) const;  // throws if absent
  const Cell& at(std::size_t row, const std::string& column) const;
  double number(std::size_t row, const std::string& column) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<Cell>> rows_;
};

enum class TableFormat { markdown, csv, json };
TableFormat parseTableFormat(const std::string& name);
std::string formatTable(const Table& table, TableFormat format);

template <>
const TypeInfo& typeOf<Table>();

Digest digestValue(const Table& table);
void serializeValue(const Table& table, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Table>, ByteReader& in);
nlohmann::json summarizeValue(const Table& table);
CompareReport compareValues(const Table& expected, const Table& actual,
                            const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Table& table);

}  // namespace pcflow
