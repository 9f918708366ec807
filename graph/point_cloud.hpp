// PointCloud: double positions plus named per-point columns. Every buffer is
// shared and immutable, so adding a column (normals, curvature) never copies
// the positions or the other columns.
#pragma once
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

// One per-point attribute: `width` doubles per point, point-major. Column
// names are documented in docs/attributes.md.
class Column {
 public:
  static Column scalars(std::string name, std::vector<double> values, bool integer = false);
  static Column vectors(std::string name, std::vector<Vec3> values);
  static Column fromValues(std::string name, int width, bool integer, std::vector<double> values);
  // Shares another column's buffer under a new name.
  Column renamed(std::string name) const;

  const std::string& name() const { return name_; }
  int width() const { return width_; }
  bool integer() const { return integer_; }
  std::size_t rows() const { return width_ ? count_ / static_cast<std::size_t>(width_) : 0; }
  std::span<const double> values() const { return {data_, count_}; }
  double at(std::size_t row, int component = 0) const {
    return data_[row * static_cast<std::size_t>(width_) + static_cast<std::size_t>(component)];
  }
  std::span<const Vec3> vec3() const;  // width must be 3

 private:
  Column(std::string name, int width, bool integer, std::shared_ptr<const void> owner,
         const double* data, std::size_t count);
  std::string name_;
  int width_ = 1;
  bool integer_ = false;
  std::shared_ptr<const void> owner_;
  const double* data_ = nullptr;
  std::size_t count_ = 0;
};

class PointCloud {
 public:
  PointCloud();
  explicit PointCloud(std::vector<Vec3> positions);
  PointCloud(std::shared_ptr<const std::vector<Vec3>> positions, std::vector<Column> columns);

  std::size_t size() const { return positions_->size(); }
  bool empty() const { return positions_->empty(); }
  Positions positions() const { return *positions_; }
  const std::shared_ptr<const std::vector<Vec3>>& sharedPositions() const { return positions_; }

  // Columns, sorted by name.
  const std::vector<Column>& columns() const { return columns_; }
  std::vector<std::string> columnNames() const;
  bool has(std::string_view name) const { return find(name) != nullptr; }
  const Column* find(std::string_view name) const;
  // The column, or std::invalid_argument naming the columns there are.
  const Column& column(std::string_view name) const;
  std::span<const double> scalars(std::string_view name) const;
  std::span<const Vec3> vectors(std::string_view name) const;

  // A cloud sharing this one's buffers, with `column` added or replaced.
  // Its row count must equal size().
  PointCloud with(Column column) const;
  PointCloud without(std::string_view name) const;
  PointCloud withPositions(std::vector<Vec3> positions) const;

 private:
  std::shared_ptr<const std::vector<Vec3>> positions_;
  std::vector<Column> columns_;
};

template <>
const TypeInfo& typeOf<PointCloud>();

Digest digestValue(const PointCloud& cloud);
void serializeValue(const PointCloud& cloud, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<PointCloud>, ByteReader& in);
nlohmann::json summarizeValue(const PointCloud& cloud);
CompareReport compareValues(const PointCloud& expected, const PointCloud& actual,
                            const CompareTolerance& tolerance);
std::size_t byteSizeOf(const PointCloud& cloud);

}  // namespace pcflow
