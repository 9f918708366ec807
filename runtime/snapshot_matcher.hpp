// The snapshot check as a Catch2 (v2) matcher, so host applications
// snapshot-test their own pipelines:
//
//   REQUIRE_THAT(result.output("pca", "points"), pcflow::MatchesSnapshot("tests/snapshots/mine/pca.points.snap.json"));
//
// A missing or mismatched snapshot fails and writes <name>.snap.new beside it
// (not under CI=true); `pcflow snapshot review | accept | reject` resolve it.
#pragma once
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pcflow/runtime/snapshot.hpp"

namespace pcflow {

class MatchesSnapshot : public Catch::MatcherBase<Value> {
 public:
  explicit MatchesSnapshot(std::filesystem::path file, const Registry* types = nullptr,
                           std::size_t payloadLimit = SnapshotOptions{}.payloadLimit)
      : file_(std::move(file)), types_(types), payloadLimit_(payloadLimit) {}

  bool match(const Value& value) const override {
    std::ifstream in(file_);
    const auto stored = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    const Registry defaultTypes;
    differences_ = stored.is_object() ? compareWithSnapshot(stored, value, types_ ? *types_ : defaultTypes)
                                      : std::vector<std::string>{"no snapshot at " + file_.string()};
    if (!differences_.empty() && snapshotWritesAllowed()) {
      // as `pcflow snapshot check` does: the stored tolerances and source are kept
      const std::string source = stored.is_object() ? stored.value("source", file_.stem().string()) : file_.stem().string();
      writePendingSnapshot(pendingSnapshotFor(file_), value, source, stored.is_object() ? &stored : nullptr,
                           payloadLimit_);
    }
    return differences_.empty();
  }

  std::string describe() const override {
    std::ostringstream text;
    text << "matches snapshot " << file_.string();
    for (const auto& line : differences_) text << "\n  " << line;
    return text.str();
  }

 private:
  std::filesystem::path file_;
  const Registry* types_;
  std::size_t payloadLimit_;
  mutable std::vector<std::string> differences_;
};

}  // namespace pcflow
