// What the pcflow subcommands share: exit codes, pipeline loading with
// diagnostics, size and duration parsing.
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/runtime/progress.hpp"
#include "pcflow/runtime/runtime.hpp"

namespace pcflow::cli {

enum ExitCode : int { kOk = 0, kRuntimeError = 1, kInvalid = 2, kInterrupted = 130 };

// The registry with every built-in node type.
const Registry& builtinRegistry();

// Loads and validates; on failure prints every diagnostic to stderr and
// returns nullopt (the caller exits with kInvalid).
std::optional<Pipeline> loadOrReport(const std::string& file, const std::vector<std::string>& overrides);

// "auto" (a live line on a terminal), "tty", "json" or "none" (nullptr).
std::unique_ptr<ProgressListener> makeProgress(const std::string& mode);

// Runtime::run with Ctrl-C / SIGTERM cancelling it cleanly (a second signal kills).
RunResult runInterruptibly(Runtime& runtime, const Pipeline& pipeline, const RunOptions& options);

// "512M", "2G", "1500000" -> bytes; std::invalid_argument otherwise.
std::uintmax_t parseBytes(const std::string& text);
// "90s", "30m", "12h", "7d" -> seconds; std::invalid_argument otherwise.
std::chrono::seconds parseDuration(const std::string& text);

}  // namespace pcflow::cli
