// The docs stay true: the node reference is regenerated from the schemas and
// compared, and every example in README.md and docs/ is run. YAML blocks
// load (named ones, `<!-- file: x.yaml -->`, are written for the console
// blocks that follow); each `$ pcflow ...` line of a console block runs in a
// scratch folder with the exit code it states (`# exit N`, default 0) and
// prints the lines written under it; each C++ block is code that is
// compiled elsewhere in the repository.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/schema_docs.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "support/cli.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = PCFLOW_SOURCE_DIR;

struct Block {
  std::string language;
  std::string text;
  std::string fileName;  // from a preceding <!-- file: NAME --> marker
  int line = 0;          // of the opening fence
};

std::vector<Block> fencedBlocks(const fs::path& markdown) {
  std::vector<Block> blocks;
  std::istringstream lines(test::readFile(markdown));
  std::string line, pendingName;
  std::optional<Block> open;
  static const std::regex marker(R"(<!--\s*file:\s*(\S+)\s*-->)");
  for (int number = 1; std::getline(lines, line); ++number) {
    if (open) {
      if (line.rfind("```", 0) == 0) {
        blocks.push_back(*open);
        open.reset();
      } else {
        open->text += line + "\n";
      }
      continue;
    }
    std::smatch match;
    if (std::regex_search(line, match, marker)) {
      pendingName = match[1];
    } else if (line.rfind("```", 0) == 0) {
      open = Block{line.substr(3), "", pendingName, number};
      pendingName.clear();
    }
  }
  return blocks;
}

std::vector<fs::path> documentedFiles() {
  std::vector<fs::path> files{kSource / "README.md"};
  for (const auto& item : fs::directory_iterator(kSource / "docs"))
    if (item.path().extension() == ".md" && item.path().filename() != "nodes.md") files.push_back(item.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

// Sources a C++ example may quote from.
std::vector<fs::path> compiledSources() {
  std::vector<fs::path> files;
  for (const char* folder : {"examples", "tests", "runtime", "graph", "nodes"})
    for (const auto& item : fs::recursive_directory_iterator(kSource / folder))
      if (item.path().extension() == ".cpp" || item.path().extension() == ".hpp") files.push_back(item.path());
  return files;
}

}  // namespace

TEST_CASE("the node reference, node pages and pictures are what pcflow docs generates", "[docs]") {
  // Stale files are regenerated in the source tree (review and commit them),
  // and the test fails so that nobody forgets.
  const auto check = test::runCli({"docs", "docs", "--check"});
  INFO(check.out << check.err);
  if (check.exitCode == 1 && check.err.empty()) {
    const auto regenerate = test::runCli({"docs", "docs"});
    FAIL("the docs were stale and are regenerated; commit them:\n" << regenerate.out << regenerate.err);
  }
  CHECK(check.exitCode == 0);
  CHECK(check.out == "the node pages are up to date\n");
  Registry registry;
  registerBuiltinNodes(registry);
  for (const auto& type : registry.typeNames()) {
    INFO(type);
    CHECK(fs::exists(kSource / "docs/nodes" / (type + ".png")));
    CHECK_THAT(test::readFile(kSource / "docs/nodes" / (type + ".md")), Catch::Contains("](" + type + ".png)"));
  }
}

TEST_CASE("every example in README.md and docs/ runs", "[docs]") {
  Registry registry;
  registerBuiltinNodes(registry);
  const auto sources = compiledSources();
  for (const fs::path& markdown : documentedFiles()) {
    test::TempDir work;
    fs::copy(kSource / "pipelines", work / "pipelines");
    for (const Block& block : fencedBlocks(markdown)) {
      INFO(markdown.filename().string() << ":" << block.line);
      if (block.language == "yaml") {
        if (!block.fileName.empty()) test::writeFile(work / block.fileName, block.text);
        // named blocks may be broken on purpose; a console block says how
        if (block.fileName.empty()) CHECK_NOTHROW(loadPipelineText(block.text, registry));
      } else if (block.language == "console") {
        std::istringstream lines(block.text);
        std::string line;
        std::optional<test::CliResult> last;
        while (std::getline(lines, line)) {
          if (line.rfind("$ pcflow ", 0) != 0) {
            if (last && !trim(line).empty()) {
              INFO("expected in the output: " << trim(line));
              CHECK_THAT(last->out + last->err, Catch::Contains(trim(line)));
            }
            continue;
          }
          std::string command = line.substr(9);
          int expected = 0;
          if (const auto hash = command.find("  # exit "); hash != std::string::npos) {
            expected = std::stoi(command.substr(hash + 9));
            command.resize(hash);
          }
          std::vector<std::string> args;
          std::istringstream words(command);
          for (std::string word; words >> word;) args.push_back(word);
          // the default cache folder, kept out of the user's home
          last = test::runCli(args, {.cwd = work.path(), .env = {"XDG_CACHE_HOME=" + (work / "xdg-cache").string()}});
          INFO("$ pcflow " << command << "\n" << last->out << last->err);
          CHECK(last->exitCode == expected);
        }
      } else if (block.language == "cpp") {
        std::vector<std::string> wanted;
        std::istringstream lines(block.text);
        for (std::string line; std::getline(lines, line);)
          if (!trim(line).empty() && trim(line) != "...") wanted.push_back(trim(line));
        const bool found = std::any_of(sources.begin(), sources.end(), [&](const fs::path& file) {
          const std::string text = test::readFile(file);
          return std::all_of(wanted.begin(), wanted.end(), [&](const std::string& w) { return text.find(w) != std::string::npos; });
        });
        INFO(block.text);
        CHECK(found);
      }
    }
  }
}
