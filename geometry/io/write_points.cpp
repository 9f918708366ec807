#include "pcflow/geometry/io/write_points.hpp"

#include <array>
#include <charconv>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/ply.hpp"
#include "pcflow/geometry/io/xyz.hpp"

namespace pcflow {

CommittedFile writePoints(const PointTable& table, const std::filesystem::path& file, PointFormat format) {
  AtomicFile output(file);
  switch (format) {
    case PointFormat::ply:
      writePly(table, output.stream(), PlyEncoding::binary_little_endian, file.string());
      break;
    case PointFormat::ply_ascii:
      writePly(table, output.stream(), PlyEncoding::ascii, file.string());
      break;
    case PointFormat::xyz:
      writeXyz(table, output.stream(), file.string());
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

}  // namespace pcflow
