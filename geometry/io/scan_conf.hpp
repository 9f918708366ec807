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
#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct ScanPose {
  std::filesystem::path file;   // as listed, resolved against the .conf's folder
  Eigen::Quaterniond rotation;  // R: normalised, the written quaternion's conjugate
  Vec3 translation;

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

// Every `bmesh` line, in file order. FormatError (file:line) for a line with
// too few numbers or a zero quaternion, and for a file with no scan.
std::vector<ScanPose> readScanConf(const std::filesystem::path& file);

}  // namespace pcflow
