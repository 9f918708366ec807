#include "pcflow/geometry/io/write_points.hpp"

#include <array>
#include <charconv>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/ply.hpp"
#include "pcflow/geometry/io/xyz.hpp"

namespace pcflow {

CommittedFile writePoints(const PointsView& points, const std::filesystem::path& file, PointFormat format,
                          const ProgressFn& progress) {
  AtomicFile output(file);
  switch (format) {
    case PointFormat::ply:
      writePly(points, output.stream(), PlyEncoding::binary_little_endian, file.string(), progress);
      break;
    case PointFormat::ply_ascii:
      writePly(points, output.stream(), PlyEncoding::ascii, file.string(), progress);
      break;
    case PointFormat::xyz:
      writeXyz(points, output.stream(), file.string(), progress);
      break;
  }
  return output.commit();
}

void appendDecimal(std::string& out, double value) {
  // 24 characters hold any double's shortest form ("-2.2250738585072014e-308").
  std::array<char, 32> digits;
  const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), value);
  out.append(digits.data(), result.ptr);
}

void appendColumnValue(std::string& out, const ColumnView& column, std::size_t row, int component) {
  const std::size_t at = row * static_cast<std::size_t>(column.width) + static_cast<std::size_t>(component);
  std::array<char, 32> digits;
  std::to_chars_result result{};
  switch (column.type) {
    case ColumnType::u8:
      result = std::to_chars(digits.data(), digits.data() + digits.size(), static_cast<const std::uint8_t*>(column.data)[at]);
      break;
    case ColumnType::i32:
      result = std::to_chars(digits.data(), digits.data() + digits.size(), static_cast<const std::int32_t*>(column.data)[at]);
      break;
    case ColumnType::f32:  // the shortest form that reads back as this float
      result = std::to_chars(digits.data(), digits.data() + digits.size(), static_cast<const float*>(column.data)[at]);
      break;
    case ColumnType::f64:
      result = std::to_chars(digits.data(), digits.data() + digits.size(), static_cast<const double*>(column.data)[at]);
      break;
  }
  out.append(digits.data(), result.ptr);
}

}  // namespace pcflow
