#include "cli_common.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>

#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/progress_printers.hpp"

namespace pcflow::cli {

namespace {

std::atomic<Runtime*> gRuntime{nullptr};

// Ctrl-C / SIGTERM: ask the run to stop cleanly; a second signal kills.
extern "C" void onSignal(int signal) {
  if (Runtime* runtime = gRuntime.load()) runtime->cancel();
  std::signal(signal, SIG_DFL);
}

}  // namespace

std::unique_ptr<ProgressListener> makeProgress(const std::string& mode) {
  if (mode == "json") return std::make_unique<JsonProgress>(std::cerr);
  if (mode == "tty" || mode == "auto") return std::make_unique<TerminalProgress>(std::cerr, isatty(STDERR_FILENO));
  return nullptr;
}

RunResult runInterruptibly(Runtime& runtime, const Pipeline& pipeline, const RunOptions& options) {
  gRuntime = &runtime;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  RunResult result = runtime.run(pipeline, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  gRuntime = nullptr;
  return result;
}

const Registry& builtinRegistry() {
  static const Registry registry = [] {
    Registry built;
    registerBuiltinNodes(built);
    return built;
  }();
  return registry;
}

std::optional<Pipeline> loadOrReport(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    return loadPipelineFile(file, builtinRegistry(), {.overrides = overrides});
  } catch (const PipelineError& error) {
    for (const auto& diagnostic : error.diagnostics()) std::cerr << diagnostic.text() << '\n';
    const std::size_t count = error.diagnostics().size();
    std::cerr << file << ": " << count << (count == 1 ? " error" : " errors") << ", nothing was run\n";
    return std::nullopt;
  }
}

static double parseNumberWithSuffix(const std::string& text, std::string& suffix) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument("not a number: '" + text + "'");
  }
  suffix = text.substr(used);
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number: '" + text + "'");
  if (value < 0) throw std::invalid_argument("negative: '" + text + "'");
  return value;
}

std::uintmax_t parseBytes(const std::string& text) {
  std::string suffix;
  const double value = parseNumberWithSuffix(text, suffix);
  double scale = 1;
  if (suffix.empty() || suffix == "B") scale = 1;
  else if (suffix == "K" || suffix == "k" || suffix == "KB" || suffix == "kB") scale = 1e3;
  else if (suffix == "M" || suffix == "MB") scale = 1e6;
  else if (suffix == "G" || suffix == "GB") scale = 1e9;
  else if (suffix == "T" || suffix == "TB") scale = 1e12;
  else throw std::invalid_argument("unknown size unit in '" + text + "' (use K, M, G or T)");
  // more than 2^64 bytes is "no limit", never a wrapped-around small one
  constexpr auto most = std::numeric_limits<std::uintmax_t>::max();
  return value * scale >= static_cast<double>(most) ? most : static_cast<std::uintmax_t>(value * scale);
}

std::chrono::seconds parseDuration(const std::string& text) {
  std::string suffix;
  const double value = parseNumberWithSuffix(text, suffix);
  double scale = 1;
  if (suffix.empty() || suffix == "s") scale = 1;
  else if (suffix == "m" || suffix == "min") scale = 60;
  else if (suffix == "h") scale = 3600;
  else if (suffix == "d") scale = 86400;
  else throw std::invalid_argument("unknown duration unit in '" + text + "' (use s, m, h or d)");
  // a longer age than a clock can count is "forever", never a wrapped-around one
  constexpr auto most = std::numeric_limits<std::chrono::seconds::rep>::max();
  return std::chrono::seconds(value * scale >= static_cast<double>(most) ? most
                                                                          : static_cast<std::chrono::seconds::rep>(value * scale));
}

}  // namespace pcflow::cli
