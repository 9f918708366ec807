// pcflow docs [DIR]: the node reference DIR/nodes.md and one page per node
// type, DIR/nodes/<Type>.md, with the picture its example pipeline
// DIR/examples/<Type>.yaml renders; and DIR/demo.png, the README's picture of
// pipelines/demo.yaml. For pcflow's developers, from the repository root
// (the examples name their data files from there): the docs test runs it
// with --check.
#include <unistd.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/graph/schema_docs.hpp"
#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::cli {
namespace {

namespace fs = std::filesystem;

struct DocsArgs {
  std::string dir = "docs";
  bool check = false;
};

// Where an example's Input nodes get their cloud from.
const char* kExampleCloud = "examples/data/torus.xyz";

std::string readText(const fs::path& file) { return readFileBytes(file); }

// Whether `file` already holds these bytes, or this picture (PNG bytes may
// differ between zlib builds; the pixels may not).
bool sameText(const fs::path& file, const std::string& text) {
  std::error_code error;
  return fs::exists(file, error) && readText(file) == text;
}
bool samePicture(const fs::path& file, const fs::path& fresh) {
  std::error_code error;
  if (!fs::exists(file, error)) return false;
  try {
    const RgbImage old = readPng(file), made = readPng(fresh);
    return old.width == made.width && old.height == made.height && old.pixels == made.pixels;
  } catch (const std::exception&) {
    return false;
  }
}

class DocsWriter {
 public:
  DocsWriter(fs::path dir, bool check) : dir_(std::move(dir)), check_(check) {}

  void text(const fs::path& file, const std::string& content) {
    if (sameText(file, content)) return;
    stale_.push_back(file);
    if (check_) return;
    AtomicFile out(file);
    out.stream() << content;
    out.commit();
  }
  void picture(const fs::path& file, const fs::path& fresh) {
    if (samePicture(file, fresh)) return;
    stale_.push_back(file);
    if (check_) return;
    AtomicFile out(file);
    out.stream() << readText(fresh);
    out.commit();
  }
  const std::vector<fs::path>& stale() const { return stale_; }

 private:
  fs::path dir_;
  bool check_;
  std::vector<fs::path> stale_;
};

// Runs the example with its picture written to `picture`; the page's text.
std::string runExample(const NodeSpec& spec, const fs::path& dir, const fs::path& scratch, const fs::path& picture) {
  const fs::path file = dir / "examples" / (spec.type() + ".yaml");
  if (!fs::exists(file))
    throw std::runtime_error("node type " + spec.type() + " has no example: write " + file.string() +
                             " (a pipeline whose Render node writes ${picture})");
  std::vector<std::string> overrides{"picture=" + picture.string()};
  const Pipeline declared = loadPipelineFile(file, builtinRegistry());
  for (const auto& param : declared.params)
    if (param.name == "out") overrides.push_back("out=" + (scratch / spec.type()).string());
  const Pipeline pipeline = loadPipelineFile(file, builtinRegistry(), {.overrides = overrides});
  RunOptions options{.useCache = false};
  std::string command;
  for (const auto& node : pipeline.nodes)
    if (node.spec().type() == "Input") {
      options.bindings[node.id] = Value::of(nodes::toPointCloud(readPoints(dir / kExampleCloud)));
      command = "pcflow run " + file.string() + " --input " + node.id + "=" + (dir / kExampleCloud).string();
    }
  Runtime runtime(builtinRegistry(), {});
  const RunResult result = runtime.run(pipeline, options);
  if (!result.ok()) throw std::runtime_error(file.string() + ": " + result.error());
  if (!fs::exists(picture)) throw std::runtime_error(file.string() + " wrote no picture to ${picture}");
  return nodePageMarkdown(spec, {.file = file.string(),
                                 .yaml = readText(file),
                                 .picture = spec.type() + ".png",
                                 .caption = pipeline.description,
                                 .command = command});
}

// The README's opening picture: what the demo's Render node draws.
void renderDemo(const fs::path& dir, const fs::path& scratch, const fs::path& picture) {
  const fs::path demo = dir / ".." / "pipelines" / "demo.yaml";
  const Pipeline pipeline = loadPipelineFile(demo, builtinRegistry(), {.overrides = {"out=" + scratch.string()}});
  Runtime runtime(builtinRegistry(), {});
  const RunResult result = runtime.run(pipeline, {.useCache = false});
  if (!result.ok()) throw std::runtime_error(demo.string() + ": " + result.error());
  fs::copy_file(scratch / "normals.png", picture, fs::copy_options::overwrite_existing);
}

int docs(const DocsArgs& args) {
  const fs::path dir = args.dir;
  const fs::path scratch = fs::temp_directory_path() / ("pcflow-docs-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  DocsWriter writer(dir, args.check);
  int status = kOk;
  try {
    if (!args.check) fs::create_directories(dir / "nodes");
    const Registry& registry = builtinRegistry();
    writer.text(dir / "nodes.md", nodeReferenceMarkdown(registry));
    renderDemo(dir, scratch / "demo", scratch / "demo.png");
    writer.picture(dir / "demo.png", scratch / "demo.png");
    for (const auto& type : registry.typeNames()) {
      const NodeSpec& spec = registry.find(type)->spec;
      const fs::path fresh = scratch / (type + ".png");
      const std::string page = runExample(spec, dir, scratch, fresh);
      writer.picture(dir / "nodes" / (type + ".png"), fresh);
      writer.text(dir / "nodes" / (type + ".md"), page);
    }
  } catch (const std::exception& e) {
    std::cerr << "pcflow docs: " << e.what() << '\n';
    status = kRuntimeError;
  }
  fs::remove_all(scratch);
  if (status != kOk) return status;
  for (const auto& file : writer.stale()) std::cout << (args.check ? "stale: " : "updated: ") << file.string() << '\n';
  if (writer.stale().empty()) std::cout << "the node pages are up to date\n";
  return args.check && !writer.stale().empty() ? kRuntimeError : kOk;
}

}  // namespace

Command addDocsCommand(CLI::App& app) {
  auto args = std::make_shared<DocsArgs>();
  CLI::App* command = app.add_subcommand("docs", "Regenerate the node reference and pages with their pictures (for pcflow's developers)");
  command->add_option("dir", args->dir, "the docs folder, holding examples/<Type>.yaml (default: docs)");
  command->add_flag("--check", args->check, "write nothing; exit 1 and list the files that are stale");
  return [args] { return docs(*args); };
}

}  // namespace pcflow::cli
