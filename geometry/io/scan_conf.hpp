// Scanalyze `.conf` files (the Stanford scans' bun.conf): which range scans
// make up a model, each with its rigid pose in the model's frame.
//
//   camera tx ty tz qi qj qk qr        (the viewer's camera: ignored)
//   bmesh bun045.ply tx ty tz qi qj qk qr
//
// A scan's point p lands at R p + t in the model, t = (tx, ty, tz) and R the
// inverse of the rotation of the unit quaternion qr + qi i + qj j + qk k as
// written: Scanalyze's convention, checked on bun.conf, where it puts 91% of
// bun045's points within 1 mm of bun000's (the quaternion as written: 0.3%).
//
// readPoints reads a .conf as one cloud (readConfPoints); `pcflow render`
// and `pcflow view` show its scans one by one (scene_file.hpp).
#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct ScanPose {
  std::filesystem::path file;   // as listed, resolved against the .conf's folder
  Eigen::Quaterniond rotation;  // R: normalised, the written quaternion's conjugate
  Vec3 translation;

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  // The scan's table moved into the model's frame: every position by the
  // pose, a `normal` column by the rotation only.
  void apply(PointTable& table) const;
};

// Every `bmesh` line, in file order. FormatError (file:line) for a line with
// too few numbers or a zero quaternion or naming another .conf, and for a
// file with no scan.
std::vector<ScanPose> readScanConf(const std::filesystem::path& file);

// The scans of a .conf whose files exist, in file order, and a warning
// naming the others ("2 of the scans bun.conf lists are not there: a.ply,
// b.ply"; empty when all are). FormatError when none exists.
struct ExistingScans {
  std::vector<ScanPose> scans;
  std::string missingWarning;
};
ExistingScans findExistingScans(const std::filesystem::path& file);

// The column a merged .conf gives each point: the position of its scan among
// the scans read (those that exist), 0-based.
inline constexpr const char* kScanColumn = "scan";

// A .conf as one cloud: its existing scans, each read by readPoints with
// `options` and moved into the model's frame, concatenated in file order
// (faces too), plus the i32 column `scan`. Only the columns every scan has
// with the same width are kept, in the type that holds them all
// (commonColumnType); a warning names the others. A scan's own `scan` column
// gives way to the merged one, with a warning. The warnings of a scan's
// reading come prefixed with its file name. FormatError as findExistingScans
// and readPoints.
PointTable readConfPoints(const std::filesystem::path& file, const ReadOptions& options = {});

// The columns readConfPoints gives, from the headers of the existing scans
// (probeColumns): the names they all share, then `scan`. A column the scans
// share with different widths is reported though reading drops it.
std::vector<std::string> probeConfColumns(const std::filesystem::path& file, const ReadOptions& options = {});

}  // namespace pcflow
