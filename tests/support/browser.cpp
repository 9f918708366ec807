#include "support/browser.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <thread>

#include "support/files.hpp"

extern char** environ;

namespace pcflow::test {

namespace {

bool isExecutable(const std::filesystem::path& file) {
  std::error_code error;
  return std::filesystem::is_regular_file(file, error) && ::access(file.c_str(), X_OK) == 0;
}

// NAME=VALUE entries as execve takes them, backed by `storage`.
std::vector<char*> pointers(std::vector<std::string>& storage) {
  std::vector<char*> out;
  for (auto& entry : storage) out.push_back(entry.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

std::filesystem::path chromiumPath() {
  if (const char* env = std::getenv("PCFLOW_CHROMIUM"); env && *env)
    return isExecutable(env) ? std::filesystem::path(env) : std::filesystem::path();
  const std::filesystem::path installed = "/usr/bin/chromium";
  return isExecutable(installed) ? installed : std::filesystem::path();
}

std::vector<std::string> chromiumFlags(const BrowserOptions& options) {
  // --headless ... --disable-sync: what this machine's closed network and a
  // root user need (no sandbox; no background connections, which would be
  // refused one by one). --use-angle=swiftshader --enable-unsafe-swiftshader:
  // WebGL on the CPU, since --disable-gpu leaves no hardware GL.
  std::vector<std::string> flags = {
      "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-dev-shm-usage",
      "--disable-extensions", "--no-default-browser-check", "--mute-audio", "--hide-scrollbars",
      "--force-device-scale-factor=1",
      "--window-size=" + std::to_string(options.width) + "," + std::to_string(options.height),
      "--virtual-time-budget=" + std::to_string(options.virtualTime.count()), "--dump-dom"};
  if (!options.screenshot.empty()) flags.push_back("--screenshot=" + options.screenshot.string());
  if (!options.webgl) flags.push_back("--disable-webgl");
  flags.insert(flags.end(), options.extraFlags.begin(), options.extraFlags.end());
  return flags;
}

BrowserResult runHeadless(const std::filesystem::path& chromium, const std::string& url,
                          const BrowserOptions& options) {
  const TempDir scratch;  // the profile, and the browser's output; removed at return
  const std::string outFile = (scratch / "dom.html").string(), errFile = (scratch / "stderr.txt").string();
  std::vector<std::string> args = {chromium.string()};
  for (auto& flag : chromiumFlags(options)) args.push_back(std::move(flag));
  args.push_back("--user-data-dir=" + (scratch / "profile").string());
  args.push_back(url);
  // Configuration and caches into the scratch folder too, not the user's home.
  std::vector<std::string> env = {"XDG_CONFIG_HOME=" + (scratch / "config").string(),
                                  "XDG_CACHE_HOME=" + (scratch / "cache").string()};
  for (char** entry = environ; *entry; ++entry)
    if (std::strncmp(*entry, "XDG_CONFIG_HOME=", 16) != 0 && std::strncmp(*entry, "XDG_CACHE_HOME=", 15) != 0)
      env.emplace_back(*entry);
  std::vector<char*> argv = pointers(args), envp = pointers(env);

  const pid_t child = ::fork();
  if (child == 0) {
    // Only async-signal-safe calls from here to exec (the test process has threads).
    ::setpgid(0, 0);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  BrowserResult result;
  if (child < 0) {
    result.log = std::string("fork failed: ") + std::strerror(errno);
    return result;
  }
  ::setpgid(child, child);  // also here: no race with the child's own call

  // Wait for the exit without reaping (WNOWAIT), so that the group id stays
  // ours while the group is killed: the browser's helpers go with it.
  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  siginfo_t info{};
  while (true) {
    info.si_pid = 0;
    if (::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == child)
      break;
    if (std::chrono::steady_clock::now() >= deadline) {
      result.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(-child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.dom = readFile(outFile);
  result.log = readFile(errFile);
  return result;
}

std::string fileUrl(const std::filesystem::path& file, const std::string& query) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string url = "file://";
  for (const char c : std::filesystem::absolute(file).lexically_normal().string()) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) || std::strchr("/-._~", c)) {
      url += c;
    } else {
      url += '%';
      url += kHex[byte >> 4];
      url += kHex[byte & 15];
    }
  }
  if (!query.empty()) url += "?" + query;
  return url;
}

std::optional<ElementText> findElement(const std::string& html, const std::string& id,
                                       const std::string& attribute) {
  const std::size_t idAt = html.find("id=\"" + id + "\"");
  if (idAt == std::string::npos) return std::nullopt;
  const std::size_t tagStart = html.rfind('<', idAt), tagEnd = html.find('>', idAt);
  if (tagStart == std::string::npos || tagEnd == std::string::npos) return std::nullopt;
  const std::string tag = html.substr(tagStart, tagEnd - tagStart);
  ElementText element;
  if (const std::size_t at = tag.find(" " + attribute + "=\""); at != std::string::npos) {
    const std::size_t begin = at + attribute.size() + 3;
    element.attribute = tag.substr(begin, tag.find('"', begin) - begin);
  }
  const std::size_t end = html.find("</", tagEnd);
  bool inTag = false;
  for (std::size_t i = tagEnd + 1; i < std::min(end, html.size()); ++i) {
    if (html[i] == '<') inTag = true;
    else if (html[i] == '>') inTag = false;
    else if (!inTag) element.text += html[i];
  }
  return element;
}

}  // namespace pcflow::test
