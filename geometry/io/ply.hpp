// PLY point files (Turk's Stanford format): ascii, binary_little_endian and
// binary_big_endian in, binary_little_endian or ascii out.
#pragma once
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"
#include "pcflow/geometry/progress.hpp"

namespace pcflow {

// The vertex element of a PLY file. Every scalar vertex property becomes a
// column by the rules of layoutColumns() (x y z -> positions, nx ny nz ->
// "normal", red green blue -> "color", NAME_x NAME_y NAME_z -> NAME, ...);
// integer PLY types give integer columns. List properties of the vertex
// element are skipped with a warning; other elements (face, range_grid, ...)
// are parsed past wherever they sit. Accepts every PLY scalar type name
// (char uchar short ushort int uint float double and int8 ... float64),
// comment and obj_info lines, CRLF and trailing blanks. Throws FormatError
// naming the file and, for header problems, the header line.
PointTable readPly(const std::filesystem::path& file, const ReadOptions& options = {});

// The columns readPly would produce, from the header alone.
std::vector<std::string> probePlyColumns(const std::filesystem::path& file);

enum class PlyEncoding { binary_little_endian, ascii };

// Writes `points` as one vertex element: x y z as double, then every column
// (normal -> nx ny nz, color -> red green blue, other width 3 -> NAME_x
// NAME_y NAME_z, width 1 -> NAME, other widths -> NAME_0 .. NAME_{w-1}) in
// its own type (u8 uchar, i32 int, f32 float, f64 double). readPly gives the
// table back exactly, types included. Throws FormatError, calling the output
// `outputName`, for points it cannot represent (inconsistent column sizes,
// names with blanks or that collide). `progress` counts points, each
// megabyte of output: writing 10^7 points takes seconds, and a cancel
// thrown from it stops the write.
void writePly(const PointsView& points, std::ostream& out,
              PlyEncoding encoding = PlyEncoding::binary_little_endian,
              const std::string& outputName = "PLY output", const ProgressFn& progress = {});

}  // namespace pcflow
