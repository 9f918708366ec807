// pcflow snapshot record | check | review | accept | reject.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/runtime/snapshot.hpp"

namespace pcflow::cli {
namespace {

struct SnapshotArgs {
  std::string target;  // a pipeline, a snapshot folder, or one .snap.new
  std::string dir = "tests/snapshots";
  std::vector<std::string> overrides;
  bool all = false;
  int threads = 0;
};

int runAndSnapshot(const SnapshotArgs& args, bool record) {
  auto pipeline = loadOrReport(args.target, args.overrides);
  if (!pipeline) return kInvalid;
  // No disk cache: a snapshot check must exercise the code as built now.
  Runtime runtime(builtinRegistry());
  RunOptions options;
  options.threads = args.threads;
  options.runSinks = false;  // snapshots observe what the sinks would write
  const RunResult result = runtime.run(*pipeline, options);
  if (!result.ok()) {
    std::cerr << "error: " << (result.cancelled() ? "interrupted" : result.error()) << '\n';
    return result.cancelled() ? kInterrupted : kRuntimeError;
  }
  SnapshotOptions snapshotOptions;
  snapshotOptions.dir = args.dir;
  snapshotOptions.allPorts = args.all;
  if (record) {
    for (const auto& verdict : recordSnapshots(*pipeline, result, snapshotOptions))
      std::cout << "recorded " << verdict.file.string() << '\n';
    return kOk;
  }
  bool ok = true;
  for (const auto& verdict : checkSnapshots(*pipeline, result, builtinRegistry(), snapshotOptions)) {
    if (verdict.status == SnapshotStatus::matched) {
      std::cout << "ok       " << verdict.name << '\n';
      continue;
    }
    ok = false;
    std::cout << (verdict.status == SnapshotStatus::missing ? "missing  " : "MISMATCH ") << verdict.name << '\n';
    for (const auto& line : verdict.differences) std::cout << "    " << line << '\n';
    if (!verdict.pending.empty())
      std::cout << "    new snapshot: " << verdict.pending.string() << " (pcflow snapshot review | accept | reject)\n";
  }
  return ok ? kOk : kRuntimeError;
}

// The pending snapshots a target names: one file, a pipeline's folder, or all.
std::vector<std::filesystem::path> pendingFor(const SnapshotArgs& args) {
  const std::filesystem::path target = args.target;
  if (target.string().ends_with(".snap.new")) return {target};
  if (args.target.empty()) return pendingSnapshots(args.dir);
  if (target.extension() == ".yaml" || target.extension() == ".yml") {
    auto pipeline = loadOrReport(args.target, args.overrides);
    if (!pipeline) throw std::invalid_argument("cannot load " + args.target);
    return pendingSnapshots(std::filesystem::path(args.dir) / pipeline->name);
  }
  return pendingSnapshots(target);
}

int review(const SnapshotArgs& args) {
  const auto pending = pendingFor(args);
  if (pending.empty()) {
    std::cout << "no pending snapshots\n";
    return kOk;
  }
  for (const auto& file : pending) {
    std::string accepted = file.string();
    accepted.replace(accepted.size() - 4, 4, "json");
    std::cout << file.string() << '\n';
    std::ifstream newIn(file), oldIn(accepted);
    const auto fresh = nlohmann::json::parse(newIn, nullptr, false);
    if (!oldIn) {
      std::cout << "    new snapshot (none recorded before)\n";
      continue;
    }
    const auto old = nlohmann::json::parse(oldIn, nullptr, false);
    const nlohmann::json diff = nlohmann::json::diff(old.value("summary", nlohmann::json()), fresh.value("summary", nlohmann::json()));
    for (const auto& change : diff)
      std::cout << "    " << change.value("op", "") << ' ' << change.value("path", "") << ": "
                << change.value("value", nlohmann::json()).dump() << '\n';
    if (diff.empty()) std::cout << "    summaries agree; the values differ beyond tolerance\n";
  }
  std::cout << pending.size() << " pending; `pcflow snapshot accept` or `reject` them\n";
  return kOk;
}

}  // namespace

Command addSnapshotCommand(CLI::App& app) {
  auto args = std::make_shared<SnapshotArgs>();
  CLI::App* command = app.add_subcommand("snapshot", "Snapshot-test pipeline outputs");
  command->require_subcommand(1);
  command->add_option("--dir", args->dir, "snapshot folder (default: tests/snapshots)");
  auto addRunOptions = [&](CLI::App* sub) {
    sub->add_option("pipeline", args->target, "the pipeline YAML file")->required();
    sub->add_option("--set", args->overrides, "override NAME=VALUE or NODE.PARAM=VALUE")->take_all();
    sub->add_flag("--all", args->all, "every node output, not only what the sinks receive");
    sub->add_option("--threads,-j", args->threads, "worker threads");
    sub->add_option("--dir", args->dir, "snapshot folder (default: tests/snapshots)");
  };
  CLI::App* record = command->add_subcommand("record", "Run and write the snapshots");
  addRunOptions(record);
  CLI::App* check = command->add_subcommand("check", "Run and compare with the snapshots");
  addRunOptions(check);
  CLI::App* reviewCommand = command->add_subcommand("review", "List pending .snap.new files and what changed");
  CLI::App* accept = command->add_subcommand("accept", "Make pending snapshots the recorded ones");
  CLI::App* reject = command->add_subcommand("reject", "Delete pending snapshots");
  for (CLI::App* sub : {reviewCommand, accept, reject}) {
    sub->add_option("target", args->target, "a pipeline, a snapshot folder or one .snap.new (default: all)");
    sub->add_option("--dir", args->dir, "snapshot folder (default: tests/snapshots)");
  }
  return [=] {
    if (record->parsed()) return runAndSnapshot(*args, true);
    if (check->parsed()) return runAndSnapshot(*args, false);
    if (reviewCommand->parsed()) return review(*args);
    if (!snapshotWritesAllowed()) {
      std::cerr << "snapshot: nothing is written under CI=true\n";
      return int(kInvalid);
    }
    const auto pending = pendingFor(*args);
    for (const auto& file : pending) {
      if (accept->parsed()) acceptSnapshot(file);
      else rejectSnapshot(file);
      std::cout << (accept->parsed() ? "accepted " : "rejected ") << file.string() << '\n';
    }
    if (pending.empty()) std::cout << "no pending snapshots\n";
    return int(kOk);
  };
}

}  // namespace pcflow::cli
