// The run records beside the cache (root/runs): pruned by `pcflow cache gc`,
// removed by `pcflow cache clear`.
#include <catch2/catch.hpp>

#include "pcflow/runtime/run_history.hpp"
#include "support/files.hpp"

using namespace pcflow;

namespace {

std::vector<NodeRecord> oneRecord() {
  NodeRecord record;
  record.id = "a";
  record.type = "Line";
  record.outcome = NodeOutcome::computed;
  return {record};
}

}  // namespace

TEST_CASE("run history: gc prunes records of pipelines that are gone, and old ones", "[runtime][store]") {
  test::TempDir work;
  const auto root = work / "cache";
  const auto kept = work / "kept.yaml", old = work / "old.yaml", gone = work / "gone.yaml";
  for (const auto& pipeline : {kept, old, gone}) {
    test::writeFile(pipeline, "pcflow: 1\n");
    saveRunHistory(runHistoryPath(root, pipeline, {}), pipeline, oneRecord());
  }
  std::filesystem::remove(gone);
  std::filesystem::last_write_time(runHistoryPath(root, old, {}),
                                   std::filesystem::file_time_type::clock::now() - std::chrono::hours(48));
  test::writeFile(root / "runs" / "0123456789abcdef01234567.json", "{\"nodes\": []}");  // says not whose: unusable

  CHECK(pruneRunHistory(root, std::nullopt) == 2);  // gone.yaml's and the anonymous one
  CHECK(std::filesystem::exists(runHistoryPath(root, old, {})));
  CHECK(pruneRunHistory(root, std::chrono::hours(24)) == 1);
  CHECK_FALSE(std::filesystem::exists(runHistoryPath(root, old, {})));
  CHECK(loadRunHistory(runHistoryPath(root, kept, {})).has_value());
  CHECK_FALSE(loadRunHistory(runHistoryPath(root, gone, {})).has_value());

  CHECK(clearRunHistory(root) == 1);
  CHECK_FALSE(std::filesystem::exists(root / "runs"));
}
