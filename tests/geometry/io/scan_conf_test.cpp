// readScanConf: the bmesh lines and their poses, errors with line numbers,
// and the shared bun.conf aligning bun045 onto bun000.
#include <catch2/catch.hpp>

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
