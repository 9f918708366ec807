#include "pcflow/geometry/column_values.hpp"

#include <cmath>
#include <limits>

namespace pcflow {

std::string_view columnTypeName(ColumnType type) {
  switch (type) {
    case ColumnType::u8: return "u8";
    case ColumnType::i32: return "i32";
    case ColumnType::f32: return "f32";
    case ColumnType::f64: return "f64";
  }
  return "?";
}

std::size_t columnTypeSize(ColumnType type) {
  switch (type) {
    case ColumnType::u8: return 1;
    case ColumnType::i32:
    case ColumnType::f32: return 4;
    case ColumnType::f64: return 8;
  }
  return 8;
}

ColumnType commonColumnType(ColumnType a, ColumnType b) {
  if (a == b) return a;
  if (isIntegerColumn(a) && isIntegerColumn(b)) return ColumnType::i32;
  return ColumnType::f64;
}

static ColumnValues::Storage emptyStorage(ColumnType type) {
  switch (type) {
    case ColumnType::u8: return std::vector<std::uint8_t>();
    case ColumnType::i32: return std::vector<std::int32_t>();
    case ColumnType::f32: return std::vector<float>();
    case ColumnType::f64: break;
  }
  return std::vector<double>();
}

ColumnValues::ColumnValues(ColumnType type, std::size_t count) : storage_(emptyStorage(type)) { resize(count); }

std::size_t ColumnValues::size() const {
  return std::visit([](const auto& values) { return values.size(); }, storage_);
}

void ColumnValues::resize(std::size_t count) {
  std::visit([count](auto& values) { values.resize(count); }, storage_);
}

void ColumnValues::shrinkToFit() {
  std::visit([](auto& values) { values.shrink_to_fit(); }, storage_);
}

const void* ColumnValues::data() const {
  return std::visit([](const auto& values) -> const void* { return values.data(); }, storage_);
}

void ColumnValues::set(std::size_t index, double value) {
  std::visit(
      [index, value](auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        values[index] = static_cast<T>(value);
      },
      storage_);
}

std::vector<double> ColumnValues::toDoubles() const {
  std::vector<double> values(size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = at(i);
  return values;
}

void ColumnValues::move(std::size_t from, std::size_t to) {
  std::visit([from, to](auto& values) { values[to] = values[from]; }, storage_);
}

bool fitsColumnType(double value, ColumnType type) {
  switch (type) {
    case ColumnType::u8: return value >= 0 && value <= 255 && value == std::floor(value);
    case ColumnType::i32:
      return value >= std::numeric_limits<std::int32_t>::min() && value <= std::numeric_limits<std::int32_t>::max() &&
             value == std::floor(value);
    case ColumnType::f32: return std::isnan(value) || static_cast<double>(static_cast<float>(value)) == value;
    case ColumnType::f64: return true;
  }
  return false;
}

}  // namespace pcflow
