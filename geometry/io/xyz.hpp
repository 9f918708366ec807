// Text point files: one point per row of numbers (.xyz .txt .pts), and text
// files of per-point values that go with another file's points.
#pragma once
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"
#include "pcflow/geometry/progress.hpp"

namespace pcflow {

// Rows of numbers separated by blanks and/or commas; '#' comments and blank
// lines skipped; LF or CRLF. Without options.columns, 3 values per row are
// x y z and 6 are x y z nx ny nz; options.columns names each value (x, y and
// z required; nx ny nz -> "normal"). Every row must have as many values as the
// first (FormatError with the line number otherwise). A first row holding a
// single count (the .pts convention) is taken as the point count and only
// checked against the rows (a warning when it disagrees).
PointTable readXyz(const std::filesystem::path& file, const ReadOptions& options = {});

// The columns readXyz would produce, from options.columns or the first row.
std::vector<std::string> probeXyzColumns(const std::filesystem::path& file,
                                         const ReadOptions& options = {});

// x y z per row, plus nx ny nz when the table has a width-3 "normal" column;
// other columns are not written (XYZ has no place for them). Shortest
// round-trip decimal form, so readXyz gives the values back exactly.
// `progress` as writePly's.
void writeXyz(const PointsView& points, std::ostream& out,
              const std::string& outputName = "XYZ output", const ProgressFn& progress = {});

// A text file of rows aligned with some cloud's points (e.g. bunny100k.normals
// for bunny100k.xyz), read as the columns `names` give, with the same text
// rules and naming as readXyz (nx ny nz -> "normal") but no positions. Every
// row must have names.size() values.
std::vector<ColumnData> readColumnsText(const std::filesystem::path& file,
                                        const std::vector<std::string>& names);

}  // namespace pcflow
