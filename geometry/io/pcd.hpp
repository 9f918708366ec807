// PCD point files (Point Cloud Library): header versions .5, .7 and 0.7;
// DATA ascii, binary and binary_compressed.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"

namespace pcflow {

// Fields of TYPE I/U/F and SIZE 1/2/4/8 become columns by the rules of
// layoutColumns() (x y z -> positions, normal_x normal_y normal_z ->
// "normal"); a field with COUNT c becomes a column of width c; `_` padding
// fields are skipped. `rgb`/`rgba` stay one scalar column holding the packed
// value as stored (a float or uint whose bytes are the colour channels).
// Throws FormatError for malformed headers, bad sizes, truncated data and
// corrupt compressed data.
PointTable readPcd(const std::filesystem::path& file, const ReadOptions& options = {});

// The columns readPcd would produce, from the header alone.
std::vector<std::string> probePcdColumns(const std::filesystem::path& file);

}  // namespace pcflow
