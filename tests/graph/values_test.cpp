// graph/neighbors.hpp, frames.hpp, mesh.hpp: each value type's
// serialization, digest, summary and tolerance-aware compare.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "pcflow/graph/column_list.hpp"
#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/trajectory.hpp"
#include "pcflow/graph/value.hpp"

using namespace pcflow;

namespace {

template <class T>
std::string bytesOf(const T& value) {
  ByteWriter out;
  serializeValue(value, out);
  return out.release();
}

template <class T>
T readBack(const std::string& bytes) {
  ByteReader in(bytes);
  auto value = deserializeValue(TypeTag<T>{}, in);
  in.expectEnd();
  return *std::static_pointer_cast<const T>(value);
}

// Every proper prefix of a value's bytes is refused as truncated.
template <class T>
void checkTruncationsThrow(const T& value) {
  const std::string bytes = bytesOf(value);
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    INFO("prefix of " << size << " of " << bytes.size() << " bytes");
    ByteReader in(std::string_view(bytes).substr(0, size));
    CHECK_THROWS_AS(deserializeValue(TypeTag<T>{}, in), CorruptData);
  }
}

std::string withCount(std::string bytes, std::size_t at, std::uint64_t count) {
  std::memcpy(bytes.data() + at, &count, sizeof count);
  return bytes;
}

// Three points, each the neighbor of the other two, built on positions
// whose digest is 0x01 0x02 ... 0x10.
Neighbors triangleNeighbors() {
  Neighbors neighbors;
  neighbors.offsets = {0, 2, 4, 6};
  neighbors.indices = {1, 2, 0, 2, 0, 1};
  for (std::size_t i = 0; i < neighbors.positions.bytes.size(); ++i)
    neighbors.positions.bytes[i] = static_cast<std::uint8_t>(i + 1);
  return neighbors;
}

Frames twoFrames() {
  Frames frames;
  frames.centroid = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  frames.normal = {Vec3(0, 0, 1), Vec3(0, 0, 1)};
  frames.tangent = {Vec3(1, 0, 0), Vec3(1, 0, 0)};
  frames.bitangent = {Vec3(0, 1, 0), Vec3(0, 1, 0)};
  frames.eigenvalues = {Vec3(0, 1, 2), Vec3(0.5, 1, 2)};
  frames.status = {0, 1};
  return frames;
}

const std::vector<Vec3> kTetrahedron = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};

Mesh singleTriangle() { return Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {.origin = {7, 8, 9, 10}}); }

std::vector<std::int32_t> originOf(const Mesh& mesh) { return {mesh.origin().begin(), mesh.origin().end()}; }

// `mesh` with a vertex column of each type and a face column.
Mesh withColumns(const Mesh& mesh) {
  const std::size_t n = mesh.vertexCount();
  std::vector<Vec3> normals(n);
  std::vector<std::uint8_t> colors(3 * n);
  std::vector<float> quality(n);
  for (std::size_t v = 0; v < n; ++v) {
    normals[v] = Vec3(std::sin(v + 1.0), std::cos(v + 1.0), 0);
    for (std::size_t c = 0; c < 3; ++c) colors[3 * v + c] = static_cast<std::uint8_t>(40 * v + c);
    quality[v] = 0.25f * static_cast<float>(v);
  }
  std::vector<std::int32_t> labels(mesh.faceCount());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = static_cast<std::int32_t>(f) - 1;
  return mesh.withVertexColumn(Column::vectors("normal", normals))
      .withVertexColumn(Column::typed("color", 3, colors))
      .withVertexColumn(Column::typed("quality", 1, quality))
      .withFaceColumn(Column::typed("labels", 1, labels));
}

// The four outward-facing triangles of kTetrahedron: a closed surface.
Mesh closedTetrahedron() { return Mesh::fromArrays(kTetrahedron, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}); }

// A 4x4 square with a 2x2 square hole: a ring of 8 triangles between the
// outer loop (vertices 0-3) and the inner loop (vertices 4-7).
Mesh squareWithHole() {
  std::vector<Vec3> vertices;
  for (double half : {2.0, 1.0}) {
    vertices.emplace_back(-half, -half, 0);
    vertices.emplace_back(half, -half, 0);
    vertices.emplace_back(half, half, 0);
    vertices.emplace_back(-half, half, 0);
  }
  std::vector<std::array<Index, 3>> triangles;
  for (Index i = 0; i < 4; ++i) {
    const Index j = (i + 1) % 4;
    triangles.push_back({i, j, static_cast<Index>(4 + j)});
    triangles.push_back({i, static_cast<Index>(4 + j), static_cast<Index>(4 + i)});
  }
  return Mesh::fromArrays(vertices, triangles);
}

}  // namespace

// ---- Neighbors ------------------------------------------------------------------

TEST_CASE("Neighbors: serialize then deserialize gives equal lists and digest", "[graph]") {
  Neighbors emptyCloud;
  emptyCloud.offsets = {0};  // the lists of a cloud without points
  for (const Neighbors& neighbors : {triangleNeighbors(), emptyCloud, Neighbors{}}) {
    const Neighbors back = readBack<Neighbors>(bytesOf(neighbors));
    CHECK(back.offsets == neighbors.offsets);
    CHECK(back.indices == neighbors.indices);
    CHECK(back.positions == neighbors.positions);  // the cloud they were built on survives the disk cache
    CHECK(digestValue(back) == digestValue(neighbors));
    CHECK(compareValues(neighbors, back, {}).equal);
  }
  CHECK(Value::of(triangleNeighbors()).typeName() == "Neighbors");
  CHECK(byteSizeOf(triangleNeighbors()) == 4 * sizeof(std::size_t) + 6 * sizeof(Index));
}

TEST_CASE("Neighbors: the digest changes with any index or list boundary", "[graph]") {
  const Digest reference = digestValue(triangleNeighbors());
  Neighbors index = triangleNeighbors();
  index.indices[5] = 2;
  CHECK(digestValue(index) != reference);
  // the same entries split differently between the points
  Neighbors boundary = triangleNeighbors();
  boundary.offsets = {0, 1, 4, 6};
  CHECK(digestValue(boundary) != reference);
  // the same lists built on other points are another value (another cache key downstream)
  Neighbors elsewhere = triangleNeighbors();
  elsewhere.positions.bytes[15] ^= 1;
  CHECK(digestValue(elsewhere) != reference);
}

TEST_CASE("Neighbors: truncated or inconsistent bytes throw CorruptData", "[graph]") {
  checkTruncationsThrow(triangleNeighbors());
  const std::string bytes = bytesOf(triangleNeighbors());
  CHECK_THROWS_AS(readBack<Neighbors>(withCount(bytes, 0, std::uint64_t{1} << 61)), CorruptData);
  CHECK_THROWS_AS(readBack<Neighbors>(withCount(bytes, 0, ~std::uint64_t{0})), CorruptData);

  auto serialized = [](Neighbors neighbors) { return bytesOf(neighbors); };
  Neighbors shifted = triangleNeighbors();
  shifted.offsets.front() = 1;
  CHECK_THROWS_WITH(readBack<Neighbors>(serialized(shifted)), "neighbor lists are inconsistent");
  Neighbors unsorted = triangleNeighbors();
  unsorted.offsets = {0, 4, 2, 6};
  CHECK_THROWS_AS(readBack<Neighbors>(serialized(unsorted)), CorruptData);
  Neighbors shortLists = triangleNeighbors();
  shortLists.offsets.back() = 5;
  CHECK_THROWS_AS(readBack<Neighbors>(serialized(shortLists)), CorruptData);
  Neighbors outside = triangleNeighbors();
  outside.indices[3] = 3;  // there are only 3 points
  CHECK_THROWS_WITH(readBack<Neighbors>(serialized(outside)), "neighbor index out of range");
}

TEST_CASE("Neighbors compare: exact indices", "[graph]") {
  const Neighbors expected = triangleNeighbors();
  CHECK(compareValues(expected, expected, {}).equal);

  Neighbors swapped = expected;
  swapped.indices[2] = 2;
  swapped.indices[3] = 0;
  const CompareReport report = compareValues(expected, swapped, {});
  REQUIRE(report.differences.size() == 1);
  CHECK(report.differences[0] == "2 of 6 neighbor entries differ; first at entry 2");

  Neighbors resized = expected;
  resized.offsets = {0, 1, 4, 6};
  CHECK(compareValues(expected, resized, {}).differences.at(0) == "neighbor list sizes differ");
}

TEST_CASE("Neighbors summary: counts", "[graph]") {
  Neighbors uneven;
  uneven.offsets = {0, 1, 3};
  uneven.indices = {1, 0, 1};
  const nlohmann::json summary = summarizeValue(uneven);
  CHECK(summary["points"] == 2);
  CHECK(summary["edges"] == 3);
  CHECK(summary["min_neighbors"] == 1);
  CHECK(summary["max_neighbors"] == 2);
}

// ---- Frames -----------------------------------------------------------------------

TEST_CASE("Frames: serialize then deserialize gives equal frames and digest", "[graph]") {
  for (const Frames& frames : {twoFrames(), Frames{}}) {
    const Frames back = readBack<Frames>(bytesOf(frames));
    CHECK(back.normal == frames.normal);
    CHECK(back.eigenvalues == frames.eigenvalues);
    CHECK(back.status == frames.status);
    CHECK(digestValue(back) == digestValue(frames));
    CHECK(compareValues(frames, back, {}).equal);
  }
  CHECK(byteSizeOf(twoFrames()) == 2 * (5 * sizeof(Vec3) + 1));
}

TEST_CASE("Frames: the digest changes with any field", "[graph]") {
  const Digest reference = digestValue(twoFrames());
  for (auto field : {&Frames::centroid, &Frames::normal, &Frames::tangent, &Frames::bitangent, &Frames::eigenvalues}) {
    Frames changed = twoFrames();
    (changed.*field)[1].y() += 1e-12;
    CHECK(digestValue(changed) != reference);
  }
  Frames status = twoFrames();
  status.status[1] = 2;
  CHECK(digestValue(status) != reference);
  // the same vectors in different fields are different frames
  Frames swapped = twoFrames();
  std::swap(swapped.tangent, swapped.bitangent);
  CHECK(digestValue(swapped) != reference);
}

TEST_CASE("Frames: truncated or inconsistent bytes throw CorruptData", "[graph]") {
  checkTruncationsThrow(twoFrames());
  CHECK_THROWS_AS(readBack<Frames>(withCount(bytesOf(twoFrames()), 0, std::uint64_t{1} << 60)), CorruptData);
  Frames shortTangents = twoFrames();
  shortTangents.tangent.pop_back();
  CHECK_THROWS_WITH(readBack<Frames>(bytesOf(shortTangents)), "frame fields have different lengths");
  Frames shortStatus = twoFrames();
  shortStatus.status.pop_back();
  CHECK_THROWS_WITH(readBack<Frames>(bytesOf(shortStatus)), "frame status has a different length");
}

TEST_CASE("Frames compare: normals by angle, sign-free when asked, centroids and status", "[graph]") {
  const Frames expected = twoFrames();
  Frames flipped = expected;
  flipped.normal[0] = -flipped.normal[0];
  const CompareReport oriented = compareValues(expected, flipped, {});
  REQUIRE(oriented.differences.size() == 1);
  CHECK_THAT(oriented.differences[0], Catch::StartsWith("column 'normal': 1 of 2 differ") &&
                                          Catch::Contains("#0 (180 deg)"));
  CompareTolerance signFree;
  signFree.signFreeVectors = true;
  CHECK(compareValues(expected, flipped, signFree).equal);

  Frames moved = expected;
  moved.centroid[1].z() = 1e-3;
  CHECK_FALSE(compareValues(expected, moved, {}).equal);
  Frames status = expected;
  status.status[0] = 2;
  CHECK(compareValues(expected, status, {}).differences.at(0) == "frame status differs");
  Frames fewer = expected;
  for (auto* field : {&fewer.centroid, &fewer.normal, &fewer.tangent, &fewer.bitangent, &fewer.eigenvalues})
    field->pop_back();
  fewer.status.pop_back();
  CHECK(compareValues(expected, fewer, {}).differences.at(0) == "frame count: expected 2, got 1");
}

TEST_CASE("Frames summary: status counts", "[graph]") {
  Frames frames = twoFrames();
  frames.status = {0, 7};  // anything past 2 counts as undefined
  const nlohmann::json summary = summarizeValue(frames);
  CHECK(summary["frames"] == 2);
  CHECK(summary["stable"] == 1);
  CHECK(summary["unstable"] == 0);
  CHECK(summary["undefined"] == 1);
  CHECK(summary["eigenvalues"]["max"] == nlohmann::json::array({0.5, 1.0, 2.0}));
}

// ---- Mesh ----------------------------------------------------------------------------

TEST_CASE("Mesh: fromArrays keeps vertices, triangles and origin", "[graph]") {
  const Mesh mesh = singleTriangle();
  CHECK(mesh.vertexCount() == 4);
  CHECK(mesh.faceCount() == 1);
  CHECK(mesh.vertices() == kTetrahedron);
  REQUIRE(mesh.triangles().size() == 1);
  // OpenMesh may start a face at any corner; the cyclic order is what is kept
  std::array<Index, 3> corners = mesh.triangles()[0];
  std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
  CHECK(corners == std::array<Index, 3>{0, 1, 2});
  CHECK(originOf(mesh) == std::vector<std::int32_t>{7, 8, 9, 10});
  REQUIRE(mesh.findVertexColumn("origin"));
  CHECK(mesh.findVertexColumn("origin")->type() == ColumnType::i32);
}

TEST_CASE("Mesh: fromArrays rejects what OpenMesh cannot hold", "[graph]") {
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 4}}), "triangle refers to a missing vertex");
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 0, 1}}), "triangle (0, 0, 1) repeats a vertex");
  // a third face on edge 0-1 would make it non-manifold
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}, {1, 0, 3}, {0, 1, 3}}),
                    Catch::Contains("would make the mesh non-manifold"));
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {.origin = {1, 2}}),
                    "mesh origin has 2 entries for 4 vertices");
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}},
                                     {.vertexColumns = {Column::scalars("quality", {1, 2, 3})}}),
                    "vertex column 'quality' has 3 rows; the mesh has 4 vertices");
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {.faceColumns = {Column::scalars("area", {1, 2})}}),
                    "face column 'area' has 2 rows; the mesh has 1 faces");
}

TEST_CASE("Mesh: boundary loops count the borders and holes", "[graph]") {
  CHECK(singleTriangle().boundaryLoopCount() == 1);
  CHECK(closedTetrahedron().boundaryLoopCount() == 0);
  CHECK(squareWithHole().faceCount() == 8);
  CHECK(squareWithHole().boundaryLoopCount() == 2);  // the outer border and the hole
  CHECK(Mesh::fromArrays(kTetrahedron, {}).boundaryLoopCount() == 0);  // isolated vertices border nothing
  const std::vector<Vec3> two = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                 Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(5, 1, 0)};
  CHECK(Mesh::fromArrays(two, {{0, 1, 2}, {3, 4, 5}}).boundaryLoopCount() == 2);
  const nlohmann::json summary = summarizeValue(squareWithHole());
  CHECK(summary["vertices"] == 8);
  CHECK(summary["faces"] == 8);
  CHECK(summary["boundary_loops"] == 2);
  CHECK(summary["bbox_min"] == nlohmann::json::array({-2.0, -2.0, 0.0}));
}

TEST_CASE("Mesh: serialize then deserialize gives an equal mesh and digest", "[graph]") {
  for (const Mesh& mesh : {singleTriangle(), closedTetrahedron(), squareWithHole(), Mesh()}) {
    const Mesh back = readBack<Mesh>(bytesOf(mesh));
    CHECK(back.vertices() == mesh.vertices());
    CHECK(back.triangles() == mesh.triangles());
    CHECK(originOf(back) == originOf(mesh));
    CHECK(digestValue(back) == digestValue(mesh));
    CHECK(compareValues(mesh, back, {}).equal);
  }
}

TEST_CASE("Mesh: the digest changes with any vertex, face or origin", "[graph]") {
  const Digest reference = digestValue(singleTriangle());
  std::vector<Vec3> moved = kTetrahedron;
  moved[3].x() = 1e-9;  // even a vertex no face uses
  CHECK(digestValue(Mesh::fromArrays(moved, {{0, 1, 2}}, {.origin = {7, 8, 9, 10}})) != reference);
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 2, 1}}, {.origin = {7, 8, 9, 10}})) != reference);  // orientation
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 1, 3}}, {.origin = {7, 8, 9, 10}})) != reference);
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {.origin = {7, 8, 9, 11}})) != reference);
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}})) != reference);
}

TEST_CASE("Mesh: truncated or inconsistent bytes throw CorruptData", "[graph]") {
  checkTruncationsThrow(singleTriangle());
  const std::string bytes = bytesOf(singleTriangle());
  CHECK_THROWS_AS(readBack<Mesh>(withCount(bytes, 0, std::uint64_t{1} << 60)), CorruptData);
  // after 4 vertices: the triangle count, then the corners
  const std::size_t trianglesAt = 8 + 4 * sizeof(Vec3);
  CHECK_THROWS_AS(readBack<Mesh>(withCount(bytes, trianglesAt, std::uint64_t{1} << 60)), CorruptData);
  auto withCorner = [&](std::size_t corner, Index value) {
    std::string corrupt = bytes;
    std::memcpy(corrupt.data() + trianglesAt + 8 + corner * sizeof(Index), &value, sizeof value);
    return corrupt;
  };
  CHECK_THROWS_WITH(readBack<Mesh>(withCorner(2, 99)), Catch::StartsWith("stored mesh is invalid"));
  // a repeated corner once aborted the process inside OpenMesh
  CHECK_THROWS_WITH(readBack<Mesh>(withCorner(2, 0)), Catch::Contains("repeats a vertex"));
  checkTruncationsThrow(withColumns(singleTriangle()));

  // columns that do not fit the mesh, written as a (corrupt) cache entry would hold them
  auto stored = [](std::vector<Column> vertexColumns, std::vector<Column> faceColumns) {
    ByteWriter out;
    out.array(std::span<const Vec3>(kTetrahedron));
    out.array(std::span<const std::array<Index, 3>>(std::vector<std::array<Index, 3>>{{0, 1, 2}}));
    writeColumns(vertexColumns, out);
    writeColumns(faceColumns, out);
    return out.release();
  };
  const Column normal = Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, 1)));
  CHECK_NOTHROW(readBack<Mesh>(stored({normal}, {Column::typed<std::int32_t>("label", 1, {5})})));
  CHECK_THROWS_WITH(readBack<Mesh>(stored({Column::typed<std::int32_t>("origin", 1, {7, 8})}, {})),
                    "column 'origin' does not match the vertex count");
  CHECK_THROWS_WITH(readBack<Mesh>(stored({normal}, {Column::scalars("area", {1, 2})})),
                    "column 'area' does not match the face count");
  CHECK_THROWS_WITH(readBack<Mesh>(stored({Column::typed<std::int32_t>("origin", 1, {7, -1, 9, 10})}, {})),
                    Catch::StartsWith("stored mesh is invalid: vertex column 'origin' must hold one i32 index >= 0"));
  CHECK_THROWS_WITH(readBack<Mesh>(stored({Column::scalars("origin", {7, 8, 9, 10})}, {})),
                    Catch::StartsWith("stored mesh is invalid: vertex column 'origin' must hold"));
  std::string badType = stored({Column::scalars("quality", {1, 2, 3, 4})}, {});
  // the type code follows the vertex-column count, the name and the width
  badType[8 + 4 * sizeof(Vec3) + 8 + 3 * sizeof(Index) + 8 + 8 + 7 + 4] = 9;
  CHECK_THROWS_WITH(readBack<Mesh>(badType), "unknown column type code 9");
}

TEST_CASE("Mesh compare: counts first, then the paired vertices' distances", "[graph]") {
  const Mesh expected = squareWithHole();  // bounding-box diagonal: sqrt(4^2 + 4^2) = 5.657
  CHECK(compareValues(expected, squareWithHole(), {}).equal);

  // one inner vertex moved by 0.01: 0.01 / 5.657 = 1.77e-3 diagonals
  std::vector<Vec3> vertices = expected.vertices();
  vertices[5] += Vec3(0, 0, 0.01);
  const Mesh moved = Mesh::fromArrays(vertices, expected.triangles());
  const CompareReport strict = compareValues(expected, moved, {});
  REQUIRE(strict.differences.size() == 1);
  CHECK(strict.differences[0] == "positions: 1 of 8 differ by more than 1e-09 x diagonal; worst: #5 (0.00176777 x diagonal)");
  CompareTolerance loose;
  loose.position = 2e-3;
  CHECK(compareValues(expected, moved, loose).equal);
  loose.position = 1.5e-3;
  CHECK_FALSE(compareValues(expected, moved, loose).equal);

  // vertices are paired by position: a renumbered mesh is equal
  std::vector<Vec3> reversed(vertices.rbegin(), vertices.rend());
  std::vector<std::array<Index, 3>> renumbered;
  for (auto triangle : squareWithHole().triangles()) {
    for (Index& corner : triangle) corner = 7 - corner;
    renumbered.push_back(triangle);
  }
  CHECK(compareValues(moved, Mesh::fromArrays(reversed, renumbered), {}).equal);

  const CompareReport counts = compareValues(expected, closedTetrahedron(), {});
  REQUIRE(counts.differences.size() == 1);
  CHECK_THAT(counts.differences[0], Catch::StartsWith("mesh counts: expected {") &&
                                        Catch::Contains("\"boundary_loops\":2") && Catch::Contains("\"faces\":4"));
}

TEST_CASE("Mesh: vertex and face columns are shared, sorted and checked", "[graph]") {
  const Mesh plain = singleTriangle();
  const Mesh mesh = withColumns(plain);
  CHECK(&mesh.triMesh() == &plain.triMesh());  // the connectivity is shared, not copied
  CHECK(columnNames(mesh.vertexColumns()) == std::vector<std::string>{"color", "normal", "origin", "quality"});
  CHECK(columnNames(mesh.faceColumns()) == std::vector<std::string>{"labels"});
  CHECK(plain.vertexColumns().size() == 1);  // the original keeps its own columns
  CHECK(mesh.findVertexColumn("color")->type() == ColumnType::u8);
  CHECK(mesh.findFaceColumn("labels")->as<std::int32_t>()[0] == -1);
  CHECK_THROWS_WITH(plain.withVertexColumn(Column::scalars("quality", {1})),
                    "vertex column 'quality' has 1 rows; the mesh has 4 vertices");
  CHECK_THROWS_WITH(plain.withFaceColumn(Column::scalars("area", {1, 2})),
                    "face column 'area' has 2 rows; the mesh has 1 faces");
  CHECK_THROWS_WITH(plain.withVertexColumn(Column::typed<std::int32_t>("origin", 1, {0, 1, -2, 3})),
                    Catch::StartsWith("vertex column 'origin' must hold one i32 index >= 0 a vertex"));
  CHECK_THROWS_WITH(plain.withVertexColumn(Column::scalars("origin", {0, 1, 2, 3})),
                    "vertex column 'origin' must hold one i32 index >= 0 a vertex, not 1 f64 values");
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {}, {.origin = {0, 1, 2, 3},
                                                        .vertexColumns = {Mesh::originColumn(std::vector<Index>{0, 1, 2, 3})}}),
                    "mesh origin given both as indices and as a vertex column");
  CHECK_THROWS_WITH(Mesh::originColumn(std::vector<Index>{Index{1} << 31}), Catch::Contains("past the i32 range"));

  const nlohmann::json summary = summarizeValue(mesh);
  CHECK(summary["vertex_columns"]["color"]["type"] == "u8");
  CHECK(summary["vertex_columns"]["quality"]["max"] == nlohmann::json::array({0.75}));
  CHECK(summary["face_columns"]["labels"]["min"] == nlohmann::json::array({-1.0}));
  CHECK(byteSizeOf(mesh) == byteSizeOf(plain) + 4 * (3 * 8 + 3 + 4) + 4);
}

TEST_CASE("Mesh: copies of non-manifold vertices take the columns of the vertex they copy", "[graph]") {
  // two triangles sharing edge 1-2 with the same orientation along it
  const std::vector<Vec3> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const Mesh mesh = Mesh::fromArrays(vertices, {{0, 1, 2}, {1, 2, 3}},
                                     {.vertexColumns = {Column::scalars("quality", {10, 11, 12, 13})},
                                      .faceColumns = {Column::typed<std::uint8_t>("part", 1, {4, 5})},
                                      .nonManifold = Mesh::NonManifold::duplicateVertices});
  REQUIRE(mesh.vertexCount() == 7);
  CHECK(originOf(mesh) == std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3});
  const auto quality = mesh.findVertexColumn("quality")->values();
  CHECK(std::vector<double>(quality.begin(), quality.end()) == std::vector<double>{10, 11, 12, 13, 11, 12, 13});
  const auto part = mesh.findFaceColumn("part")->as<std::uint8_t>();
  CHECK(std::vector<std::uint8_t>(part.begin(), part.end()) == std::vector<std::uint8_t>{4, 5});
}

TEST_CASE("Mesh: the digest and the bytes keep vertex and face columns with their types", "[graph]") {
  const Mesh up = singleTriangle().withVertexColumn(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, 1))));
  const Mesh down = singleTriangle().withVertexColumn(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, -1))));
  CHECK(digestValue(up) != digestValue(down));
  CHECK(digestValue(up) != digestValue(singleTriangle()));
  // the same values as f32: another column
  const Mesh upF32 = singleTriangle().withVertexColumn(Column::typed<float>("normal", 3, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  CHECK(digestValue(up) != digestValue(upF32));
  // a column of the same name and values on the faces is not a vertex column
  const Mesh labelled = singleTriangle().withFaceColumn(Column::typed<std::int32_t>("labels", 1, {3}));
  CHECK(digestValue(labelled) != digestValue(singleTriangle().withFaceColumn(Column::typed<std::int32_t>("labels", 1, {4}))));

  for (const Mesh& mesh : {withColumns(singleTriangle()), withColumns(closedTetrahedron()), withColumns(squareWithHole())}) {
    const Mesh back = readBack<Mesh>(bytesOf(mesh));
    CHECK(back.triangles() == mesh.triangles());
    CHECK(digestValue(back) == digestValue(mesh));
    REQUIRE(columnNames(back.vertexColumns()) == columnNames(mesh.vertexColumns()));
    REQUIRE(columnNames(back.faceColumns()) == columnNames(mesh.faceColumns()));
    for (const auto& column : mesh.vertexColumns()) {
      const Column& read = *back.findVertexColumn(column.name());
      CHECK(read.type() == column.type());
      CHECK(read.width() == column.width());
      CHECK(std::memcmp(read.data(), column.data(), column.byteSize()) == 0);
    }
    const Column& labels = *back.findFaceColumn("labels");
    CHECK(labels.type() == ColumnType::i32);
    CHECK(std::equal(labels.as<std::int32_t>().begin(), labels.as<std::int32_t>().end(),
                     mesh.findFaceColumn("labels")->as<std::int32_t>().begin()));
    CHECK(compareValues(mesh, back, {}).equal);
  }
  const Mesh normalsBack = readBack<Mesh>(bytesOf(down));
  CHECK(normalsBack.findVertexColumn("normal")->vec3()[0] == Vec3(0, 0, -1));
}

namespace {
// The unit square 0-1-2-3 (counter-clockwise), cut along one diagonal or the other.
const std::vector<Vec3> kQuad = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
Mesh quadCut(bool alongZeroTwo) {
  return alongZeroTwo ? Mesh::fromArrays(kQuad, {{0, 1, 2}, {0, 2, 3}}) : Mesh::fromArrays(kQuad, {{0, 1, 3}, {1, 2, 3}});
}
}  // namespace

TEST_CASE("Mesh compare: faces are compared as sets of oriented triangles", "[graph]") {
  CHECK(compareValues(quadCut(true), quadCut(true), {}).equal);
  // OpenMesh may start a face at any corner: a rotated triangle is the same face
  CHECK(compareValues(quadCut(true), Mesh::fromArrays(kQuad, {{2, 0, 1}, {3, 0, 2}}), {}).equal);
  // faces listed in another order are the same set
  CHECK(compareValues(quadCut(true), Mesh::fromArrays(kQuad, {{0, 2, 3}, {0, 1, 2}}), {}).equal);

  const CompareReport otherCut = compareValues(quadCut(true), quadCut(false), {});
  REQUIRE(otherCut.differences.size() == 1);
  CHECK_THAT(otherCut.differences[0], Catch::StartsWith("faces: 2 of 2 expected triangles are missing, first (0, 1, 2); "
                                                        "2 others found, first (0, 1, 3)"));

  // the same triangles, every one turned the other way round
  const CompareReport flipped = compareValues(quadCut(true), Mesh::fromArrays(kQuad, {{0, 2, 1}, {0, 3, 2}}), {});
  REQUIRE(flipped.differences.size() == 1);
  CHECK_THAT(flipped.differences[0], Catch::StartsWith("faces: 2 of 2 expected triangles are missing"));
}

TEST_CASE("Mesh compare: vertices relabelled with their origin compare equal, columns and all", "[graph]") {
  // squareWithHole with its vertices in another order: vertex v of the
  // original is vertex (v * 3) % 8 of the relabelled mesh, which carries the
  // same origin, normals and face labels
  const Mesh original = withColumns(squareWithHole()).withVertexColumn(
      Mesh::originColumn(std::vector<Index>{20, 21, 22, 23, 24, 25, 26, 27}));
  std::vector<Index> relabel(8);
  for (Index v = 0; v < 8; ++v) relabel[v] = (v * 3) % 8;
  auto permuted = [&](const Mesh& from, bool moveColumns) {
    std::vector<Vec3> vertices(8);
    for (Index v = 0; v < 8; ++v) vertices[relabel[v]] = from.vertices()[v];
    std::vector<std::array<Index, 3>> triangles = from.triangles();
    for (auto& triangle : triangles)
      for (Index& corner : triangle) corner = relabel[corner];
    MeshBuildOptions options;
    for (const auto& column : from.vertexColumns()) {
      ColumnValues values(column.type(), 8 * static_cast<std::size_t>(column.width()));
      for (Index v = 0; v < 8; ++v)
        for (int c = 0; c < column.width(); ++c)
          values.set((moveColumns || column.name() == "origin" ? relabel[v] : v) * column.width() + c, column.at(v, c));
      options.vertexColumns.push_back(Column::fromValues(column.name(), column.width(), std::move(values)));
    }
    options.faceColumns = from.faceColumns();
    return Mesh::fromArrays(vertices, triangles, std::move(options));
  };
  const Mesh relabelled = permuted(original, true);
  CHECK(relabelled.vertices() != original.vertices());
  CHECK(compareValues(original, relabelled, {}).differences == std::vector<std::string>{});

  // the normals left where they were: now on other vertices
  const CompareReport moved = compareValues(original, permuted(original, false), {});
  CHECK_FALSE(moved.equal);
  REQUIRE_FALSE(moved.differences.empty());
  CHECK_THAT(moved.differences[0], Catch::StartsWith("column 'color'"));

  // one face label changed
  std::vector<std::int32_t> labels(8, 0);
  labels[3] = 1;
  const CompareReport relabelledFace = compareValues(
      original.withFaceColumn(Column::typed("labels", 1, std::vector<std::int32_t>(8, 0))),
      relabelled.withFaceColumn(Column::typed("labels", 1, labels)), {});
  REQUIRE(relabelledFace.differences.size() == 1);
  CHECK_THAT(relabelledFace.differences[0], Catch::StartsWith("column 'labels': 1 of 8 differ"));
}

TEST_CASE("Mesh compare: opposite vertex normals and missing columns differ", "[graph]") {
  const Mesh up = quadCut(true).withVertexColumn(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, 1))));
  const Mesh down = quadCut(true).withVertexColumn(Column::vectors("normal", std::vector<Vec3>(4, Vec3(0, 0, -1))));
  const CompareReport opposite = compareValues(up, down, {});
  REQUIRE(opposite.differences.size() == 1);
  CHECK_THAT(opposite.differences[0], Catch::StartsWith("column 'normal': 4 of 4 differ"));
  CompareTolerance signFree;
  signFree.signFreeVectors = true;
  CHECK(compareValues(up, down, signFree).equal);
  const CompareReport missing = compareValues(up, quadCut(true), {});
  REQUIRE(missing.differences.size() == 1);
  CHECK(missing.differences[0] == "vertex columns: expected [normal], got []");
}

namespace {

Trajectory smallTrajectory() {
  Trajectory trajectory;
  trajectory.radius = 0.25;
  trajectory.origin = {0, 2, 5};
  trajectory.steps.push_back(std::make_shared<const std::vector<Vec3>>(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  trajectory.steps.push_back(
      std::make_shared<const std::vector<Vec3>>(std::vector<Vec3>{{0, 0, 0.1}, {1, 0, 0.1}, {0, 1, 0.1}}));
  return trajectory;
}

}  // namespace

TEST_CASE("Trajectory: serialize then deserialize gives an equal trajectory and digest", "[graph]") {
  const Trajectory trajectory = smallTrajectory();
  const Trajectory back = readBack<Trajectory>(bytesOf(trajectory));
  CHECK(back.origin == trajectory.origin);
  CHECK(back.radius == trajectory.radius);
  REQUIRE(back.stepCount() == 2);
  CHECK(*back.steps[1] == *trajectory.steps[1]);
  CHECK(digestValue(back) == digestValue(trajectory));
  CHECK(compareValues(trajectory, back, {}).equal);
  checkTruncationsThrow(trajectory);
  CHECK(summarizeValue(trajectory) == nlohmann::json{{"points", 3}, {"steps", 2}, {"radius", 0.25}});
}

TEST_CASE("Trajectory: the digest and the compare see every step, origin and the radius", "[graph]") {
  const Trajectory trajectory = smallTrajectory();
  Trajectory moved = smallTrajectory();
  moved.steps[0] = std::make_shared<const std::vector<Vec3>>(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}});
  Trajectory relabelled = smallTrajectory();
  relabelled.origin[2] = 4;
  Trajectory wider = smallTrajectory();
  wider.radius = 0.5;
  for (const Trajectory* other : {&moved, &relabelled, &wider}) {
    CHECK(digestValue(*other) != digestValue(trajectory));
    CHECK_FALSE(compareValues(trajectory, *other, {}).equal);
  }
  Trajectory shorter = smallTrajectory();
  shorter.steps.pop_back();
  CHECK_THAT(compareValues(trajectory, shorter, {}).differences.at(0), Catch::Contains("1 steps"));
}

TEST_CASE("Mesh: NonManifold::drop leaves out the faces OpenMesh refuses, and counts them", "[graph]") {
  std::size_t dropped = 0;
  const Mesh mesh = Mesh::fromArrays(kTetrahedron, {{0, 1, 2}, {1, 0, 3}, {0, 1, 3}},
                                     {.nonManifold = NonManifoldFaces::drop}, &dropped);
  CHECK(dropped == 1);
  CHECK(mesh.faceCount() == 2);
  CHECK(mesh.vertexCount() == 4);
}

TEST_CASE("Mesh: withVertexPositions keeps the connectivity and the columns", "[graph]") {
  const Mesh mesh = Mesh::fromArrays(kTetrahedron, {{0, 1, 2}, {0, 2, 3}},
                                     {.vertexColumns = {Column::scalars("quality", {1, 2, 3, 4})}});
  std::vector<Vec3> shifted = mesh.vertices();
  for (Vec3& p : shifted) p += Vec3(10, 0, 0);
  const Mesh moved = mesh.withVertexPositions(shifted);
  CHECK(moved.vertices() == shifted);
  CHECK(moved.triangles() == mesh.triangles());
  CHECK(moved.findVertexColumn("quality"));
  CHECK(mesh.vertices()[0].x() < 5);  // the original is untouched
  CHECK_THROWS_AS(mesh.withVertexPositions(std::vector<Vec3>(3)), std::invalid_argument);
}
