#include "support/cli.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <fstream>
#include <sstream>
#include <thread>

namespace pcflow::test {

CliResult runCli(const std::vector<std::string>& args, const CliOptions& options) {
  static int counter = 0;
  const auto base = std::filesystem::temp_directory_path() /
                    ("pcflow-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const std::string outFile = base.string() + ".out", errFile = base.string() + ".err";
  const pid_t child = fork();
  if (child == 0) {
    if (::chdir(options.cwd.c_str()) != 0) _exit(126);
    const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    for (const auto& entry : options.env) ::putenv(const_cast<char*>(entry.c_str()));
    std::vector<char*> argv;
    std::string program = PCFLOW_CLI_PATH;
    argv.push_back(program.data());
    std::vector<std::string> copies = args;
    for (auto& arg : copies) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    _exit(127);
  }
  std::optional<std::chrono::steady_clock::time_point> interrupted;
  if (options.interruptAfter || options.interruptWhenErrorContains) {
    const auto start = std::chrono::steady_clock::now();
    while (options.interruptWhenErrorContains &&
           readFile(errFile).find(*options.interruptWhenErrorContains) == std::string::npos &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (options.interruptAfter) std::this_thread::sleep_for(*options.interruptAfter);
    ::kill(child, SIGINT);
    interrupted = std::chrono::steady_clock::now();
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  CliResult result;
  if (interrupted)
    result.exitAfterInterrupt =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - *interrupted);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(outFile);
  result.err = readFile(errFile);
  std::filesystem::remove(outFile);
  std::filesystem::remove(errFile);
  return result;
}

}  // namespace pcflow::test
