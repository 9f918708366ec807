// Embedding, as a user lives it: install pcflow to a fresh prefix, build
// examples/host_app against nothing but the installed files, run it. Proves
// the exported package is self-contained (no build- or source-tree paths, a
// versioned SONAME, the library found at run time without LD_LIBRARY_PATH)
// and that a host node registered through the public API runs in a pipeline.
//
// It drives the same cmake, generator and compiler that configured this
// build tree (read from its CMakeCache.txt), and skips only when no cmake
// can be run.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/data.hpp"

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// "KEY:TYPE=VALUE" lines of a CMakeCache.txt.
std::map<std::string, std::string> readCmakeCache(const fs::path& file) {
  std::map<std::string, std::string> entries;
  std::istringstream lines(readFile(file));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line[0] == '/') continue;
    const auto colon = line.find(':');
    const auto equals = line.find('=', colon);
    if (colon == std::string::npos || equals == std::string::npos) continue;
    entries[line.substr(0, colon)] = line.substr(equals + 1);
  }
  return entries;
}

std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Ran {
  std::string command;
  int exitCode = -1;
  std::string output;  // stdout and stderr together

  std::string text() const { return "$ " + command + "\n" + output; }
};

// Runs `words` through the shell, after `environment` (e.g. "env -u X"),
// with stdout and stderr captured in `log`.
Ran run(const std::vector<std::string>& words, const fs::path& log, const std::string& environment = {}) {
  Ran ran;
  ran.command = environment;
  for (const auto& word : words) ran.command += (ran.command.empty() ? "" : " ") + quoted(word);
  const int status = std::system((ran.command + " >" + quoted(log.string()) + " 2>&1 </dev/null").c_str());
  ran.exitCode = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ran.output = readFile(log);
  return ran;
}

// A scratch folder, removed at the end unless a REQUIRE failed (then kept,
// and named in the failure, for a look at the logs).
class Workspace {
 public:
  Workspace() {
    root_ = fs::temp_directory_path() / ("pcflow-embedding-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~Workspace() {
    std::error_code ignored;
    if (std::uncaught_exceptions() == 0) fs::remove_all(root_, ignored);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

std::vector<fs::path> filesIn(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  return files;
}

}  // namespace

TEST_CASE("host_app builds against an installed pcflow and passes its checks", "[embedding]") {
  const fs::path sourceDir = PCFLOW_SOURCE_DIR;
  const fs::path binaryDir = PCFLOW_BINARY_DIR;
  auto cache = readCmakeCache(binaryDir / "CMakeCache.txt");
  const std::string cmake = fs::is_regular_file(cache["CMAKE_COMMAND"]) ? cache["CMAKE_COMMAND"] : "cmake";
  if (run({cmake, "--version"}, "/dev/null").exitCode != 0) {
    const std::string reason = "needs cmake to build examples/host_app: '" + cmake + "' cannot be run";
    if (std::getenv("PCFLOW_SKIP_EXIT_CODE")) pcflow::test::exitSkipped(reason);
    WARN("skipped: " << reason);
    return;
  }
  const std::string libDir = cache.count("CMAKE_INSTALL_LIBDIR") ? cache["CMAKE_INSTALL_LIBDIR"] : "lib";
  const std::string includeDir = cache.count("CMAKE_INSTALL_INCLUDEDIR") ? cache["CMAKE_INSTALL_INCLUDEDIR"] : "include";
  const std::string buildType = cache["CMAKE_BUILD_TYPE"].empty() ? "Release" : cache["CMAKE_BUILD_TYPE"];

  Workspace workspace;
  const fs::path& root = workspace.root();
  INFO("workspace (kept when a REQUIRE fails): " << root.string());
  const fs::path prefix = root / "prefix";
  const fs::path packageDir = prefix / libDir / "cmake" / "pcflow";

  {  // 1. install, as a user would; the package must be relocatable
    const Ran install = run({cmake, "--install", binaryDir.string(), "--prefix", prefix.string()}, root / "install.log");
    INFO(install.text());
    REQUIRE(install.exitCode == 0);
    for (const char* folder : {"geometry", "graph", "nodes", "runtime"}) {
      INFO("installed headers of " << folder);
      CHECK_FALSE(filesIn(prefix / includeDir / "pcflow" / folder, ".hpp").empty());
    }
    REQUIRE(fs::is_regular_file(packageDir / "pcflowConfig.cmake"));
    // consumers compile the headers as C++20 because the target says so
    CHECK_THAT(readFile(packageDir / "pcflowTargets.cmake"),
               Catch::Contains("INTERFACE_COMPILE_FEATURES \"cxx_std_20\""));
    // the package files find everything relative to their own place
    for (const fs::path& file : filesIn(packageDir, ".cmake")) {
      const std::string text = readFile(file);
      for (const fs::path& tree : {binaryDir, sourceDir, prefix}) {
        INFO(file.filename().string() << " must not name " << tree.string());
        CHECK(text.find(tree.string()) == std::string::npos);
      }
    }
  }

  // 2. configure and build a copy of the example, so that no relative path
  // can reach back into the source tree
  const fs::path hostSource = root / "host_app";
  const fs::path hostBuild = root / "build";
  fs::create_directories(hostSource);
  for (const auto& entry : fs::directory_iterator(sourceDir / "examples" / "host_app"))
    if (entry.is_regular_file()) fs::copy_file(entry.path(), hostSource / entry.path().filename());
  {
    std::vector<std::string> configure = {cmake, "-S", hostSource.string(), "-B", hostBuild.string(),
                                          "-DCMAKE_PREFIX_PATH=" + prefix.string(),
                                          "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
                                          "-DCMAKE_COMPILE_WARNING_AS_ERROR=ON",
                                          "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON",
                                          "-DCMAKE_BUILD_TYPE=" + buildType};
    if (!cache["CMAKE_GENERATOR"].empty()) configure.insert(configure.end(), {"-G", cache["CMAKE_GENERATOR"]});
    // the toolchain of the tree being installed: its compiler, and flags such
    // as -fsanitize=address that the host must share with libpcflow
    for (const char* variable : {"CMAKE_MAKE_PROGRAM", "CMAKE_CXX_COMPILER", "CMAKE_CXX_FLAGS", "CMAKE_EXE_LINKER_FLAGS"})
      if (!cache[variable].empty()) configure.push_back(std::string("-D") + variable + "=" + cache[variable]);
    const Ran configured = run(configure, root / "configure.log");
    INFO(configured.text());
    REQUIRE(configured.exitCode == 0);
    // the package just installed, not one found elsewhere on the system
    CHECK_THAT(configured.output, Catch::Contains("-- pcflow ") && Catch::Contains(packageDir.string()));
  }
  {
    const Ran built = run({cmake, "--build", hostBuild.string(), "--parallel", "2"}, root / "build.log");
    INFO(built.text());
    REQUIRE(built.exitCode == 0);
    // only installed headers: no include path into the source tree or the
    // build tree's linked include folder
    const std::string compileCommands = readFile(hostBuild / "compile_commands.json");
    CHECK_THAT(compileCommands, Catch::Contains((prefix / includeDir).string()));
    CHECK(compileCommands.find(binaryDir.string()) == std::string::npos);
    CHECK(compileCommands.find(sourceDir.string()) == std::string::npos);
  }

  // 3. run it, without LD_LIBRARY_PATH: exit 0 and the lines that say what
  // was checked
  const fs::path executable = hostBuild / "host_app";
  REQUIRE(fs::is_regular_file(executable));
  {
    const Ran ran = run({executable.string()}, root / "run.log", "env -u LD_LIBRARY_PATH");
    INFO(ran.text());
    CHECK(ran.exitCode == 0);
    CHECK_THAT(ran.output, Catch::Contains("ok   positions scaled by 2.5"));
    CHECK_THAT(ran.output, Catch::Contains("ok   normals are ±z within 1e-9"));
    CHECK_THAT(ran.output, Catch::Contains("ok   a second run is served from the memory cache"));
    CHECK_THAT(ran.output, Catch::Contains("host_app: caught PipelineError:"));
    CHECK_THAT(ran.output, Catch::Contains("has no parameter 'factr' (hint: did you mean \"factor\"?)"));
    CHECK_THAT(ran.output, Catch::Contains("checks passed"));
    CHECK(ran.output.find("FAIL") == std::string::npos);
  }

#if defined(__GLIBC__)
  {  // 4. how the loader resolves it (what ldd prints): through the versioned
     // SONAME libpcflow.so.N, to the prefix, by the executable's RUNPATH
    const Ran loaded = run({executable.string()}, root / "ldd.log", "env -u LD_LIBRARY_PATH LD_TRACE_LOADED_OBJECTS=1");
    INFO(loaded.text());
    REQUIRE(loaded.exitCode == 0);
    CHECK(loaded.output.find("not found") == std::string::npos);
    const auto at = loaded.output.find("libpcflow.so.");
    REQUIRE(at != std::string::npos);
    const std::string line = loaded.output.substr(at, loaded.output.find('\n', at) - at);  // "libpcflow.so.0 => PATH (0x...)"
    const auto arrow = line.find(" => ");
    REQUIRE(arrow != std::string::npos);
    const fs::path resolved = line.substr(arrow + 4, line.rfind(" (") - arrow - 4);
    REQUIRE(fs::exists(resolved));
    CHECK(fs::equivalent(resolved.parent_path(), prefix / libDir));
  }
#endif
}
