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

#include <chrono>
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
  int exitCode = -1;
  std::string output;  // stdout and stderr together
  double seconds = 0;
};

// Runs `words` through the shell with stdout and stderr captured in `log`.
Ran run(const std::vector<std::string>& words, const fs::path& log, const std::string& environment = {}) {
  std::string command = environment;
  for (const auto& word : words) command += (command.empty() ? "" : " ") + quoted(word);
  command += " >" + quoted(log.string()) + " 2>&1 </dev/null";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  Ran ran;
  ran.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ran.exitCode = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ran.output = "$ " + command + "\n" + readFile(log);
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

  Workspace workspace;
  const fs::path& root = workspace.root();
  INFO("workspace (kept when a REQUIRE fails): " << root.string());
  if (run({cmake, "--version"}, root / "cmake-version.log").exitCode != 0) {
    const std::string reason = "needs cmake to build examples/host_app: '" + cmake + "' cannot be run";
    if (std::getenv("PCFLOW_SKIP_EXIT_CODE")) pcflow::test::exitSkipped(reason);
    WARN("skipped: " << reason);
    return;
  }
  const std::string libDir = cache.count("CMAKE_INSTALL_LIBDIR") ? cache["CMAKE_INSTALL_LIBDIR"] : "lib";
  const std::string includeDir = cache.count("CMAKE_INSTALL_INCLUDEDIR") ? cache["CMAKE_INSTALL_INCLUDEDIR"] : "include";
  const fs::path prefix = root / "prefix";

  // 1. install, as a user would
  const Ran install = run({cmake, "--install", binaryDir.string(), "--prefix", prefix.string()}, root / "install.log");
  INFO(install.output);
  REQUIRE(install.exitCode == 0);

  for (const char* folder : {"geometry", "graph", "nodes", "runtime"}) {
    INFO("installed headers of " << folder);
    CHECK_FALSE(filesIn(prefix / includeDir / "pcflow" / folder, ".hpp").empty());
  }
  const fs::path packageDir = prefix / libDir / "cmake" / "pcflow";
  REQUIRE(fs::is_regular_file(packageDir / "pcflowConfig.cmake"));
  // Relocatable: the package files locate everything from their own place.
  for (const fs::path& file : filesIn(packageDir, ".cmake")) {
    const std::string text = readFile(file);
    for (const fs::path& tree : {binaryDir, sourceDir, prefix}) {
      INFO(file.filename().string() << " must not name " << tree.string());
      CHECK(text.find(tree.string()) == std::string::npos);
    }
  }

  // 2. configure and build a copy of the example, so that no relative path
  // can reach back into the source tree
  const fs::path hostSource = root / "host_app";
  const fs::path hostBuild = root / "build";
  fs::create_directories(hostSource);
  for (const auto& entry : fs::directory_iterator(sourceDir / "examples" / "host_app"))
    if (entry.is_regular_file()) fs::copy_file(entry.path(), hostSource / entry.path().filename());

  std::vector<std::string> configure = {cmake, "-S", hostSource.string(), "-B", hostBuild.string(),
                                        "-DCMAKE_PREFIX_PATH=" + prefix.string(),
                                        "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
                                        "-DCMAKE_COMPILE_WARNING_AS_ERROR=ON",
                                        "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON",
                                        "-DCMAKE_BUILD_TYPE=" + (cache["CMAKE_BUILD_TYPE"].empty()
                                                                     ? std::string("Release")
                                                                     : cache["CMAKE_BUILD_TYPE"])};
  if (!cache["CMAKE_GENERATOR"].empty()) configure.insert(configure.end(), {"-G", cache["CMAKE_GENERATOR"]});
  if (!cache["CMAKE_MAKE_PROGRAM"].empty()) configure.push_back("-DCMAKE_MAKE_PROGRAM=" + cache["CMAKE_MAKE_PROGRAM"]);
  // the toolchain of the tree being installed: its compiler, and flags such
  // as -fsanitize=address that the host must share with libpcflow
  for (const char* variable : {"CMAKE_CXX_COMPILER", "CMAKE_CXX_FLAGS", "CMAKE_EXE_LINKER_FLAGS"})
    if (!cache[variable].empty()) configure.push_back(std::string("-D") + variable + "=" + cache[variable]);
  const Ran configured = run(configure, root / "configure.log");
  INFO(configured.output);
  REQUIRE(configured.exitCode == 0);
  // the installed package, not one found elsewhere on the system
  CHECK_THAT(configured.output, Catch::Contains("-- pcflow ") && Catch::Contains(packageDir.string()));

  const Ran built = run({cmake, "--build", hostBuild.string(), "--parallel", "2"}, root / "build.log");
  INFO(built.output);
  REQUIRE(built.exitCode == 0);
  // Only installed headers: no include path into the source tree or the
  // build tree's linked include folder.
  const std::string compileCommands = readFile(hostBuild / "compile_commands.json");
  CHECK_THAT(compileCommands, Catch::Contains((prefix / includeDir).string()));
  CHECK(compileCommands.find(binaryDir.string()) == std::string::npos);
  CHECK(compileCommands.find(sourceDir.string()) == std::string::npos);

  // 3. run it: exit 0 and the lines that say what was checked
  const fs::path executable = hostBuild / "host_app";
  REQUIRE(fs::is_regular_file(executable));
  const Ran ran = run({executable.string()}, root / "run.log", "env -u LD_LIBRARY_PATH");
  INFO(ran.output);
  CHECK(ran.exitCode == 0);
  CHECK_THAT(ran.output, Catch::Contains("ok   positions scaled by 2.5"));
  CHECK_THAT(ran.output, Catch::Contains("ok   normals are ±z within 1e-9"));
  CHECK_THAT(ran.output, Catch::Contains("ok   a second run is served from the memory cache"));
  CHECK_THAT(ran.output, Catch::Contains("host_app: caught PipelineError:"));
  CHECK_THAT(ran.output, Catch::Contains("has no parameter 'factr' (hint: did you mean \"factor\"?)"));
  CHECK_THAT(ran.output, Catch::Contains("checks passed"));
  CHECK(ran.output.find("FAIL") == std::string::npos);

#if defined(__GLIBC__)
  // 4. how the loader resolved it (what ldd prints): the versioned SONAME
  // libpcflow.so.N, found in the prefix through the executable's RUNPATH
  const Ran loaded = run({executable.string()}, root / "ldd.log", "env -u LD_LIBRARY_PATH LD_TRACE_LOADED_OBJECTS=1");
  INFO(loaded.output);
  REQUIRE(loaded.exitCode == 0);
  const auto at = loaded.output.find("libpcflow.so.");
  REQUIRE(at != std::string::npos);
  const auto lineEnd = loaded.output.find('\n', at);
  const std::string line = loaded.output.substr(at, lineEnd - at);
  const auto arrow = line.find(" => ");
  REQUIRE(arrow != std::string::npos);
  const fs::path resolved = line.substr(arrow + 4, line.rfind(" (") - arrow - 4);
  CHECK(fs::equivalent(resolved.parent_path(), prefix / libDir));
  CHECK(loaded.output.find("not found") == std::string::npos);
#endif
}
