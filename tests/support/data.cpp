#include "support/data.hpp"

#include <cstdio>
#include <cstdlib>

namespace pcflow::test {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("PCFLOW_DATA_DIR"); env && *env) {
    if (std::filesystem::is_directory(env)) return env;
    return {};
  }
  const std::filesystem::path fallback = PCFLOW_DEFAULT_DATA_DIR;
  if (std::filesystem::is_directory(fallback)) return std::filesystem::canonical(fallback);
  return {};
}

void exitSkipped(const std::string& reason) {
  std::printf("SKIPPED: %s\n", reason.c_str());
  std::fflush(stdout);
  const char* code = std::getenv("PCFLOW_SKIP_EXIT_CODE");
  std::_Exit(code ? std::atoi(code) : 0);
}

}  // namespace pcflow::test
