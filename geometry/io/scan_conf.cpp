#include "pcflow/geometry/io/scan_conf.hpp"

#include <sstream>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

std::vector<ScanPose> readScanConf(const std::filesystem::path& file) {
  std::istringstream text(readFileBytes(file));
  std::vector<ScanPose> scans;
  std::string line;
  for (std::size_t number = 1; std::getline(text, line); ++number) {
    std::istringstream words(line);
    std::string keyword, name;
    if (!(words >> keyword) || keyword != "bmesh") continue;
    double v[7];
    if (!(words >> name)) throw FormatError(file.string(), "a bmesh line needs a file name and 7 numbers", number);
    for (double& value : v)
      if (!(words >> value)) throw FormatError(file.string(), "bmesh " + name + ": expected tx ty tz qi qj qk qr", number);
    const Eigen::Quaterniond written(v[6], v[3], v[4], v[5]);  // (w, x, y, z)
    if (!(written.norm() > 0)) throw FormatError(file.string(), "bmesh " + name + ": the quaternion is zero", number);
    scans.push_back({file.parent_path() / name, written.normalized().conjugate(), Vec3(v[0], v[1], v[2])});
  }
  if (scans.empty()) throw FormatError(file.string(), "no `bmesh` line: not a Scanalyze .conf file");
  return scans;
}

}  // namespace pcflow
