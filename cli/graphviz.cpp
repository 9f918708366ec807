#include "graphviz.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace pcflow::cli {

static std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

static std::filesystem::path findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "/usr/bin:/bin");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(folder) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::string runGraphviz(const std::string& dot, const std::string& format) {
  const std::filesystem::path program = findOnPath("dot");
  if (program.empty())
    throw std::runtime_error("--format " + format + " needs Graphviz's `dot`: install the Debian package graphviz");
  const auto base = std::filesystem::temp_directory_path() / ("pcflow-graph-" + std::to_string(::getpid()));
  const std::string input = base.string() + ".dot", output = base.string() + "." + format,
                    errors = base.string() + ".err";
  {
    std::ofstream out(input, std::ios::binary);
    out << dot;
  }
  const std::string formatFlag = "-T" + format, outputFlag = "-o" + output;
  std::vector<char*> argv{const_cast<char*>(program.c_str()), const_cast<char*>(formatFlag.c_str()),
                          const_cast<char*>(outputFlag.c_str()), const_cast<char*>(input.c_str()), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned == 0) waitpid(child, &status, 0);
  std::string result = readAll(output), message = readAll(errors);
  for (const auto& file : {input, output, errors}) std::filesystem::remove(file);
  if (spawned != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || result.empty())
    throw std::runtime_error("Graphviz's dot failed" + (message.empty() ? std::string() : ": " + message));
  return result;
}

}  // namespace pcflow::cli
