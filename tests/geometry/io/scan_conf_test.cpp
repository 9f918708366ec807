// readScanConf: the bmesh lines and their poses, errors with line numbers,
// and the shared bun.conf aligning bun045 onto bun000; readPoints on a .conf:
// the scans merged into one cloud with a `scan` column.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numbers>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/scan_conf.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "support/data.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

TEST_CASE("readScanConf reads every bmesh line with its pose", "[io]") {
  TempDir dir;
  // qk = qr = sqrt(1/2) is a quarter turn about z, applied inverted (a
  // clockwise quarter turn), then the shift
  writeFile(dir / "model.conf",
            "camera 0 0 1 0 0 0 1\nbmesh a.ply 0 0 0 0 0 0 1\nbmesh scans/b.ply 1 2 3 0 0 0.70710678 0.70710678\n");
  const auto scans = readScanConf(dir / "model.conf");
  REQUIRE(scans.size() == 2);
  CHECK(scans[0].file == dir / "a.ply");
  CHECK(scans[1].file == dir / "scans/b.ply");
  CHECK((scans[0].apply(Vec3(1, 2, 3)) - Vec3(1, 2, 3)).norm() < 1e-15);
  CHECK((scans[1].apply(Vec3(1, 0, 0)) - Vec3(1, 1, 3)).norm() < 1e-8);
}

TEST_CASE("readScanConf reports bad lines and files without scans", "[io][bad_input]") {
  TempDir dir;
  writeFile(dir / "short.conf", "bmesh a.ply 0 0 0 0 0 0 1\nbmesh b.ply 1 2 3\n");
  const FormatError error = formatErrorOf([&] { readScanConf(dir / "short.conf"); });
  CHECK(error.line() == 2);
  CHECK_THAT(error.what(), Contains("b.ply") && Contains("qr"));
  writeFile(dir / "zero.conf", "bmesh a.ply 0 0 0 0 0 0 0\n");
  CHECK_THAT(formatErrorOf([&] { readScanConf(dir / "zero.conf"); }).what(), Contains("zero"));
  writeFile(dir / "none.conf", "camera 0 0 0 0 0 0 1\n");
  CHECK_THAT(formatErrorOf([&] { readScanConf(dir / "none.conf"); }).what(), Contains("not a Scanalyze"));
  // readPoints reads a .conf, so one listing itself would never end
  writeFile(dir / "self.conf", "bmesh a.ply 0 0 0 0 0 0 1\nbmesh self.conf 0 0 0 0 0 0 1\n");
  const FormatError self = formatErrorOf([&] { readScanConf(dir / "self.conf"); });
  CHECK(self.line() == 2);
  CHECK_THAT(self.what(), Contains("not a .conf"));
}

namespace {

// Two scans around a missing one: a.ply (2 points, float normals and an
// `intensity` b lacks) shifted by (1, 2, 3); c.ply, not there; b.xyz (2
// points with normals) turned by the written quarter turn about z, applied
// inverted: (x, y, z) -> (y, -x, z), then shifted by (0, 0, 5).
void writeTwoScans(const TempDir& dir) {
  writeFile(dir / "a.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
            "property float nx\nproperty float ny\nproperty float nz\nproperty float intensity\nend_header\n"
            "1 0 0 1 0 0 7\n0 1 0 0 1 0 8\n");
  writeFile(dir / "b.xyz", "1 0 0 1 0 0\n0 0 1 0 0 1\n");
  writeFile(dir / "model.conf",
            "camera 0 0 1 0 0 0 1\nbmesh a.ply 1 2 3 0 0 0 1\nbmesh c.ply 0 0 0 0 0 0 1\n"
            "bmesh b.xyz 0 0 5 0 0 0.70710678 0.70710678\n");
}

Vec3 row(const ColumnData& column, std::size_t i) {
  return {column.values[3 * i], column.values[3 * i + 1], column.values[3 * i + 2]};
}

}  // namespace

TEST_CASE("readPoints reads a .conf as its scans moved, merged and numbered", "[io]") {
  TempDir dir;
  writeTwoScans(dir);
  const PointTable table = readPoints(dir / "model.conf");
  // The quaternion (0, 0, s, s) normalises to exactly (0, 0, √½, √½): the
  // rotation is exact to rounding, a few 1e-16.
  const std::vector<Vec3> positions{{2, 2, 3}, {1, 3, 3}, {0, -1, 5}, {0, 0, 6}};
  const std::vector<Vec3> normals{{1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  REQUIRE(table.positions.size() == 4);
  const ColumnData* normal = table.find("normal");
  const ColumnData* scan = table.find("scan");
  REQUIRE(normal);
  REQUIRE(scan);
  CHECK(normal->type() == ColumnType::f64);  // a's float and b's double: double
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("point " << i);
    CHECK((table.positions[i] - positions[i]).norm() < 1e-12);
    CHECK((row(*normal, i) - normals[i]).norm() < 1e-12);
  }
  // b is the second scan read: c.ply, listed between them, is not there
  CHECK(scan->type() == ColumnType::i32);
  CHECK(scan->values.toDoubles() == std::vector<double>{0, 0, 1, 1});
  CHECK(table.find("intensity") == nullptr);
  REQUIRE(table.columns.size() == 2);
  REQUIRE(table.warnings.size() == 2);
  CHECK_THAT(table.warnings[0], Contains("not there: c.ply"));
  CHECK_THAT(table.warnings[1], Contains("dropped the columns") && Contains("intensity"));
}

TEST_CASE("probeColumns of a .conf gives the columns its scans share, and scan", "[io]") {
  TempDir dir;
  writeTwoScans(dir);
  CHECK(probeColumns(dir / "model.conf") == std::vector<std::string>{"normal", "scan"});
}

TEST_CASE("a .conf whose scans are all missing is an error", "[io][bad_input]") {
  TempDir dir;
  writeFile(dir / "gone.conf", "bmesh a.ply 0 0 0 0 0 0 1\nbmesh b.ply 0 0 0 0 0 0 1\n");
  CHECK_THAT(formatErrorOf([&] { readPoints(dir / "gone.conf"); }).what(), Contains("none of the scans it lists exists"));
  CHECK_THAT(formatErrorOf([&] { probeColumns(dir / "gone.conf"); }).what(), Contains("none of the scans it lists exists"));
}

TEST_CASE("a .conf's scans are read with the caller's options", "[io][bad_input]") {
  TempDir dir;
  writeFile(dir / "nan.xyz", "0 0 0\nnan 0 0\n1 0 0\n");
  writeFile(dir / "model.conf", "bmesh nan.xyz 0 0 0 0 0 0 1\n");
  CHECK_THAT(formatErrorOf([&] { readPoints(dir / "model.conf"); }).what(), Contains("non-finite"));
  const PointTable dropped = readPoints(dir / "model.conf", {.dropInvalid = true});
  CHECK(dropped.positions.size() == 2);
  REQUIRE(dropped.warnings.size() == 1);
  CHECK_THAT(dropped.warnings[0], Contains("nan.xyz: dropped 1 point"));
}

TEST_CASE("filesAlsoRead names a .conf's scans, missing ones too", "[io]") {
  TempDir dir;
  writeTwoScans(dir);
  CHECK(filesAlsoRead(dir / "model.conf") ==
        std::vector<std::filesystem::path>{dir / "a.ply", dir / "c.ply", dir / "b.xyz"});
  CHECK(filesAlsoRead(dir / "a.ply").empty());
}

TEST_CASE("bun.conf moves bun045 onto bun000 where the two scans overlap", "[io]") {
  PCFLOW_REQUIRE_DATA(data);
  const auto scans = readScanConf(data / "bun.conf");
  REQUIRE(scans.size() == 10);
  REQUIRE(scans[1].file.filename() == "bun045.ply");
  const PointTable reference = readPoints(data / "bun000.ply");
  const PointTable moving = readPoints(data / "bun045.ply");
  const KdTree tree(reference.positions);
  // The fraction of bun045's points within 1 mm (about twice the scans'
  // spacing) of a bun000 point: measured 91% aligned (0.3% with the
  // quaternion applied as written, not conjugated), 4% as read.
  auto closeFraction = [&](auto&& place) {
    std::size_t close = 0;
    std::vector<Index> index;
    std::vector<double> sqDistance;
    for (const Vec3& p : moving.positions) {
      tree.knn(place(p), 1, index, sqDistance);
      close += sqDistance[0] < 1e-6 ? 1 : 0;
    }
    return static_cast<double>(close) / static_cast<double>(moving.positions.size());
  };
  const double aligned = closeFraction([&](const Vec3& p) { return scans[1].apply(p); });
  const double raw = closeFraction([](const Vec3& p) { return p; });
  INFO("aligned " << aligned << ", as read " << raw);
  CHECK(aligned > 0.8);
  CHECK(raw < 0.1);
}

TEST_CASE("bun.conf reads as bun000 and bun045 merged", "[io]") {
  PCFLOW_REQUIRE_DATA(data);
  const PointTable merged = readPoints(data / "bun.conf");
  const PointTable bun000 = readPoints(data / "bun000.ply");
  const PointTable bun045 = readPoints(data / "bun045.ply");
  REQUIRE(bun000.positions.size() == 40256);
  REQUIRE(bun045.positions.size() == 40097);
  REQUIRE(merged.positions.size() == 40256 + 40097);
  const ColumnData* scan = merged.find("scan");
  REQUIRE(scan);
  const std::vector<double> scans = scan->values.toDoubles();
  CHECK(std::count(scans.begin(), scans.begin() + 40256, 0.0) == 40256);
  CHECK(std::count(scans.begin() + 40256, scans.end(), 1.0) == 40097);
  // bun000's pose is the identity; bun045 lands where its pose puts it
  const ScanPose pose045 = readScanConf(data / "bun.conf")[1];
  CHECK(merged.positions[0] == bun000.positions[0]);
  CHECK(merged.positions[40255] == bun000.positions[40255]);
  // (the same arithmetic, to rounding: the compiler may fuse it differently)
  CHECK((merged.positions[40256] - pose045.apply(bun045.positions[0])).norm() < 1e-15);
  CHECK((merged.positions.back() - pose045.apply(bun045.positions.back())).norm() < 1e-15);
  // the scans hold x y z only; the eight scans not in the folder are named
  CHECK(merged.columns.size() == 1);
  CHECK_THAT(merged.warnings.at(0), Contains("8 of the scans bun.conf lists are not there") && Contains("ear_back.ply"));
  CHECK(probeColumns(data / "bun.conf") == std::vector<std::string>{"scan"});
}
