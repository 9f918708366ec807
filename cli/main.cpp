// pcflow: run, check and inspect point-cloud pipelines.
// Exit codes: 0 ok, 1 runtime error, 2 invalid pipeline or usage, 130 interrupted.
#include <iostream>
#include <map>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/runtime/build_info.hpp"

int main(int argc, char** argv) {
  using namespace pcflow::cli;
  CLI::App app{"pcflow — dataflow pipelines for point-cloud geometry processing"};
  app.set_version_flag("--version", "pcflow " + pcflow::buildInfo().version);
  app.require_subcommand(1);
  std::map<CLI::App*, Command> commands;
  for (auto add : {addRunCommand, addValidateCommand, addNodesCommand, addDescribeCommand, addGraphCommand,
                   addFmtCommand, addCacheCommand, addSnapshotCommand, addRenderCommand, addViewCommand, addDocsCommand}) {
    const std::size_t before = app.get_subcommands({}).size();
    Command command = add(app);
    commands[app.get_subcommands({})[before]] = std::move(command);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kInvalid;
  }
  try {
    for (auto& [subcommand, command] : commands)
      if (subcommand->parsed()) return command();
  } catch (const std::exception& e) {
    std::cerr << "pcflow: " << e.what() << '\n';
    return kRuntimeError;
  }
  return kInvalid;
}
