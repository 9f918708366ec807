#include "pcflow/geometry/io/scan_conf.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

namespace fs = std::filesystem;

namespace {

bool isConfFile(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".conf";
}

std::string commaList(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

void ScanPose::apply(PointTable& table) const {
  for (Vec3& p : table.positions) p = apply(p);
  for (ColumnData& column : table.columns)
    if (column.name == "normal" && column.width == 3)
      for (std::size_t i = 0; i + 2 < column.values.size(); i += 3) {
        const Vec3 n = rotation * Vec3(column.values.at(i), column.values.at(i + 1), column.values.at(i + 2));
        for (int c = 0; c < 3; ++c) column.values.set(i + static_cast<std::size_t>(c), n[c]);
      }
}

std::vector<ScanPose> readScanConf(const fs::path& file) {
  std::istringstream text(readFileBytes(file));
  std::vector<ScanPose> scans;
  std::string line;
  for (std::size_t number = 1; std::getline(text, line); ++number) {
    std::istringstream words(line);
    std::string keyword, name;
    if (!(words >> keyword) || keyword != "bmesh") continue;
    double v[7];
    if (!(words >> name)) throw FormatError(file.string(), "a bmesh line needs a file name and 7 numbers", number);
    // readPoints reads a .conf, so one listing a .conf (itself, say) would recurse
    if (isConfFile(name)) throw FormatError(file.string(), "bmesh " + name + ": a scan is a point file, not a .conf", number);
    for (double& value : v)
      if (!(words >> value)) throw FormatError(file.string(), "bmesh " + name + ": expected tx ty tz qi qj qk qr", number);
    const Eigen::Quaterniond written(v[6], v[3], v[4], v[5]);  // (w, x, y, z)
    if (!(written.norm() > 0)) throw FormatError(file.string(), "bmesh " + name + ": the quaternion is zero", number);
    scans.push_back({file.parent_path() / name, written.normalized().conjugate(), Vec3(v[0], v[1], v[2])});
  }
  if (scans.empty()) throw FormatError(file.string(), "no `bmesh` line: not a Scanalyze .conf file");
  return scans;
}

ExistingScans findExistingScans(const fs::path& file) {
  ExistingScans found;
  std::vector<std::string> missing;
  std::error_code error;
  for (ScanPose& scan : readScanConf(file)) {
    if (fs::exists(scan.file, error))
      found.scans.push_back(std::move(scan));
    else
      missing.push_back(scan.file.filename().string());
  }
  if (found.scans.empty()) throw FormatError(file.string(), "none of the scans it lists exists");
  if (!missing.empty())
    found.missingWarning = std::to_string(missing.size()) + " of the scans " + file.filename().string() +
                           " lists are not there: " + commaList(missing);
  return found;
}

PointTable readConfPoints(const fs::path& file, const ReadOptions& options) {
  ExistingScans found = findExistingScans(file);
  PointTable merged;
  if (!found.missingWarning.empty()) merged.warnings.push_back(std::move(found.missingWarning));
  std::vector<PointTable> scans;
  for (const ScanPose& pose : found.scans) {
    PointTable scan = readPoints(pose.file, options);
    pose.apply(scan);
    for (const std::string& warning : scan.warnings)
      merged.warnings.push_back(pose.file.filename().string() + ": " + warning);
    scans.push_back(std::move(scan));
  }

  // The columns every scan has with one width, in the first scan's order.
  std::vector<std::string> dropped;
  auto drop = [&](const std::string& name) {
    if (std::find(dropped.begin(), dropped.end(), name) == dropped.end()) dropped.push_back(name);
  };
  bool ownScanColumn = false;
  std::vector<ColumnData> kept;
  for (const ColumnData& column : scans.front().columns) {
    if (column.name == kScanColumn) continue;
    bool shared = true;
    ColumnType type = column.type();
    for (const PointTable& scan : scans) {
      const ColumnData* other = scan.find(column.name);
      shared = shared && other && other->width == column.width;
      if (shared) type = commonColumnType(type, other->type());
    }
    if (shared)
      kept.push_back({column.name, column.width, ColumnValues(type)});
    else
      drop(column.name);
  }
  for (const PointTable& scan : scans)
    for (const ColumnData& column : scan.columns) {
      if (column.name == kScanColumn)
        ownScanColumn = true;
      else if (!scans.front().find(column.name))
        drop(column.name);
    }
  if (!dropped.empty())
    merged.warnings.push_back("dropped the columns not all scans share (by name and width): " + commaList(dropped));
  if (ownScanColumn)
    merged.warnings.push_back(std::string("dropped the scans' own '") + kScanColumn +
                              "' column: the merged cloud numbers its scans there");

  std::size_t pointCount = 0;
  for (const PointTable& scan : scans) pointCount += scan.positions.size();
  merged.positions.reserve(pointCount);
  for (ColumnData& column : kept) column.values.resize(pointCount * static_cast<std::size_t>(column.width));
  std::vector<std::int32_t> scanIndex;
  scanIndex.reserve(pointCount);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const PointTable& scan = scans[s];
    const std::size_t base = merged.positions.size();
    for (ColumnData& column : kept) {
      const ColumnValues& values = scan.find(column.name)->values;
      const std::size_t first = base * static_cast<std::size_t>(column.width);
      for (std::size_t v = 0; v < values.size(); ++v) column.values.set(first + v, values.at(v));
    }
    for (std::size_t f = 0; f < scan.faceCount(); ++f) {
      std::vector<Index> corners(scan.faceIndices.begin() + static_cast<std::ptrdiff_t>(scan.faceOffsets[f]),
                                 scan.faceIndices.begin() + static_cast<std::ptrdiff_t>(scan.faceOffsets[f + 1]));
      for (Index& corner : corners) corner += static_cast<Index>(base);
      merged.addFace(corners);
    }
    merged.positions.insert(merged.positions.end(), scan.positions.begin(), scan.positions.end());
    scanIndex.insert(scanIndex.end(), scan.positions.size(), static_cast<std::int32_t>(s));
  }
  merged.columns = std::move(kept);
  merged.columns.push_back({kScanColumn, 1, ColumnValues(std::move(scanIndex))});
  return merged;
}

std::vector<std::string> probeConfColumns(const fs::path& file, const ReadOptions& options) {
  const ExistingScans found = findExistingScans(file);
  std::vector<std::vector<std::string>> scanColumns;
  for (const ScanPose& pose : found.scans) scanColumns.push_back(probeColumns(pose.file, options));
  std::vector<std::string> columns;
  for (const std::string& name : scanColumns.front())
    if (name != kScanColumn && std::all_of(scanColumns.begin() + 1, scanColumns.end(), [&](const auto& other) {
          return std::find(other.begin(), other.end(), name) != other.end();
        }))
      columns.push_back(name);
  columns.emplace_back(kScanColumn);
  return columns;
}

}  // namespace pcflow
