#include "pcflow/graph/column_list.hpp"

#include <algorithm>

namespace pcflow {

void putColumn(std::vector<Column>& columns, Column column) {
  auto at = std::lower_bound(columns.begin(), columns.end(), column.name(),
                             [](const Column& c, const std::string& name) { return c.name() < name; });
  if (at != columns.end() && at->name() == column.name())
    *at = std::move(column);
  else
    columns.insert(at, std::move(column));
}

const Column* findColumn(const std::vector<Column>& columns, std::string_view name) {
  for (const auto& column : columns)
    if (column.name() == name) return &column;
  return nullptr;
}

std::vector<std::string> columnNames(const std::vector<Column>& columns) {
  std::vector<std::string> names;
  for (const auto& column : columns) names.push_back(column.name());
  return names;
}

std::string listColumns(const std::vector<Column>& columns) {
  std::string list;
  for (const auto& column : columns) list += (list.empty() ? "" : ", ") + column.name();
  return list.empty() ? "none" : list;
}

void hashColumns(Hasher& hasher, const std::vector<Column>& columns) {
  for (const auto& column : columns) {
    hasher.text(column.name()).u64(static_cast<std::uint64_t>(column.width()))
        .u64(static_cast<std::uint64_t>(column.type())).bytes(column.data(), column.byteSize());
  }
}

void writeColumns(const std::vector<Column>& columns, ByteWriter& out) {
  out.put<std::uint64_t>(columns.size());
  for (const auto& column : columns) {
    out.text(column.name());
    out.put<std::int32_t>(column.width());
    out.put<std::uint8_t>(static_cast<std::uint8_t>(column.type()));
    const std::size_t valueSize = columnTypeSize(column.type());
    out.elements(column.data(), column.byteSize() / valueSize, valueSize);
  }
}

static ColumnValues readColumnValues(ByteReader& in, std::uint8_t typeCode) {
  switch (typeCode) {
    case static_cast<std::uint8_t>(ColumnType::u8): return ColumnValues(in.array<std::uint8_t>());
    case static_cast<std::uint8_t>(ColumnType::i32): return ColumnValues(in.array<std::int32_t>());
    case static_cast<std::uint8_t>(ColumnType::f32): return ColumnValues(in.array<float>());
    case static_cast<std::uint8_t>(ColumnType::f64): return ColumnValues(in.array<double>());
    default: throw CorruptData("unknown column type code " + std::to_string(typeCode));
  }
}

std::vector<Column> readColumns(ByteReader& in, std::size_t rows, std::string_view rowName) {
  const auto count = in.get<std::uint64_t>();
  std::vector<Column> columns;
  for (std::uint64_t c = 0; c < count; ++c) {
    std::string name = in.text();
    const auto width = in.get<std::int32_t>();
    ColumnValues values = readColumnValues(in, in.get<std::uint8_t>());
    if (width < 1 || values.size() != rows * static_cast<std::size_t>(width))
      throw CorruptData("column '" + name + "' does not match the " + std::string(rowName) + " count");
    columns.push_back(Column::fromValues(std::move(name), width, std::move(values)));
  }
  return columns;
}

}  // namespace pcflow
