// Running the built `pcflow` executable from tests: exit code and output.
#pragma once
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/files.hpp"

namespace pcflow::test {

struct CliResult {
  int exitCode = -1;  // the exit status, or 128 + signal
  std::string out, err;
  // From the SIGINT to the exit, when one was sent.
  std::optional<std::chrono::milliseconds> exitAfterInterrupt{};
};

struct CliOptions {
  std::filesystem::path cwd = PCFLOW_SOURCE_DIR;
  std::vector<std::string> env{};  // extra NAME=VALUE entries
  // Send SIGINT this long after the start (to test cancellation).
  std::optional<std::chrono::milliseconds> interruptAfter{};
  // Send it only once stderr contains this text (a sign the run is under way).
  std::optional<std::string> interruptWhenErrorContains{};
};

CliResult runCli(const std::vector<std::string>& args, const CliOptions& options = {});


}  // namespace pcflow::test
