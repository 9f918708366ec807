// The vertices of mesh files as points: OFF (with its NOFF/COFF variants) and
// Wavefront OBJ. Faces are ignored.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"

namespace pcflow {

// OFF, NOFF, COFF or CNOFF header (counts on the header line or the next),
// '#' comments, one vertex per line: x y z [nx ny nz] [r g b [a]]. NOFF
// normals -> "normal"; COFF colours -> "color" (+ "alpha").
PointTable readOff(const std::filesystem::path& file, const ReadOptions& options = {});
std::vector<std::string> probeOffColumns(const std::filesystem::path& file);

// `v x y z [w]` lines (or `v x y z r g b` with vertex colours -> "color");
// `vn` lines become "normal" only when there are exactly as many as `v` lines
// (otherwise they pair with vertices through faces, and are dropped with a
// warning). Everything else is ignored.
PointTable readObjVertices(const std::filesystem::path& file, const ReadOptions& options = {});
std::vector<std::string> probeObjColumns(const std::filesystem::path& file);

}  // namespace pcflow
