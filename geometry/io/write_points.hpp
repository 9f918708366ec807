// Writing a point table to a file, atomically (temp file + rename), and the
// number formatting the text writers share.
#pragma once
#include <filesystem>
#include <string>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/progress.hpp"

namespace pcflow {

enum class PointFormat { ply, ply_ascii, xyz };

// Writes through AtomicFile: on any failure (FormatError "cannot write
// 'path': ...") the final name keeps whatever it held before. Returns what
// was committed (size and content hash, for the cache's record). `progress`
// counts points as writePly's; a cancel thrown from it leaves the final
// name as it was.
CommittedFile writePoints(const PointsView& points, const std::filesystem::path& file,
                          PointFormat format = PointFormat::ply, const ProgressFn& progress = {});
inline CommittedFile writePoints(const PointTable& table, const std::filesystem::path& file,
                                 PointFormat format = PointFormat::ply, const ProgressFn& progress = {}) {
  return writePoints(table.view(), file, format, progress);
}

// Appends the shortest decimal form that reads back as exactly `value`
// (std::to_chars; never more digits than max_digits10). "nan"/"inf" for
// non-finite values, which the readers accept.
void appendDecimal(std::string& out, double value);
// One value of a column in its own type's shortest exact form.
void appendColumnValue(std::string& out, const ColumnView& column, std::size_t row, int component);

}  // namespace pcflow
