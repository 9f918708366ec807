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

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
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

Mesh singleTriangle() { return Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {7, 8, 9, 10}); }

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
  CHECK(mesh.origin() == std::vector<Index>{7, 8, 9, 10});
}

TEST_CASE("Mesh: fromArrays rejects what OpenMesh cannot hold", "[graph]") {
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 4}}), "triangle refers to a missing vertex");
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 0, 1}}), "triangle (0, 0, 1) repeats a vertex");
  // a third face on edge 0-1 would make it non-manifold
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}, {1, 0, 3}, {0, 1, 3}}),
                    Catch::Contains("would make the mesh non-manifold"));
  CHECK_THROWS_WITH(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {1, 2}),
                    "mesh origin has 2 entries for 4 vertices");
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
    CHECK(back.origin() == mesh.origin());
    CHECK(digestValue(back) == digestValue(mesh));
    CHECK(compareValues(mesh, back, {}).equal);
  }
}

TEST_CASE("Mesh: the digest changes with any vertex, face or origin", "[graph]") {
  const Digest reference = digestValue(singleTriangle());
  std::vector<Vec3> moved = kTetrahedron;
  moved[3].x() = 1e-9;  // even a vertex no face uses
  CHECK(digestValue(Mesh::fromArrays(moved, {{0, 1, 2}}, {7, 8, 9, 10})) != reference);
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 2, 1}}, {7, 8, 9, 10})) != reference);  // orientation
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 1, 3}}, {7, 8, 9, 10})) != reference);
  CHECK(digestValue(Mesh::fromArrays(kTetrahedron, {{0, 1, 2}}, {7, 8, 9, 11})) != reference);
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
  // an origin of 2 entries for 4 vertices
  ByteWriter origin;
  origin.array(std::span<const Index>(std::vector<Index>{7, 8}));
  const std::string shortOrigin = bytes.substr(0, bytes.size() - (8 + 4 * sizeof(Index))) + origin.bytes();
  CHECK_THROWS_WITH(readBack<Mesh>(shortOrigin), "stored mesh is invalid: mesh origin has 2 entries for 4 vertices");
}

TEST_CASE("Mesh compare: counts first, then the vertices' Hausdorff distance", "[graph]") {
  const Mesh expected = squareWithHole();  // bounding-box diagonal: sqrt(4^2 + 4^2) = 5.657
  CHECK(compareValues(expected, squareWithHole(), {}).equal);

  // one inner vertex moved by 0.01: Hausdorff distance 0.01 / 5.657 = 1.77e-3 diagonals
  std::vector<Vec3> vertices = expected.vertices();
  vertices[5] += Vec3(0, 0, 0.01);
  const Mesh moved = Mesh::fromArrays(vertices, expected.triangles());
  const CompareReport strict = compareValues(expected, moved, {});
  REQUIRE(strict.differences.size() == 1);
  CHECK(strict.differences[0] == "mesh vertices: Hausdorff distance 0.00176777 x diagonal exceeds 1e-09");
  CompareTolerance loose;
  loose.position = 2e-3;
  CHECK(compareValues(expected, moved, loose).equal);
  loose.position = 1.5e-3;
  CHECK_FALSE(compareValues(expected, moved, loose).equal);

  // vertex order does not matter to Hausdorff: a renumbered mesh is equal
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
