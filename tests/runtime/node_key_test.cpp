// runtime/node_key.cpp and the disk namespace: each ingredient of a cache
// key is shown to matter, so a key that dropped one fails here.
#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <cstdio>
#include <filesystem>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/build_info.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/node_key.hpp"
#include "support/files.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;
using pcflow::test::testRegistry;
namespace fs = std::filesystem;

namespace {

// The key of `node` in `yaml`, with a fresh stat cache: files are hashed.
Digest keyOf(const std::string& yaml, const std::string& node, const InputDigests& inputs = {},
             const Registry& types = testRegistry()) {
  const Pipeline pipeline = loadPipelineText(yaml, types);
  FileDigests files;
  return nodeKey(pipeline.node(node), inputs, files);
}

Digest digestOfText(const std::string& text) { return digestOf(text.data(), text.size()); }

// The working directory for one scope (relative output paths start there).
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& folder) : previous_(fs::current_path()) { fs::current_path(folder); }
  ~WorkingDirectory() { fs::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

}  // namespace

TEST_CASE("key: a read file enters by its content, not its name", "[runtime][key]") {
  test::TempDir folder;
  const std::string points = "0 0 0\n1 0 0\n0 1 0\n";
  test::writeFile(folder / "a.xyz", points);
  test::writeFile(folder / "b.xyz", points);
  auto readKey = [&](const std::string& name) {
    return keyOf("pcflow: 1\nnodes:\n  raw: { type: ReadPoints, params: { path: " + (folder / name).string() + " } }\n",
                 "raw");
  };
  const Digest before = readKey("a.xyz");
  CHECK(readKey("b.xyz") == before);  // another name, the same bytes
  test::writeFile(folder / "a.xyz", "0 0 0\n1 0 0\n0 2 0\n");
  CHECK(readKey("a.xyz") != before);  // the same name, other bytes
}

TEST_CASE("key: the scans a .conf lists enter by their content too", "[runtime][key]") {
  test::TempDir folder;
  test::writeFile(folder / "a.xyz", "0 0 0\n1 0 0\n");
  test::writeFile(folder / "model.conf", "bmesh a.xyz 0 0 0 0 0 0 1\nbmesh b.xyz 0 0 0 0 0 0 1\n");
  auto readKey = [&] {
    return keyOf("pcflow: 1\nnodes:\n  raw: { type: ReadPoints, params: { path: " + (folder / "model.conf").string() + " } }\n",
                 "raw");
  };
  const Digest before = readKey();
  CHECK(readKey() == before);
  test::writeFile(folder / "a.xyz", "0 0 0\n2 0 0\n");
  const Digest edited = readKey();
  CHECK(edited != before);  // a scan's bytes, the .conf unchanged
  test::writeFile(folder / "b.xyz", "0 0 0\n");
  CHECK(readKey() != edited);  // a missing scan appearing
}

TEST_CASE("key: parameters enter typed, with defaults filled in", "[runtime][key]") {
  auto lineKey = [](const std::string& params) {
    return keyOf("pcflow: 1\nnodes:\n  line: { type: Line, params: { " + params + " } }\n", "line");
  };
  CHECK(lineKey("value: 1") != lineKey("value: 2"));
  CHECK(lineKey("value: 1") == lineKey("value: 1.0, n: 10"));  // n's default is 10
}

TEST_CASE("key: wiring enters as each port's name and its input digests", "[runtime][key]") {
  const std::string merge = "pcflow: 1\nnodes:\n  x: { type: Line }\n  y: { type: Line, params: { value: 2 } }\n"
                            "  merge: { type: Merge, in: { a: x, b: y } }\n";
  const Digest first = digestOfText("first"), second = digestOfText("second"), third = digestOfText("third");
  const Digest key = keyOf(merge, "merge", {{"a", {first}}, {"b", {second}}});
  CHECK(keyOf(merge, "merge", {{"a", {first}}, {"b", {third}}}) != key);   // another value on a port
  CHECK(keyOf(merge, "merge", {{"a", {second}}, {"b", {first}}}) != key);  // the same values, swapped
  CHECK(keyOf(merge, "merge", {{"a", {first}}}) != keyOf(merge, "merge", {{"b", {first}}}));  // the port's name
}

TEST_CASE("key: the node type and its implementation version", "[runtime][key]") {
  auto registryWith = [](const std::string& type, int version) {
    Registry types;
    types.add(NodeSpec(type, "a source").version(version).output("points", typeOf<PointCloud>()),
              [](NodeContext& context) { context.set("points", PointCloud()); });
    return types;
  };
  auto sourceKey = [](const Registry& types, const std::string& type) {
    return keyOf("pcflow: 1\nnodes:\n  source: { type: " + type + " }\n", "source", {}, types);
  };
  const Digest key = sourceKey(registryWith("Source", 1), "Source");
  CHECK(sourceKey(registryWith("Source", 2), "Source") != key);
  CHECK(sourceKey(registryWith("Other", 1), "Other") != key);
}

TEST_CASE("key: a written file enters by its absolute, normal path", "[runtime][key]") {
  test::TempDir work;
  fs::create_directories(work / "A");
  fs::create_directories(work / "B");
  const InputDigests points{{"points", {digestOfText("points")}}};
  auto sinkKey = [&](const std::string& path) {
    return keyOf("pcflow: 1\nnodes:\n  x: { type: Line }\n  save: { type: WritePoints, in: { points: x }, params: { path: " +
                     path + " } }\n",
                 "save", points);
  };
  Digest fromA;
  {
    WorkingDirectory inA(work / "A");
    fromA = sinkKey("out/x.ply");
    CHECK(sinkKey("out/./x.ply") == fromA);
    CHECK(sinkKey((work / "A" / "out" / "x.ply").string()) == fromA);
  }
  WorkingDirectory inB(work / "B");
  CHECK(sinkKey("out/x.ply") != fromA);  // another folder: another file to write
}

TEST_CASE("key: the disk store is namespaced by the build fingerprint", "[runtime][key]") {
  test::TempDir root;
  CHECK(DiskCache(root.path()).namespaceDir() == root.path() / ("v4-" + buildFingerprint()));

  const BuildInfo info{"0.1.0", "g++ 12", "x86_64", "Release"};
  const std::string library = "0123456789abcdef";
  const std::string base = fingerprintOf(info, library);
  CHECK(fingerprintOf({"0.2.0", "g++ 12", "x86_64", "Release"}, library) != base);
  CHECK(fingerprintOf({"0.1.0", "clang++ 16", "x86_64", "Release"}, library) != base);
  CHECK(fingerprintOf({"0.1.0", "g++ 12", "aarch64", "Release"}, library) != base);
  CHECK(fingerprintOf({"0.1.0", "g++ 12", "x86_64", "Debug"}, library) != base);
  CHECK(fingerprintOf(info, "fedcba9876543210") != base);

  // this build's fingerprint holds the bytes of the library binary itself
  Dl_info where{};
  REQUIRE(dladdr(reinterpret_cast<void*>(&buildFingerprint), &where) != 0);
  const std::string bytes = test::readFile(where.dli_fname);
  REQUIRE_FALSE(bytes.empty());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(checksum64(bytes.data(), bytes.size())));
  CHECK(buildFingerprint() == fingerprintOf(buildInfo(), hex));
}
