// graph/point_cloud.hpp: shared column buffers, the canonical serialization
// and digest, and the tolerance-aware compare of snapshot checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/value.hpp"

using namespace pcflow;

namespace {

// Four points of a unit square at z = 0, with a unit normal (+z), an integer
// label and a real curvature column.
PointCloud square() {
  PointCloud cloud({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  return cloud.with(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, 1))))
      .with(Column::typed("label", 1, std::vector<std::int32_t>{0, 1, 2, 3}))
      .with(Column::scalars("curvature", {0.5, 0.25, 0.125, 1.0}));
}

std::string bytesOf(const PointCloud& cloud) {
  ByteWriter out;
  serializeValue(cloud, out);
  return out.release();
}

PointCloud readBack(const std::string& bytes) {
  ByteReader in(bytes);
  auto value = deserializeValue(TypeTag<PointCloud>{}, in);
  in.expectEnd();
  return *std::static_pointer_cast<const PointCloud>(value);
}

CompareReport compare(const PointCloud& expected, const PointCloud& actual, CompareTolerance tolerance = {}) {
  return compareValues(expected, actual, tolerance);
}

std::string allDifferences(const CompareReport& report) {
  std::string text;
  for (const auto& line : report.differences) text += line + "\n";
  return text;
}

}  // namespace

TEST_CASE("PointCloud: with() shares every buffer and keeps columns sorted by name", "[graph]") {
  const PointCloud base = square();
  const Column extra = Column::scalars("area", {1, 1, 1, 1});
  const PointCloud added = base.with(extra);
  // positions and the other columns are the same buffers, not copies
  CHECK(added.sharedPositions().get() == base.sharedPositions().get());
  CHECK(added.column("normal").values().data() == base.column("normal").values().data());
  CHECK(added.column("area").values().data() == extra.values().data());
  CHECK(added.columnNames() == std::vector<std::string>{"area", "curvature", "label", "normal"});
  CHECK(base.columnNames() == std::vector<std::string>{"curvature", "label", "normal"});  // unchanged

  // replacing keeps one column of that name
  const PointCloud replaced = added.with(Column::scalars("area", {2, 2, 2, 2}));
  CHECK(replaced.columns().size() == 4);
  CHECK(replaced.scalars("area")[0] == 2.0);

  // renamed() shares the buffer under the new name
  const Column renamed = extra.renamed("weight");
  CHECK(renamed.name() == "weight");
  CHECK(renamed.values().data() == extra.values().data());

  const PointCloud moved = base.withPositions({Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)});
  CHECK(moved.column("label").values().data() == base.column("label").values().data());
  CHECK(moved.positions()[0].z() == 1.0);
  CHECK(base.positions()[0].z() == 0.0);

  CHECK(base.without("label").columnNames() == std::vector<std::string>{"curvature", "normal"});
  CHECK(base.without("absent").columns().size() == 3);
}

TEST_CASE("PointCloud: columns with the wrong row count are rejected", "[graph]") {
  const PointCloud cloud = square();
  CHECK_THROWS_WITH(cloud.with(Column::scalars("short", {1, 2, 3})),
                    "column 'short' has 3 rows; the cloud has 4 points");
  CHECK_THROWS_AS(cloud.with(Column::vectors("normal", std::vector<Vec3>(5, Vec3::Zero()))), std::invalid_argument);
  CHECK_THROWS_AS(cloud.withPositions({Vec3::Zero()}), std::invalid_argument);
  CHECK_THROWS_AS(PointCloud(std::make_shared<const std::vector<Vec3>>(2, Vec3::Zero()),
                             {Column::scalars("x", {1, 2, 3})}),
                  std::invalid_argument);
  CHECK_THROWS_WITH(Column::fromValues("c", 0, ColumnValues()), Catch::Contains("width must be at least 1"));
  CHECK_THROWS_WITH(Column::typed("c", 3, std::vector<double>{1, 2}), Catch::Contains("not a multiple of its width"));
}

TEST_CASE("PointCloud: a missing column's error lists the columns there are", "[graph]") {
  const PointCloud cloud = square();
  CHECK_THROWS_WITH(cloud.column("kmin"), "the cloud has no column 'kmin' (it has: curvature, label, normal)");
  CHECK_THROWS_WITH(PointCloud({Vec3::Zero()}).column("normal"), "the cloud has no column 'normal' (it has: none)");
  CHECK(cloud.find("kmin") == nullptr);
  CHECK(cloud.has("normal"));
  // scalars() and vectors() check the width
  CHECK_THROWS_WITH(cloud.scalars("normal"), "column 'normal' has width 3, not 1");
  CHECK_THROWS_WITH(cloud.vectors("label"), "column 'label' has width 1, not 3");
  CHECK(cloud.vectors("normal")[2] == Vec3(0, 0, 1));
  CHECK(cloud.column("label").integer());
  CHECK(cloud.column("label").at(3) == 3.0);
}

TEST_CASE("PointCloud: serialize then deserialize gives an equal cloud", "[graph]") {
  for (const PointCloud& cloud : {square(), PointCloud(), PointCloud({Vec3(1, 2, 3)})}) {
    const PointCloud back = readBack(bytesOf(cloud));
    CHECK(digestValue(back) == digestValue(cloud));
    CHECK(compare(cloud, back).equal);
    CHECK(back.columnNames() == cloud.columnNames());
    CHECK(back.size() == cloud.size());
    for (const auto& column : cloud.columns()) {
      CHECK(back.column(column.name()).type() == column.type());
      CHECK(back.column(column.name()).width() == column.width());
    }
  }
  // through the type-erased TypeInfo, as the disk cache does
  const Value value = Value::of(square());
  ByteWriter out;
  value.type().serialize(value.raw(), out);
  ByteReader in(out.bytes());
  const Value back(value.type(), value.type().deserialize(in));
  CHECK(back.digest() == value.digest());
  CHECK(value.typeName() == "PointCloud");
  CHECK(value.byteSize() == 4 * 3 * 8 + 4 * 3 * 8 + 4 * 4 + 4 * 8);  // positions, normal, i32 label, curvature
}

TEST_CASE("PointCloud: the digest changes with any single value, name or column", "[graph]") {
  const PointCloud base = square();
  const Digest reference = digestValue(base);
  CHECK(digestValue(square()) == reference);  // deterministic

  std::vector<Vec3> positions(base.positions().begin(), base.positions().end());
  positions[2].y() = std::nextafter(1.0, 2.0);  // one ulp
  CHECK(digestValue(base.withPositions(positions)) != reference);

  CHECK(digestValue(base.with(Column::scalars("curvature", {0.5, 0.25, 0.125, 1.0000001}))) != reference);
  CHECK(digestValue(base.with(Column::scalars("label", {0, 1, 2, 3}))) != reference);
  CHECK(digestValue(base.without("curvature").with(base.column("curvature").renamed("curvatures"))) != reference);
  CHECK(digestValue(base.without("curvature")) != reference);
  CHECK(digestValue(base.with(Column::scalars("zero", {0, 0, 0, 0}))) != reference);
  // the same values split into other columns
  CHECK(digestValue(PointCloud({Vec3::Zero()}).with(Column::scalars("ab", {1})).with(Column::scalars("c", {2}))) !=
        digestValue(PointCloud({Vec3::Zero()}).with(Column::scalars("a", {1})).with(Column::scalars("bc", {2}))));
  // -0.0 and 0.0 are different bytes: the digest is of the exact serialization
  positions[2].y() = 1;
  positions[0].x() = -0.0;
  CHECK(digestValue(base.withPositions(positions)) != reference);
}

TEST_CASE("PointCloud: the digest does not depend on the order columns were added", "[graph]") {
  const PointCloud plain({Vec3(0, 0, 0), Vec3(1, 0, 0)});
  const Column a = Column::scalars("a", {1, 2});
  const Column b = Column::vectors("b", {Vec3(0, 0, 1), Vec3(0, 1, 0)});
  const Column c = Column::typed("c", 1, std::vector<std::int32_t>{3, 4});
  const PointCloud abc = plain.with(a).with(b).with(c);
  const PointCloud cba = plain.with(c).with(b).with(a);
  CHECK(digestValue(abc) == digestValue(cba));
  CHECK(bytesOf(abc) == bytesOf(cba));
}

TEST_CASE("PointCloud: truncated or inconsistent bytes throw CorruptData", "[graph]") {
  const std::string bytes = bytesOf(square());
  // every proper prefix is truncated somewhere
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    INFO("prefix of " << size << " of " << bytes.size() << " bytes");
    ByteReader in(std::string_view(bytes).substr(0, size));
    CHECK_THROWS_AS(deserializeValue(TypeTag<PointCloud>{}, in), CorruptData);
  }

  auto withCount = [&](std::size_t at, std::uint64_t count) {
    std::string corrupt = bytes;
    std::memcpy(corrupt.data() + at, &count, sizeof count);
    return corrupt;
  };
  // a huge point count: refused before allocating
  CHECK_THROWS_AS(readBack(withCount(0, std::uint64_t{1} << 60)), CorruptData);
  CHECK_THROWS_AS(readBack(withCount(0, ~std::uint64_t{0})), CorruptData);
  // a huge column count runs out of bytes
  const std::size_t columnsAt = 8 + 4 * sizeof(Vec3);
  CHECK_THROWS_AS(readBack(withCount(columnsAt, std::uint64_t{1} << 62)), CorruptData);
  // a huge name length
  CHECK_THROWS_AS(readBack(withCount(columnsAt + 8, std::uint64_t{1} << 40)), CorruptData);
  // the first column ("curvature": 8-byte size + 9 chars), then its width
  const std::size_t widthAt = columnsAt + 8 + 8 + 9;
  std::string badWidth = bytes;
  const std::int32_t zero = 0;
  std::memcpy(badWidth.data() + widthAt, &zero, sizeof zero);
  CHECK_THROWS_AS(readBack(badWidth), CorruptData);
  const std::int32_t three = 3;  // 4 values no longer fit 4 points of width 3
  std::memcpy(badWidth.data() + widthAt, &three, sizeof three);
  CHECK_THROWS_WITH(readBack(badWidth), "column 'curvature' does not match the point count");
  // trailing bytes are noticed by the reader
  CHECK_THROWS_AS(readBack(bytes + "x"), CorruptData);
}

TEST_CASE("PointCloud compare: identical clouds are equal", "[graph]") {
  const CompareReport report = compare(square(), square());
  CHECK(report.equal);
  CHECK(report.differences.empty());
}

TEST_CASE("PointCloud compare: a moved position is reported with its index", "[graph]") {
  const PointCloud expected = square();
  std::vector<Vec3> positions(expected.positions().begin(), expected.positions().end());
  // the diagonal is sqrt(2); a move of 1e-6 is 7.1e-7 diagonals
  positions[2] += Vec3(0, 0, 1e-6);
  const PointCloud moved = expected.withPositions(positions);

  const CompareReport strict = compare(expected, moved);
  REQUIRE_FALSE(strict.equal);
  REQUIRE(strict.differences.size() == 1);
  CHECK_THAT(strict.differences[0], Catch::StartsWith("positions: 1 of 4 differ by more than 1e-09 x diagonal"));
  CHECK_THAT(strict.differences[0], Catch::Contains("#2 (7.07107e-07 x diagonal)"));

  CompareTolerance loose;
  loose.position = 1e-6;
  CHECK(compare(expected, moved, loose).equal);
}

TEST_CASE("PointCloud compare: worst offenders come first, at most five", "[graph]") {
  const std::size_t n = 10;
  std::vector<Vec3> base(n), moved(n);
  for (std::size_t i = 0; i < n; ++i) {
    base[i] = Vec3(static_cast<double>(i), 0, 0);
    moved[i] = base[i] + Vec3(0, 1e-3 * static_cast<double>(i + 1), 0);  // point 9 moves most
  }
  const CompareReport report = compare(PointCloud(base), PointCloud(moved));
  REQUIRE(report.differences.size() == 1);
  const std::string& line = report.differences[0];
  CHECK_THAT(line, Catch::Contains("10 of 10 differ"));
  CHECK(line.find("#9") < line.find("#8"));
  CHECK(line.find("#5") != std::string::npos);
  CHECK(line.find("#4 ") == std::string::npos);
}

TEST_CASE("PointCloud compare: unit-vector columns by angle, sign-free when asked", "[graph]") {
  const PointCloud expected = square();
  const PointCloud flipped = expected.with(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, -1))));
  const CompareReport oriented = compare(expected, flipped);
  REQUIRE_FALSE(oriented.equal);
  CHECK_THAT(allDifferences(oriented), Catch::Contains("column 'normal': 4 of 4 differ") &&
                                           Catch::Contains("(180 deg)"));

  CompareTolerance signFree;
  signFree.signFreeVectors = true;
  CHECK(compare(expected, flipped, signFree).equal);

  // a 1 degree tilt fails even sign-free, and passes a 2 degree tolerance
  const double angle = 1.0 * 3.14159265358979323846 / 180.0;
  const PointCloud tilted =
      expected.with(Column::vectors("normal", std::vector<Vec3>(4, Vec3(std::sin(angle), 0, -std::cos(angle)))));
  CHECK_FALSE(compare(expected, tilted, signFree).equal);
  signFree.angleDegrees = 2;
  CHECK(compare(expected, tilted, signFree).equal);
}

TEST_CASE("PointCloud compare: integer columns exactly, real columns within the relative tolerance", "[graph]") {
  const PointCloud expected = square();
  const CompareReport label = compare(expected, expected.with(Column::typed("label", 1, std::vector<std::int32_t>{0, 1, 2, 4})));
  REQUIRE_FALSE(label.equal);
  CHECK_THAT(allDifferences(label), Catch::Contains("column 'label': 1 of 4 differ by more than 0 (integers)") &&
                                        Catch::Contains("#3 (1)"));
  CompareTolerance loose;
  loose.relative = 0.5;  // never loosens an integer column
  CHECK_FALSE(compare(expected, expected.with(Column::typed("label", 1, std::vector<std::int32_t>{0, 1, 2, 4})), loose).equal);

  // 1 + 1e-12 is within the default relative 1e-9; 1 + 1e-6 is not
  CHECK(compare(expected, expected.with(Column::scalars("curvature", {0.5, 0.25, 0.125, 1 + 1e-12}))).equal);
  CHECK_FALSE(compare(expected, expected.with(Column::scalars("curvature", {0.5, 0.25, 0.125, 1 + 1e-6}))).equal);
  // NaN equals NaN (an undefined estimate stays undefined), but not a number
  const PointCloud withNan = expected.with(Column::scalars("curvature", {0.5, 0.25, 0.125, std::nan("")}));
  CHECK(compare(withNan, withNan).equal);
  CHECK_FALSE(compare(expected, withNan).equal);
  CHECK_FALSE(compare(withNan, expected).equal);
  // the integer flag itself
  CHECK_FALSE(compare(expected, expected.with(Column::scalars("label", {0, 1, 2, 3}))).equal);
}

TEST_CASE("PointCloud compare: different sizes or column sets fail at once", "[graph]") {
  const PointCloud expected = square();
  const CompareReport count = compare(expected, PointCloud({Vec3::Zero()}));
  REQUIRE(count.differences.size() == 1);
  CHECK(count.differences[0] == "point count: expected 4, got 1");
  const CompareReport columns = compare(expected, expected.without("label"));
  REQUIRE(columns.differences.size() == 1);
  CHECK(columns.differences[0] == "columns: expected [curvature, label, normal], got [curvature, normal]");
}

TEST_CASE("PointCloud compare: points are matched by their origin column when both have one", "[graph]") {
  const PointCloud expected = PointCloud({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)})
                                  .with(Column::typed("origin", 1, std::vector<std::int32_t>{10, 11, 12}));
  const PointCloud shuffled = PointCloud({Vec3(0, 1, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)})
                                  .with(Column::typed("origin", 1, std::vector<std::int32_t>{12, 10, 11}));
  CHECK(compare(expected, shuffled).equal);
  // without origin, order is identity: the same shuffle fails
  CHECK_FALSE(compare(expected.without("origin"), shuffled.without("origin")).equal);
}

TEST_CASE("PointCloud summary: counts, bounds, centroid and per-column statistics", "[graph]") {
  const PointCloud cloud = square().with(Column::scalars("score", {1, std::nan(""), 3, 5}));
  const nlohmann::json summary = summarizeValue(cloud);
  CHECK(summary["points"] == 4);
  CHECK(summary["bbox_min"] == nlohmann::json::array({0.0, 0.0, 0.0}));
  CHECK(summary["bbox_max"] == nlohmann::json::array({1.0, 1.0, 0.0}));
  CHECK(summary["centroid"] == nlohmann::json::array({0.5, 0.5, 0.0}));
  // covariance of the square's corners: diag(1/4, 1/4, 0), eigenvalues ascending
  CHECK(summary["covariance_eigenvalues"][0].get<double>() == Approx(0.0).margin(1e-15));
  CHECK(summary["covariance_eigenvalues"][2].get<double>() == Approx(0.25));
  const nlohmann::json& score = summary["columns"]["score"];
  CHECK(score["non_finite"] == 1);
  CHECK(score["min"][0] == 1.0);
  CHECK(score["max"][0] == 5.0);
  CHECK(score["mean"][0] == 3.0);
  CHECK(summary["columns"]["label"]["type"] == "i32");
  CHECK(summary["columns"]["normal"]["width"] == 3);
  // an empty cloud has no bounds, and the summary is still valid JSON
  const nlohmann::json empty = summarizeValue(PointCloud());
  CHECK(empty["points"] == 0);
  CHECK_FALSE(empty.contains("bbox_min"));
}

TEST_CASE("PointCloud: typed columns keep their type through serialize, digest, compare and byteSize", "[graph][columns]") {
  const std::vector<Vec3> positions{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const PointCloud cloud = PointCloud(positions)
                               .with(Column::typed("status", 1, std::vector<std::uint8_t>{0, 1, 2}))
                               .with(Column::typed("label", 1, std::vector<std::int32_t>{-7, 0, 2147483647}))
                               .with(Column::typed("weight", 1, std::vector<float>{0.1f, 0.5f, 3e-39f}))
                               .with(Column::scalars("h", {0.1, 0.2, 0.3}));
  const PointCloud back = readBack(bytesOf(cloud));
  CHECK(back.column("status").as<std::uint8_t>()[2] == 2);
  CHECK(back.column("label").as<std::int32_t>()[0] == -7);
  CHECK(back.column("weight").as<float>()[2] == 3e-39f);  // a subnormal float, bit for bit
  CHECK(digestValue(back) == digestValue(cloud));
  // one byte a status, four a label or float, eight a double; positions 24 a point
  CHECK(byteSizeOf(cloud) == 3 * 24 + 3 * (1 + 4 + 4 + 8));
  // equal values in another type are another value: digest and compare see it
  const PointCloud widened = cloud.with(Column::typed("status", 1, std::vector<std::int32_t>{0, 1, 2}));
  CHECK(digestValue(widened) != digestValue(cloud));
  const CompareReport report = compare(cloud, widened);
  CHECK_FALSE(report.equal);
  CHECK_THAT(allDifferences(report), Catch::Contains("u8 expected") && Catch::Contains("i32 found"));
  // a corrupt type code is CorruptData, not a crash
  std::string bytes = bytesOf(PointCloud(positions).with(Column::typed("status", 1, std::vector<std::uint8_t>{0, 1, 2})));
  const std::size_t typeCode = bytes.size() - 3 - 8 - 1;  // before the count and the three values
  REQUIRE(static_cast<std::uint8_t>(bytes[typeCode]) == static_cast<std::uint8_t>(ColumnType::u8));
  bytes[typeCode] = 9;
  CHECK_THROWS_AS(readBack(bytes), CorruptData);
}

TEST_CASE("Column: values() of a non-double column converts once and lives with the buffer", "[graph][columns]") {
  std::span<const double> doubles;
  const double* first = nullptr;
  {
    const Column status = Column::typed("status", 1, std::vector<std::uint8_t>{0, 2, 1});
    const Column shared = status.renamed("copy");
    doubles = shared.values();
    first = doubles.data();
    CHECK(status.values().data() == first);  // converted once, shared by every column on the buffer
    CHECK(std::vector<double>(doubles.begin(), doubles.end()) == std::vector<double>{0, 2, 1});
    CHECK_THROWS_WITH(status.as<double>(), "column 'status' holds u8 values, not f64");
    // an f64 column hands out its own buffer
    const Column h = Column::scalars("h", {1, 2});
    CHECK(h.values().data() == h.as<double>().data());
  }
  // float vectors read as Vec3 doubles, exactly
  const Column normal = Column::typed("normal", 3, std::vector<float>{0, 0, 1, 0.6f, 0.8f, 0});
  REQUIRE(normal.vec3().size() == 2);
  CHECK(normal.vec3()[1] == Vec3(static_cast<double>(0.6f), static_cast<double>(0.8f), 0));
}

TEST_CASE("PointCloud: the positions digest names the positions, whatever the columns", "[graph][neighbors]") {
  const PointCloud base = square();
  const Digest reference = base.positionsDigest();
  CHECK(reference != Digest{});
  // columns do not change it; equal positions in another buffer (a file read
  // twice, a deserialized copy) give the same digest
  CHECK(base.with(Column::scalars("h", {1, 2, 3, 4})).positionsDigest() == reference);
  CHECK(base.without("normal").positionsDigest() == reference);
  CHECK(readBack(bytesOf(base)).positionsDigest() == reference);
  CHECK(PointCloud({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}).positionsDigest() == reference);
  // any moved coordinate, or another order of the points, is other points
  std::vector<Vec3> moved(base.positions().begin(), base.positions().end());
  moved[2].z() = std::nextafter(0.0, 1.0);
  CHECK(base.withPositions(moved).positionsDigest() != reference);
  std::vector<Vec3> swapped(base.positions().begin(), base.positions().end());
  std::swap(swapped[0], swapped[1]);
  CHECK(base.withPositions(swapped).positionsDigest() != reference);
  CHECK(PointCloud().positionsDigest() != reference);
}

TEST_CASE("PointCloud: the positions digest is the same when asked from many threads at once", "[graph][neighbors]") {
  const PointCloud cloud(std::vector<Vec3>(100'000, Vec3(1, 2, 3)));
  const PointCloud withColumn = cloud.with(Column::scalars("h", std::vector<double>(100'000, 0.5)));
  std::vector<Digest> seen(8);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] { seen[t] = (t % 2 ? withColumn : cloud).positionsDigest(); });
  for (auto& thread : threads) thread.join();
  for (const Digest& digest : seen) CHECK(digest == PointCloud(std::vector<Vec3>(100'000, Vec3(1, 2, 3))).positionsDigest());
}

TEST_CASE("PointCloud: selectRows picks rows of the positions and of every column, types kept", "[graph]") {
  const PointCloud cloud = PointCloud(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}})
                               .with(Column::scalars("h", {0.5, 1.5, 2.5, 3.5}))
                               .with(Column::typed("label", 1, std::vector<std::uint8_t>{7, 8, 9, 10}))
                               .with(Column::vectors("normal", {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitX()}));
  const std::vector<Index> rows{3, 1};
  const PointCloud picked = cloud.selectRows(rows);
  REQUIRE(picked.size() == 2);
  CHECK(picked.positions()[0] == Vec3(3, 0, 0));
  CHECK(picked.positions()[1] == Vec3(1, 0, 0));
  CHECK(picked.scalars("h")[0] == 3.5);
  CHECK(picked.column("label").type() == ColumnType::u8);
  CHECK(picked.column("label").at(1) == 8);
  CHECK(picked.vectors("normal")[0] == -Vec3::UnitX());
  CHECK(picked.columnNames() == cloud.columnNames());
}

TEST_CASE("PointCloud from many columns: sorted, the last of a name kept, rows checked", "[graph]") {
  // issue 14, H4: the constructor added them one at a time, quadratic in their number
  std::vector<Column> columns;
  for (int c = 40000; c-- > 0;) columns.push_back(Column::scalars("c" + std::to_string(c), {double(c), 1}));
  columns.push_back(Column::scalars("c7", {70, 71}));
  const PointCloud cloud(std::make_shared<const std::vector<Vec3>>(2, Vec3::Zero()), columns);
  REQUIRE(cloud.columns().size() == 40000);
  CHECK(std::is_sorted(cloud.columns().begin(), cloud.columns().end(),
                       [](const Column& a, const Column& b) { return a.name() < b.name(); }));
  CHECK(cloud.scalars("c7")[0] == 70);
  CHECK(cloud.scalars("c39999")[0] == 39999);
  CHECK_THROWS_WITH(PointCloud(std::make_shared<const std::vector<Vec3>>(3, Vec3::Zero()), columns),
                    Catch::Contains("rows"));
}
