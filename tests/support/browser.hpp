// Headless Chromium for tests of the pages pcflow writes: the DOM after the
// page's scripts ran, and a screenshot; a clean skip where no Chromium is
// installed (a user's fresh clone, CI without the package).
#pragma once
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/data.hpp"

namespace pcflow::test {

// $PCFLOW_CHROMIUM when set (empty when that is not an executable), else
// /usr/bin/chromium when it is one; empty when there is none.
std::filesystem::path chromiumPath();

struct BrowserOptions {
  int width = 1000, height = 700;  // the window, and the screenshot, in pixels
  // Virtual time the page gets after loading before the DOM is dumped
  // (--virtual-time-budget): timers and animation frames within it run.
  std::chrono::milliseconds virtualTime{2000};
  // Wall-clock bound on the whole run; the browser's process group is killed past it.
  std::chrono::seconds timeout{60};
  std::filesystem::path screenshot = {};  // where to write a PNG; empty: none
  bool webgl = true;                      // false: --disable-webgl
  std::vector<std::string> extraFlags = {};
};

struct BrowserResult {
  int exitCode = -1;      // the exit status, or 128 + signal
  bool timedOut = false;  // killed at options.timeout
  std::string dom;        // --dump-dom: the serialized DOM after scripts ran
  std::string log;        // the browser's stderr
};

// The flags every run gets: headless, software WebGL (SwiftShader through
// ANGLE; no GPU needed), no network, sandbox or first-run work.
std::vector<std::string> chromiumFlags(const BrowserOptions& options);

// Runs `chromium` on `url` with a fresh temporary profile (removed after),
// in its own process group, bounded by options.timeout.
BrowserResult runHeadless(const std::filesystem::path& chromium, const std::string& url,
                          const BrowserOptions& options = {});

// file:///abs/path, percent-encoded, with `query` ("webgl=0") appended when given.
std::string fileUrl(const std::filesystem::path& file, const std::string& query = {});

// The value of attribute `attribute` of the element with id `id` in `html`,
// and that element's text (tags removed, entities as they are); nullopt when
// the element is absent. Enough for the pages under test, not an HTML parser.
struct ElementText {
  std::string attribute;
  std::string text;
};
std::optional<ElementText> findElement(const std::string& html, const std::string& id,
                                       const std::string& attribute);


}  // namespace pcflow::test

// Skips the current test when no Chromium is installed; yields its path.
#define PCFLOW_REQUIRE_CHROMIUM(var)                                                        \
  const std::filesystem::path var = ::pcflow::test::chromiumPath();                         \
  if (var.empty()) {                                                                        \
    if (std::getenv("PCFLOW_SKIP_EXIT_CODE")) ::pcflow::test::exitSkipped(                  \
        "needs Chromium (apt-get install chromium, or set PCFLOW_CHROMIUM): not found");    \
    WARN("skipped: needs Chromium (apt-get install chromium, or set PCFLOW_CHROMIUM): not found"); \
    return;                                                                                 \
  }
