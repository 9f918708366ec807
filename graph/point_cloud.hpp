// PointCloud: double positions plus named per-point columns. Every buffer is
// shared and immutable, so adding a column (normals, curvature) never copies
// the positions or the other columns.
#pragma once
#include <memory>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

#include "pcflow/geometry/column_values.hpp"
#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

// One per-point attribute: `width` values per point, point-major, of one
// type (u8, i32, f32, f64: geometry/column_values.hpp). Column names are
// documented in docs/attributes.md.
class Column {
 public:
  static Column scalars(std::string name, std::vector<double> values);  // f64, width 1
  static Column vectors(std::string name, std::vector<Vec3> values);    // f64, width 3
  template <class T>
    requires kColumnScalar<T>
  static Column typed(std::string name, int width, std::vector<T> values) {
    return fromValues(std::move(name), width, ColumnValues(std::move(values)));
  }
  static Column fromValues(std::string name, int width, ColumnValues values);
  // Shares another column's buffer under a new name.
  Column renamed(std::string name) const;

  const std::string& name() const { return name_; }
  int width() const { return width_; }
  ColumnType type() const { return buffer_->type; }
  bool integer() const { return isIntegerColumn(type()); }
  std::size_t rows() const { return width_ ? buffer_->count / static_cast<std::size_t>(width_) : 0; }
  std::size_t byteSize() const { return buffer_->count * columnTypeSize(type()); }
  const void* data() const { return buffer_->data; }
  double at(std::size_t row, int component = 0) const {
    return loadColumnValue(type(), buffer_->data, row * static_cast<std::size_t>(width_) + static_cast<std::size_t>(component));
  }
  // The values in their own type; std::invalid_argument for another type.
  template <class T>
    requires kColumnScalar<T>
  std::span<const T> as() const {
    if (type() != columnTypeOf<T>()) throw wrongType(columnTypeOf<T>());
    return {static_cast<const T*>(buffer_->data), buffer_->count};
  }
  // The values as doubles: an f64 column's own buffer; for other types a
  // conversion made on first use and kept with the buffer (so the span lives
  // as long as any column sharing it).
  std::span<const double> values() const;
  std::span<const Vec3> vec3() const;  // width must be 3
  ColumnView view() const { return {name_, width_, type(), buffer_->data, rows()}; }

 private:
  struct Buffer {
    ColumnType type = ColumnType::f64;
    std::shared_ptr<const void> owner;
    const void* data = nullptr;
    std::size_t count = 0;
    mutable std::once_flag converted;
    mutable std::vector<double> doubles;  // values() of a non-f64 buffer
  };
  Column(std::string name, int width, std::shared_ptr<const Buffer> buffer);
  std::invalid_argument wrongType(ColumnType wanted) const;
  std::string name_;
  int width_ = 1;
  std::shared_ptr<const Buffer> buffer_;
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
  // XXH3-128 of the positions buffer: what neighbor lists record of the
  // cloud they were built on. Hashed on first use and kept beside the shared
  // positions, so every cloud sharing them (a cloud with a column added)
  // answers again for free. Thread-safe.
  Digest positionsDigest() const;
  // Data derived from the positions alone (their k-d tree: nodes/cloud_measures),
  // made by `make` when a cloud sharing these positions asks and none is in
  // use; shared, never kept: it goes when its last user lets it go. One slot
  // per type T; thread-safe (`make` runs under the slot's lock, so
  // concurrent askers wait for one build).
  template <class T, class Make>
  std::shared_ptr<const T> derivedFromPositions(Make&& make) const {
    PositionsMemo& memo = *positionsMemo_;
    std::lock_guard lock(memo.derivedMutex);
    for (auto& [type, held] : memo.derived)
      if (type == &typeid(T)) {
        if (auto value = held.lock()) return std::static_pointer_cast<const T>(value);
        std::shared_ptr<const T> value = make();
        held = value;
        return value;
      }
    std::shared_ptr<const T> value = make();
    memo.derived.emplace_back(&typeid(T), value);
    return value;
  }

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
  // The cloud of rows `rows` (each < size(), in that order): positions and
  // every column, each in its own type.
  PointCloud selectRows(std::span<const Index> rows) const;
  // This cloud's rows, then one row per position given, 0 in every column
  // (each in its own type).
  PointCloud withRowsAppended(std::span<const Vec3> positions) const;

 private:
  // What is known of the positions, shared by every cloud sharing them.
  struct PositionsMemo {
    std::once_flag computed;
    Digest value;
    std::mutex derivedMutex;
    std::vector<std::pair<const std::type_info*, std::weak_ptr<const void>>> derived;
  };
  std::shared_ptr<const std::vector<Vec3>> positions_;
  // always set, and replaced together with positions_
  std::shared_ptr<PositionsMemo> positionsMemo_ = std::make_shared<PositionsMemo>();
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
