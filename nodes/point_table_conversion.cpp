#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::nodes {

PointCloud toPointCloud(PointTable table) {
  std::vector<Column> columns;
  for (auto& column : table.columns)
    columns.push_back(Column::fromValues(std::move(column.name), column.width, std::move(column.values)));
  return PointCloud(std::make_shared<const std::vector<Vec3>>(std::move(table.positions)), std::move(columns));
}

PointsView toPointsView(const PointCloud& cloud) {
  PointsView view{cloud.positions(), {}};
  for (const auto& column : cloud.columns()) view.columns.push_back(column.view());
  return view;
}

}  // namespace pcflow::nodes
