// readSceneFile: point files with their sibling normals, .normals files
// drawn on their points, and .conf files as their scans, moved.
#include <catch2/catch.hpp>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/scene_file.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using pcflow::test::formatErrorOf;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace {

const ColumnData* column(const PointTable& table, const std::string& name) {
  for (const auto& c : table.columns)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("a point file gets its sibling .normals, and a .normals file gives its points", "[io]") {
  TempDir dir;
  writeFile(dir / "scan.xyz", "0 0 0\n1 0 0\n");
  writeFile(dir / "scan.normals", "0 0 1\n0 1 0\n");
  for (const char* name : {"scan.xyz", "scan.normals"}) {
    INFO(name);
    const auto clouds = readSceneFile(dir / name);
    REQUIRE(clouds.size() == 1);
    CHECK(clouds[0].name == "scan.xyz");
    const ColumnData* normal = column(clouds[0].table, "normal");
    REQUIRE(normal);
    CHECK(normal->values.toDoubles() == std::vector<double>{0, 0, 1, 0, 1, 0});
    CHECK_THAT(clouds[0].notes.at(0), Contains("scan.normals"));
  }
  // a sibling with another row count is left out, with a warning
  writeFile(dir / "other.xyz", "0 0 0\n1 0 0\n2 0 0\n");
  writeFile(dir / "other.normals", "0 0 1\n");
  const auto other = readSceneFile(dir / "other.xyz");
  CHECK(column(other[0].table, "normal") == nullptr);
  CHECK_THAT(other[0].table.warnings.at(0), Contains("not one row per point"));
  writeFile(dir / "alone.normals", "0 0 1\n");
  CHECK_THAT(formatErrorOf([&] { readSceneFile(dir / "alone.normals"); }).what(), Contains("no point file"));
}

TEST_CASE("a .conf gives the scans that exist, moved by their poses, and names the missing ones", "[io]") {
  TempDir dir;
  writeFile(dir / "a.xyz", "1 0 0 1 0 0\n");
  // a.xyz shifted by (0, 0, 5) and turned by a (written) quarter turn about z;
  // b.xyz is not there
  writeFile(dir / "model.conf", "bmesh a.xyz 0 0 5 0 0 0.70710678 0.70710678\nbmesh b.xyz 0 0 0 0 0 0 1\n");
  const auto clouds = readSceneFile(dir / "model.conf");
  REQUIRE(clouds.size() == 1);
  CHECK(clouds[0].name == "a.xyz");
  CHECK((clouds[0].table.positions[0] - Vec3(0, -1, 5)).norm() < 1e-8);
  const ColumnData* normal = column(clouds[0].table, "normal");
  REQUIRE(normal);
  CHECK((Vec3(normal->values[0], normal->values[1], normal->values[2]) - Vec3(0, -1, 0)).norm() < 1e-8);
  CHECK_THAT(clouds[0].table.warnings.at(0), Contains("b.xyz"));
  writeFile(dir / "empty.conf", "bmesh c.xyz 0 0 0 0 0 0 1\n");
  CHECK_THAT(formatErrorOf([&] { readSceneFile(dir / "empty.conf"); }).what(), Contains("none of the scans"));
}
