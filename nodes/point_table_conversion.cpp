#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::nodes {

PointCloud toPointCloud(PointTable table) {
  std::vector<Column> columns;
  for (auto& column : table.columns)
    columns.push_back(Column::fromValues(std::move(column.name), column.width, column.integer, std::move(column.values)));
  return PointCloud(std::make_shared<const std::vector<Vec3>>(std::move(table.positions)), std::move(columns));
}

PointTable toPointTable(const PointCloud& cloud) {
  PointTable table;
  table.positions.assign(cloud.positions().begin(), cloud.positions().end());
  for (const auto& column : cloud.columns())
    table.columns.push_back(
        {column.name(), column.width(), column.integer(), {column.values().begin(), column.values().end()}});
  return table;
}

}  // namespace pcflow::nodes
