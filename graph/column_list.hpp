// Named column lists kept sorted by name: what PointCloud's columns and a
// Mesh's vertex and face columns share (insertion, lookup, digest and
// serialization), so that both hold and store columns the same way.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/graph/bytes.hpp"
#include "pcflow/graph/digest.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow {

// Adds `column` to `columns` at its place by name, or replaces the column of
// that name.
void putColumn(std::vector<Column>& columns, Column column);
const Column* findColumn(const std::vector<Column>& columns, std::string_view name);
std::vector<std::string> columnNames(const std::vector<Column>& columns);
// "a, b" or "none": for error messages that say what there is.
std::string listColumns(const std::vector<Column>& columns);

// Each column's name, width, type and values (the list's size is the
// caller's to hash where it matters).
void hashColumns(Hasher& hasher, const std::vector<Column>& columns);
// The count, then each column's name, width, type code and values.
void writeColumns(const std::vector<Column>& columns, ByteWriter& out);
// What writeColumns wrote; CorruptData for an unknown type code or a column
// without `rows` rows (`rowName`: "point", "vertex", "face").
std::vector<Column> readColumns(ByteReader& in, std::size_t rows, std::string_view rowName);

}  // namespace pcflow
