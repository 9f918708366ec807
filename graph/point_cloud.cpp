#include "pcflow/graph/point_cloud.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pcflow/graph/column_list.hpp"
#include "pcflow/graph/compare_util.hpp"

namespace pcflow {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 buffers are read as doubles");

Column::Column(std::string name, int width, std::shared_ptr<const Buffer> buffer)
    : name_(std::move(name)), width_(width), buffer_(std::move(buffer)) {}

Column Column::fromValues(std::string name, int width, ColumnValues values) {
  if (width < 1) throw std::invalid_argument("column '" + name + "': width must be at least 1");
  if (values.size() % static_cast<std::size_t>(width) != 0)
    throw std::invalid_argument("column '" + name + "': value count is not a multiple of its width");
  auto buffer = std::make_shared<Buffer>();
  buffer->type = values.type();
  buffer->count = values.size();
  std::visit(
      [&](auto& storage) {
        using Storage = std::decay_t<decltype(storage)>;
        auto owner = std::make_shared<const Storage>(std::move(storage));
        buffer->data = owner->data();
        buffer->owner = std::move(owner);
      },
      values.storage());
  return Column(std::move(name), width, std::move(buffer));
}

Column Column::scalars(std::string name, std::vector<double> values) {
  return fromValues(std::move(name), 1, ColumnValues(std::move(values)));
}

Column Column::vectors(std::string name, std::vector<Vec3> values) {
  auto owner = std::make_shared<const std::vector<Vec3>>(std::move(values));
  auto buffer = std::make_shared<Buffer>();
  buffer->data = owner->empty() ? nullptr : owner->front().data();
  buffer->count = 3 * owner->size();
  buffer->owner = std::move(owner);
  return Column(std::move(name), 3, std::move(buffer));
}

Column Column::renamed(std::string name) const {
  Column copy = *this;
  copy.name_ = std::move(name);
  return copy;
}

std::invalid_argument Column::wrongType(ColumnType wanted) const {
  return std::invalid_argument("column '" + name_ + "' holds " + std::string(columnTypeName(type())) + " values, not " +
                               std::string(columnTypeName(wanted)));
}

std::span<const double> Column::values() const {
  const Buffer& buffer = *buffer_;
  if (buffer.type == ColumnType::f64) return {static_cast<const double*>(buffer.data), buffer.count};
  std::call_once(buffer.converted, [&] {
    buffer.doubles.resize(buffer.count);
    for (std::size_t i = 0; i < buffer.count; ++i) buffer.doubles[i] = loadColumnValue(buffer.type, buffer.data, i);
  });
  return buffer.doubles;
}

std::span<const Vec3> Column::vec3() const {
  if (width_ != 3)
    throw std::invalid_argument("column '" + name_ + "' has width " + std::to_string(width_) +
                                ", not 3");
  return {reinterpret_cast<const Vec3*>(values().data()), rows()};
}

PointCloud::PointCloud() : positions_(std::make_shared<const std::vector<Vec3>>()) {}

PointCloud::PointCloud(std::vector<Vec3> positions)
    : positions_(std::make_shared<const std::vector<Vec3>>(std::move(positions))) {}

PointCloud::PointCloud(std::shared_ptr<const std::vector<Vec3>> positions, std::vector<Column> columns)
    : positions_(positions ? std::move(positions) : std::make_shared<const std::vector<Vec3>>()) {
  // as with() one column at a time (rows checked, sorted by name, a later
  // column replacing an earlier of the same name), in O(n log n): one at a
  // time was quadratic, 41 s for a PLY of 40,000 properties
  for (const Column& column : columns)
    if (column.rows() != size()) *this = with(column);  // with() says what is wrong
  std::stable_sort(columns.begin(), columns.end(), [](const Column& a, const Column& b) { return a.name() < b.name(); });
  for (Column& column : columns) {
    if (!columns_.empty() && columns_.back().name() == column.name()) columns_.back() = std::move(column);
    else columns_.push_back(std::move(column));
  }
}

std::vector<std::string> PointCloud::columnNames() const { return pcflow::columnNames(columns_); }

const Column* PointCloud::find(std::string_view name) const { return findColumn(columns_, name); }

const Column& PointCloud::column(std::string_view name) const {
  if (const Column* found = find(name)) return *found;
  throw std::invalid_argument("the cloud has no column '" + std::string(name) + "' (it has: " + listColumns(columns_) +
                              ")");
}

std::span<const double> PointCloud::scalars(std::string_view name) const {
  const Column& found = column(name);
  if (found.width() != 1)
    throw std::invalid_argument("column '" + std::string(name) + "' has width " +
                                std::to_string(found.width()) + ", not 1");
  return found.values();
}

std::span<const Vec3> PointCloud::vectors(std::string_view name) const { return column(name).vec3(); }

PointCloud PointCloud::with(Column column) const {
  if (column.rows() != size())
    throw std::invalid_argument("column '" + column.name() + "' has " +
                                std::to_string(column.rows()) + " rows; the cloud has " +
                                std::to_string(size()) + " points");
  PointCloud result = *this;
  putColumn(result.columns_, std::move(column));
  return result;
}

PointCloud PointCloud::without(std::string_view name) const {
  PointCloud result = *this;
  std::erase_if(result.columns_, [&](const Column& c) { return c.name() == name; });
  return result;
}

PointCloud PointCloud::withPositions(std::vector<Vec3> positions) const {
  if (positions.size() != size())
    throw std::invalid_argument("new positions have " + std::to_string(positions.size()) +
                                " rows; the cloud has " + std::to_string(size()) + " points");
  PointCloud result = *this;
  result.positions_ = std::make_shared<const std::vector<Vec3>>(std::move(positions));
  result.positionsMemo_ = std::make_shared<PositionsMemo>();
  return result;
}

PointCloud PointCloud::selectRows(std::span<const Index> rows) const {
  std::vector<Vec3> positions;
  positions.reserve(rows.size());
  for (Index row : rows) positions.push_back(positions_->at(row));
  std::vector<Column> columns;
  for (const Column& column : columns_) {
    const auto width = static_cast<std::size_t>(column.width());
    ColumnValues values(column.type(), rows.size() * width);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < width; ++c) values.set(r * width + c, column.at(rows[r], static_cast<int>(c)));
    columns.push_back(Column::fromValues(column.name(), column.width(), std::move(values)));
  }
  return PointCloud(std::make_shared<const std::vector<Vec3>>(std::move(positions)), std::move(columns));
}

PointCloud PointCloud::withRowsAppended(std::span<const Vec3> positions) const {
  auto all = std::make_shared<std::vector<Vec3>>(*positions_);
  all->insert(all->end(), positions.begin(), positions.end());
  std::vector<Column> columns;
  for (const Column& column : columns_) {
    const auto width = static_cast<std::size_t>(column.width());
    ColumnValues values(column.type(), all->size() * width);  // zero-initialised
    for (std::size_t i = 0; i < size() * width; ++i)
      values.set(i, column.at(i / width, static_cast<int>(i % width)));
    columns.push_back(Column::fromValues(column.name(), column.width(), std::move(values)));
  }
  return PointCloud(std::move(all), std::move(columns));
}

Digest PointCloud::positionsDigest() const {
  std::call_once(positionsMemo_->computed, [this] {
    Hasher hasher;
    hasher.text("positions").array(std::span<const Vec3>(*positions_));
    positionsMemo_->value = hasher.finish();
  });
  return positionsMemo_->value;
}

// ---- TypeInfo -------------------------------------------------------------

template <>
const TypeInfo& typeOf<PointCloud>() {
  static const TypeInfoFor<PointCloud> info("PointCloud");
  return info;
}

Digest digestValue(const PointCloud& cloud) {
  Hasher hasher;
  hasher.text("PointCloud").u64(cloud.size()).array(cloud.positions());
  hashColumns(hasher, cloud.columns());
  return hasher.finish();
}

void serializeValue(const PointCloud& cloud, ByteWriter& out) {
  out.array(cloud.positions());
  writeColumns(cloud.columns(), out);
}

std::shared_ptr<const void> deserializeValue(TypeTag<PointCloud>, ByteReader& in) {
  auto positions = std::make_shared<const std::vector<Vec3>>(in.array<Vec3>());
  std::vector<Column> columns = readColumns(in, positions->size(), "point");
  return std::make_shared<const PointCloud>(std::move(positions), std::move(columns));
}

nlohmann::json summarizeValue(const PointCloud& cloud) {
  nlohmann::json summary;
  summary["points"] = cloud.size();
  const Positions positions = cloud.positions();
  if (!positions.empty()) {
    Vec3 low = positions[0], high = positions[0], sum = Vec3::Zero();
    for (const Vec3& p : positions) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
      sum += p;
    }
    const Vec3 centroid = sum / static_cast<double>(positions.size());
    Mat3 covariance = Mat3::Zero();
    for (const Vec3& p : positions) covariance += (p - centroid) * (p - centroid).transpose();
    covariance /= static_cast<double>(positions.size());
    const Vec3 eigenvalues = Eigen::SelfAdjointEigenSolver<Mat3>(covariance, Eigen::EigenvaluesOnly)
                                 .eigenvalues();
    summary["bbox_min"] = {low.x(), low.y(), low.z()};
    summary["bbox_max"] = {high.x(), high.y(), high.z()};
    summary["centroid"] = {centroid.x(), centroid.y(), centroid.z()};
    summary["covariance_eigenvalues"] = {eigenvalues[0], eigenvalues[1], eigenvalues[2]};
  }
  nlohmann::json columns = nlohmann::json::object();
  for (const auto& column : cloud.columns()) columns[column.name()] = summarizeColumn(column);
  summary["columns"] = std::move(columns);
  return summary;
}

CompareReport compareValues(const PointCloud& expected, const PointCloud& actual,
                            const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.size() != actual.size()) {
    report.fail("point count: expected " + std::to_string(expected.size()) + ", got " +
                std::to_string(actual.size()));
    return report;
  }
  if (expected.columnNames() != actual.columnNames()) {
    report.fail("columns: expected [" + joinNames(expected.columnNames()) + "], got [" +
                joinNames(actual.columnNames()) + "]");
    return report;
  }
  const std::vector<std::size_t> match = matchPoints(expected, actual, tolerance);
  comparePositions(expected.positions(), actual.positions(), match, tolerance, report);
  for (const auto& column : expected.columns())
    compareColumn(column, *actual.find(column.name()), match, tolerance, report);
  return report;
}

std::size_t byteSizeOf(const PointCloud& cloud) {
  std::size_t bytes = cloud.size() * sizeof(Vec3);
  for (const auto& column : cloud.columns()) bytes += column.byteSize();
  return bytes;
}

}  // namespace pcflow
