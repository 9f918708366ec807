// graph/bytes.hpp's blob mode: with a BlobStore, each array of at least
// kBlobMinBytes goes to the store under its content's digest and the bytes
// keep a reference; every value type reads back equal through it, and plain
// bytes (snapshots) are what they were.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"

using namespace pcflow;

namespace {

// Blobs in memory, counting the puts that found their blob already there.
class MemoryBlobs final : public BlobStore {
 public:
  void put(const Digest& digest, const void* data, std::size_t size) const override {
    const auto* begin = static_cast<const char*>(data);
    if (!blobs.emplace(digest, std::string(begin, begin + size)).second) ++repeatedPuts;
  }
  void expect(const Digest& digest, std::size_t size) const override {
    const auto found = blobs.find(digest);
    if (found == blobs.end() || found->second.size() != size) throw CorruptData("no such blob");
  }
  void get(const Digest& digest, void* into, std::size_t size) const override {
    std::memcpy(into, blobs.at(digest).data(), size);
  }
  mutable std::map<Digest, std::string> blobs;
  mutable int repeatedPuts = 0;
};

template <class T>
T roundTrip(const T& value, const MemoryBlobs& blobs, std::vector<BlobRef>* refs = nullptr) {
  ByteWriter out(&blobs);
  serializeValue(value, out);
  if (refs) *refs = out.blobRefs();
  ByteReader in(out.bytes(), &blobs);
  auto back = deserializeValue(TypeTag<T>{}, in);
  in.expectEnd();
  return *std::static_pointer_cast<const T>(back);
}

constexpr std::size_t kPoints = 10000;  // 240 kB of positions: a blob

PointCloud bigCloud() {
  std::vector<Vec3> positions;
  std::vector<std::uint8_t> flags;
  std::vector<double> heights;
  for (std::size_t i = 0; i < kPoints; ++i) {
    positions.emplace_back(0.001 * static_cast<double>(i), std::sin(static_cast<double>(i)), 0.5);
    flags.push_back(static_cast<std::uint8_t>(i % 3));
    heights.push_back(std::cos(static_cast<double>(i)));
  }
  return PointCloud(std::move(positions))
      .with(Column::typed("flag", 1, std::move(flags)))  // 10 kB: inline
      .with(Column::scalars("height", std::move(heights)));  // 80 kB: a blob
}

}  // namespace

TEST_CASE("blob bytes: large arrays go to the store once, small ones stay inline", "[graph][store]") {
  const MemoryBlobs blobs;
  const PointCloud cloud = bigCloud();
  std::vector<BlobRef> refs;
  const PointCloud back = roundTrip(cloud, blobs, &refs);
  CHECK(digestValue(back) == digestValue(cloud));
  CHECK(back.column("flag").type() == ColumnType::u8);
  REQUIRE(refs.size() == 2);  // the positions and `height`
  CHECK(refs[0].size == kPoints * sizeof(Vec3));
  CHECK(refs[1].size == kPoints * sizeof(double));
  CHECK(blobs.blobs.size() == 2);

  // a cloud with one column more stores one blob more and shares the rest
  std::vector<double> extra(kPoints, 2.0);
  const PointCloud wider = cloud.with(Column::scalars("extra", std::move(extra)));
  ByteWriter out(&blobs);
  serializeValue(wider, out);
  CHECK(blobs.blobs.size() == 3);
  CHECK(blobs.repeatedPuts == 2);
  CHECK(out.bytes().size() < 12 * 1024);  // the skeleton: names, counts, digests and the small flag column
}

TEST_CASE("blob bytes: plain bytes hold every array inline, as before blobs", "[graph][store]") {
  const PointCloud cloud = bigCloud();
  ByteWriter plain;
  serializeValue(cloud, plain);
  CHECK(plain.blobRefs().empty());
  CHECK(plain.bytes().size() > byteSizeOf(cloud));
  // the layout snapshots were recorded with: the position count, then the positions
  std::uint64_t count = 0;
  std::memcpy(&count, plain.bytes().data(), sizeof count);
  CHECK(count == kPoints);
  CHECK(std::memcmp(plain.bytes().data() + sizeof count, cloud.positions().data(), kPoints * sizeof(Vec3)) == 0);
}

TEST_CASE("blob bytes: every value type reads back equal through a store", "[graph][store]") {
  const MemoryBlobs blobs;
  const PointCloud cloud = bigCloud();

  Neighbors neighbors;
  neighbors.offsets.push_back(0);
  for (std::size_t i = 0; i < kPoints; ++i) {
    neighbors.indices.push_back(static_cast<Index>((i + 1) % kPoints));
    neighbors.indices.push_back(static_cast<Index>((i + 2) % kPoints));
    neighbors.offsets.push_back(neighbors.indices.size());
  }
  std::vector<BlobRef> refs;
  const Neighbors lists = roundTrip(neighbors, blobs, &refs);
  CHECK(digestValue(lists) == digestValue(neighbors));
  CHECK(refs.size() == 2);

  Frames frames;
  for (std::size_t i = 0; i < kPoints; ++i) {
    const Vec3 p = cloud.positions()[i];
    for (auto* field : {&frames.centroid, &frames.normal, &frames.tangent, &frames.bitangent, &frames.eigenvalues})
      field->push_back(p);
    frames.status.push_back(static_cast<std::uint8_t>(i % 2));
  }
  CHECK(digestValue(roundTrip(frames, blobs, &refs)) == digestValue(frames));
  CHECK(refs.size() == 5);  // the five vector fields; the status is 10 kB, inline

  // a strip of triangles over the cloud's points, with a face column
  std::vector<std::array<Index, 3>> triangles;
  for (Index i = 0; i + 2 < kPoints; ++i)
    triangles.push_back(i % 2 ? std::array<Index, 3>{i + 1, i, i + 2} : std::array<Index, 3>{i, i + 1, i + 2});
  MeshBuildOptions options;
  options.faceColumns.push_back(Column::scalars("area", std::vector<double>(triangles.size(), 0.5)));
  const std::vector<Vec3> vertices(cloud.positions().begin(), cloud.positions().end());
  const Mesh mesh = Mesh::fromArrays(vertices, triangles, std::move(options));
  const Mesh meshBack = roundTrip(mesh, blobs, &refs);
  CHECK(digestValue(meshBack) == digestValue(mesh));
  CHECK(refs.size() == 3);  // vertices, triangles, `area`
  CHECK(refs[0].digest == digestOf(cloud.positions().data(), kPoints * sizeof(Vec3)));  // shared with the cloud
}

TEST_CASE("blob bytes: a missing or resized blob is CorruptData", "[graph][store]") {
  const MemoryBlobs blobs;
  ByteWriter out(&blobs);
  serializeValue(bigCloud(), out);
  const std::string bytes = out.bytes();
  SECTION("missing") { blobs.blobs.erase(out.blobRefs()[1].digest); }
  SECTION("resized") { blobs.blobs[out.blobRefs()[0].digest].resize(7); }
  ByteReader in(bytes, &blobs);
  CHECK_THROWS_AS(deserializeValue(TypeTag<PointCloud>{}, in), CorruptData);
}
