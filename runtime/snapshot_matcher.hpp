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

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/runtime/snapshot.hpp"

namespace pcflow {

class MatchesSnapshot : public Catch::MatcherBase<Value> {
 public:
  explicit MatchesSnapshot(std::filesystem::path file, const Registry* types = nullptr)
      : file_(std::move(file)), types_(types) {}

  bool match(const Value& value) const override {
    std::ifstream in(file_);
    const auto stored = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    const Registry defaultTypes;
    differences_ = stored.is_object() ? compareWithSnapshot(stored, value, types_ ? *types_ : defaultTypes)
                                      : std::vector<std::string>{"no snapshot at " + file_.string()};
    if (!differences_.empty() && snapshotWritesAllowed()) {
      std::filesystem::path pending = file_;
      pending.replace_extension();  // drop .json
      pending.replace_extension(".snap.new");
      std::filesystem::create_directories(pending.parent_path());
      AtomicFile out(pending);
      out.stream() << makeSnapshot(value, file_.stem().string(), 256 * 1024).dump(2) << '\n';
      out.commit();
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
  mutable std::vector<std::string> differences_;
};

}  // namespace pcflow
