// Typed per-point attribute storage: the values of one column in one of four
// scalar types, so that status codes, flags, labels and colours cost 1 or 4
// bytes a value instead of 8. Readers fill it, writers and PointCloud read it.
#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace pcflow {

enum class ColumnType : std::uint8_t { u8, i32, f32, f64 };

std::string_view columnTypeName(ColumnType type);  // "u8", "i32", "f32", "f64"
std::size_t columnTypeSize(ColumnType type);
inline bool isIntegerColumn(ColumnType type) { return type == ColumnType::u8 || type == ColumnType::i32; }

template <class T>
inline constexpr bool kColumnScalar = std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::int32_t> ||
                                      std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
  requires kColumnScalar<T>
constexpr ColumnType columnTypeOf() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return ColumnType::u8;
  else if constexpr (std::is_same_v<T, std::int32_t>) return ColumnType::i32;
  else if constexpr (std::is_same_v<T, float>) return ColumnType::f32;
  else return ColumnType::f64;
}

// The value at `index` of a buffer of `type`, as a double (exact for all four types).
inline double loadColumnValue(ColumnType type, const void* data, std::size_t index) {
  switch (type) {
    case ColumnType::u8: return static_cast<const std::uint8_t*>(data)[index];
    case ColumnType::i32: return static_cast<const std::int32_t*>(data)[index];
    case ColumnType::f32: return static_cast<const float*>(data)[index];
    case ColumnType::f64: return static_cast<const double*>(data)[index];
  }
  return 0;
}

// The narrowest of the four types that holds every value of both (u8 and f32
// widen to f64 together: an f32 cannot hold every i32).
ColumnType commonColumnType(ColumnType a, ColumnType b);

// Owned, growable storage for a reader to fill value by value.
class ColumnValues {
 public:
  using Storage = std::variant<std::vector<std::uint8_t>, std::vector<std::int32_t>, std::vector<float>,
                               std::vector<double>>;

  explicit ColumnValues(ColumnType type = ColumnType::f64, std::size_t count = 0);
  template <class T>
    requires kColumnScalar<T>
  explicit ColumnValues(std::vector<T> values) : storage_(std::move(values)) {}

  ColumnType type() const { return static_cast<ColumnType>(storage_.index()); }
  std::size_t size() const;
  bool empty() const { return size() == 0; }
  void resize(std::size_t count);
  void shrinkToFit();
  const void* data() const;
  // Stores `value` converted to the column's type; a reader has checked it fits.
  void set(std::size_t index, double value);
  double at(std::size_t index) const { return loadColumnValue(type(), data(), index); }
  double operator[](std::size_t index) const { return at(index); }
  std::vector<double> toDoubles() const;
  bool operator==(const ColumnValues&) const = default;
  // Moves element `from` to `to` (a compaction pass).
  void move(std::size_t from, std::size_t to);

  Storage& storage() { return storage_; }
  Storage release() { return std::move(storage_); }

 private:
  Storage storage_;
};

// Whether `value` is exactly representable in `type` (integers in range,
// floats whose f32 rounding gives them back).
bool fitsColumnType(double value, ColumnType type);

// A read-only view of a column's buffer: what writers and summaries read, so
// that writing a cloud never copies it.
struct ColumnView {
  std::string_view name;
  int width = 1;
  ColumnType type = ColumnType::f64;
  const void* data = nullptr;
  std::size_t rows = 0;

  double at(std::size_t row, int component = 0) const {
    return loadColumnValue(type, data, row * static_cast<std::size_t>(width) + static_cast<std::size_t>(component));
  }
  std::size_t valueCount() const { return rows * static_cast<std::size_t>(width); }
};

}  // namespace pcflow
