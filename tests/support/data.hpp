// Access to ../shared/data (the real scans) from tests, with a clean skip
// when it is absent (a user's fresh clone has no ../shared).
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

namespace pcflow::test {

// The folder with the shared scans: $PCFLOW_DATA_DIR, else ../shared/data.
// Empty when neither exists.
std::filesystem::path dataDir();

// Ends the current test as skipped, with the reason printed. Under ctest the
// process exits with PCFLOW_SKIP_EXIT_CODE (ctest shows "Skipped"); run by
// hand, the test returns early with a warning.
[[noreturn]] void exitSkipped(const std::string& reason);

}  // namespace pcflow::test

// Skips the current test when ../shared/data is absent; yields the folder.
#define PCFLOW_REQUIRE_DATA(var)                                                        \
  const std::filesystem::path var = ::pcflow::test::dataDir();                          \
  if (var.empty()) {                                                                    \
    if (std::getenv("PCFLOW_SKIP_EXIT_CODE")) ::pcflow::test::exitSkipped(              \
        "needs ../shared/data (set PCFLOW_DATA_DIR): not found");                       \
    WARN("skipped: needs ../shared/data (set PCFLOW_DATA_DIR): not found");             \
    return;                                                                             \
  }
