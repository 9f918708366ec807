// The pcflow subcommands: each registers its options on the CLI11 app and
// returns the exit code when it runs.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace pcflow::cli {

using Command = std::function<int()>;

// Each adds its subcommand to `app` and returns what runs it.
Command addRunCommand(CLI::App& app);
Command addValidateCommand(CLI::App& app);
Command addNodesCommand(CLI::App& app);
Command addDescribeCommand(CLI::App& app);
Command addGraphCommand(CLI::App& app);
Command addFmtCommand(CLI::App& app);
Command addCacheCommand(CLI::App& app);
Command addSnapshotCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addDocsCommand(CLI::App& app);

}  // namespace pcflow::cli
