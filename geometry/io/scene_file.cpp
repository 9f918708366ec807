#include "pcflow/geometry/io/scene_file.hpp"

#include <algorithm>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/scan_conf.hpp"
#include "pcflow/geometry/io/xyz.hpp"

namespace pcflow {

namespace fs = std::filesystem;

namespace {

const char* kPointExtensions[] = {".xyz", ".ply", ".pcd", ".txt", ".pts", ".off", ".obj"};

bool hasColumn(const PointTable& table, const std::string& name) {
  return std::any_of(table.columns.begin(), table.columns.end(), [&](const ColumnData& c) { return c.name == name; });
}

// The sibling STEM.normals as the table's `normal`, when it fits.
void attachSiblingNormals(const fs::path& file, SceneCloud& cloud) {
  PointTable& table = cloud.table;
  fs::path normals = file;
  normals.replace_extension(".normals");
  std::error_code error;
  if (!fs::exists(normals, error) || hasColumn(table, "normal")) return;
  std::vector<ColumnData> columns;
  try {
    columns = readColumnsText(normals, {"nx", "ny", "nz"});
  } catch (const FormatError& e) {
    table.warnings.push_back(std::string(e.what()) + ": not attached");
    return;
  }
  if (columns.size() != 1 || columns[0].values.size() != 3 * table.positions.size()) {
    table.warnings.push_back(normals.filename().string() + " has not one row per point: not attached");
    return;
  }
  table.columns.push_back(std::move(columns[0]));
  cloud.notes.push_back("normals attached from " + normals.filename().string());
}

SceneCloud readPointFile(const fs::path& file) {
  SceneCloud cloud{file.filename().string(), file, readPoints(file, {.dropInvalid = true})};
  attachSiblingNormals(file, cloud);
  return cloud;
}

std::vector<SceneCloud> readConf(const fs::path& file) {
  ExistingScans found = findExistingScans(file);
  std::vector<SceneCloud> clouds;
  for (const ScanPose& scan : found.scans) {
    SceneCloud cloud = readPointFile(scan.file);
    scan.apply(cloud.table);  // sibling normals attached first turn with the scan
    cloud.moved = true;
    clouds.push_back(std::move(cloud));
  }
  if (!found.missingWarning.empty()) clouds.front().table.warnings.push_back(std::move(found.missingWarning));
  return clouds;
}

}  // namespace

std::vector<SceneCloud> readSceneFile(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".conf") return readConf(file);
  if (extension != ".normals") return {readPointFile(file)};
  std::error_code error;
  for (const char* candidate : kPointExtensions) {
    fs::path points = file;
    points.replace_extension(candidate);
    if (fs::exists(points, error)) {
      SceneCloud cloud = readPointFile(points);
      if (!hasColumn(cloud.table, "normal"))
        throw FormatError(file.string(), "its rows do not match the " + std::to_string(cloud.table.positions.size()) +
                                             " points of " + points.filename().string());
      return {std::move(cloud)};
    }
  }
  throw FormatError(file.string(), "a column file of normals, with no point file of the same name next to it");
}

}  // namespace pcflow
