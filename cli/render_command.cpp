// pcflow render FILE: the file's cloud (geometry/io/scene_file.hpp) bound to
// an Input node, and its mesh from ReadMesh, into a Render node; every Render
// parameter is an option.
#include <algorithm>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "run_report.hpp"
#include "pcflow/geometry/io/scene_file.hpp"
#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::cli {
namespace {

struct RenderArgs {
  std::string file;
  std::string output;
  std::map<std::string, std::string> values;  // Render parameter -> YAML text, as given
  std::vector<std::string> overrides;
  int threads = 0;
  std::string progress = "auto";
};

// The in-memory pipeline: the cloud bound to `points` (normals attached,
// invalid points dropped: geometry/io/scene_file.hpp), and for a mesh file
// ReadMesh on the file it came from. Paths are written as JSON strings,
// which YAML reads back verbatim.
std::string renderPipeline(const RenderArgs& args, const std::optional<std::filesystem::path>& meshFile) {
  std::string yaml = "pcflow: 1\nname: render\nnodes:\n  points: { type: Input }\n";
  if (meshFile) yaml += "  mesh: { type: ReadMesh, params: { path: " + nlohmann::json(meshFile->string()).dump() + " } }\n";
  yaml += "  render:\n    type: Render\n";
  yaml += meshFile ? "    in: { points: points, mesh: mesh }\n" : "    in: { points: points }\n";
  yaml += "    params:\n      path: " + nlohmann::json(args.output).dump() + "\n";
  // a mesh file shows its surface, coloured through its vertices
  if (meshFile && !args.values.count("draw_points")) yaml += "      draw_points: false\n";
  return yaml;
}

// The clouds of a scene file as one: a .conf's scans in their model frame,
// numbered in an integer column `scan`.
PointCloud mergedCloud(std::vector<SceneCloud> clouds) {
  if (clouds.size() == 1) return nodes::toPointCloud(std::move(clouds.front().table));
  PointTable merged;
  std::vector<std::int32_t> scan;
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    const PointTable& table = clouds[c].table;
    merged.positions.insert(merged.positions.end(), table.positions.begin(), table.positions.end());
    scan.insert(scan.end(), table.positions.size(), static_cast<std::int32_t>(c));
  }
  merged.columns.push_back({.name = "scan", .width = 1, .values = pcflow::ColumnValues(std::move(scan))});
  return nodes::toPointCloud(std::move(merged));
}

int render(RenderArgs args) {
  if (args.output.empty()) args.output = std::filesystem::path(args.file).stem().string() + ".png";
  std::vector<SceneCloud> clouds;
  try {
    clouds = readSceneFile(args.file);
  } catch (const std::exception& e) {
    std::cerr << "pcflow render: " << e.what() << '\n';
    return kRuntimeError;
  }
  // a mesh, unless a .conf moved it (ReadMesh would read it where it was)
  std::optional<std::filesystem::path> meshFile;
  if (clouds.size() == 1 && clouds.front().table.faceCount() > 0 && !clouds.front().moved) meshFile = clouds.front().source;
  for (const auto& cloud : clouds) {
    for (const auto& warning : cloud.table.warnings) std::cerr << "warning: " << cloud.name << ": " << warning << '\n';
    for (const auto& note : cloud.notes) std::cerr << "note: " << cloud.name << ": " << note << '\n';
  }
  std::vector<std::string> overrides;
  for (const auto& [name, value] : args.values) overrides.push_back("render." + name + "=" + value);
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  std::optional<Pipeline> pipeline;
  try {
    pipeline = loadPipelineText(renderPipeline(args, meshFile), builtinRegistry(),
                                {.overrides = overrides, .displayName = "pcflow render " + args.file});
  } catch (const PipelineError& error) {
    for (const auto& diagnostic : error.diagnostics()) std::cerr << diagnostic.text() << '\n';
    return kInvalid;
  }
  Runtime runtime(builtinRegistry(), {});  // one picture: nothing worth caching
  const std::unique_ptr<ProgressListener> progress = makeProgress(args.progress);
  RunOptions options{.threads = args.threads, .useCache = false, .progress = progress.get()};
  options.bindings["points"] = Value::of(mergedCloud(std::move(clouds)));
  const RunResult result = runInterruptibly(runtime, *pipeline, options);
  if (result.cancelled()) return kInterrupted;
  if (!result.ok()) {
    for (const auto& record : result.records())
      if (record.outcome == NodeOutcome::failed) std::cerr << "error: " << record.error << '\n';
    return kRuntimeError;
  }
  if (!progress) printWarnings(result, std::cerr);
  std::cout << "wrote " << args.output << '\n';
  return kOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Render a point or mesh file to a PNG (the Render node's options)");
  command->add_option("file", args->file,
                      "a file ReadPoints reads (PLY/OFF/OBJ faces are drawn as a mesh), a .normals file, or a Scanalyze .conf")
      ->required();
  command->add_option("-o,--output", args->output, "the PNG (default: the file's name with .png, here)");
  const NodeSpec& spec = builtinRegistry().find("Render")->spec;
  for (const Param& param : spec.params()) {
    if (param.name() == "path") continue;
    std::string flag = "--" + param.name();
    std::replace(flag.begin(), flag.end(), '_', '-');
    const std::string help = param.docText() + " (" + param.typeDescription() + ")";
    if (param.kind() == ParamKind::boolean) {
      // --wireframe / --no-wireframe
      command->add_flag_callback(flag, [args, name = param.name()] { args->values[name] = "true"; }, help);
      command->add_flag_callback("--no-" + flag.substr(2), [args, name = param.name()] { args->values[name] = "false"; },
                                 "the opposite of " + flag);
      continue;
    }
    command->add_option_function<std::string>(flag, [args, name = param.name()](const std::string& value) {
      args->values[name] = value;
    }, help);
  }
  command->add_option("--set", args->overrides, "override NODE.PARAM=VALUE of the render node (and, for a mesh file, of mesh)")->take_all();
  command->add_option("--threads,-j", args->threads, "worker threads (default: every core)")->check(CLI::NonNegativeNumber);
  command->add_option("--progress", args->progress, "auto, tty, json or none")
      ->check(CLI::IsMember({"auto", "tty", "json", "none"}));
  return [args] { return render(*args); };
}

}  // namespace pcflow::cli
