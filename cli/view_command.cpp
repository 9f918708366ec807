// pcflow view FILE...: point and mesh files as one self-contained HTML page
// with the WebGL viewer (runtime/html_viewer.hpp).
#include <iostream>
#include <set>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/scene_file.hpp"
#include "pcflow/runtime/html_viewer.hpp"

namespace pcflow::cli {
namespace {

struct ViewArgs {
  std::vector<std::string> files;
  std::string output = "view.html";
  std::size_t budget = 2'000'000;
  std::string title;
  std::string color;
  char up = 'z';
};

// A file's clouds (geometry/io/scene_file.hpp) with every column, and the
// triangles of a mesh file.
std::vector<ViewerLayer> readLayers(const std::string& file, const std::string& name) {
  std::vector<SceneCloud> clouds = readSceneFile(file);
  std::vector<ViewerLayer> layers;
  for (auto& cloud : clouds) {
    for (const auto& note : cloud.notes) std::cerr << "note: " << cloud.name << ": " << note << '\n';
    layers.push_back(viewerLayer(clouds.size() == 1 ? name : cloud.name, cloud.table));
    TriangleMesh mesh = triangulate(std::move(cloud.table));
    for (const auto& warning : mesh.warnings) std::cerr << "warning: " << cloud.name << ": " << warning << '\n';
    layers.back().triangles = std::move(mesh.triangles);
  }
  return layers;
}

int view(const ViewArgs& args) {
  // layers are named by file name, or by path where two names collide
  std::multiset<std::string> names;
  for (const auto& file : args.files) names.insert(std::filesystem::path(file).filename().string());
  std::vector<ViewerLayer> layers;
  for (const auto& file : args.files) {
    const std::string name = std::filesystem::path(file).filename().string();
    try {
      for (auto& layer : readLayers(file, names.count(name) > 1 ? file : name)) layers.push_back(std::move(layer));
    } catch (const std::exception& e) {
      std::cerr << "pcflow view: " << e.what() << '\n';
      return kRuntimeError;
    }
  }
  std::size_t total = 0, shown = 0;
  for (const auto& layer : layers) total += layer.positions.size();
  try {
    const std::string html = viewerHtml(
        layers, {.pointBudget = args.budget, .title = args.title, .upAxis = args.up, .colorBy = args.color}, &shown);
    AtomicFile out(args.output);
    out.stream() << html;
    out.commit();
  } catch (const std::exception& e) {
    std::cerr << "pcflow view: " << e.what() << '\n';
    return kRuntimeError;
  }
  std::cout << "wrote " << args.output << " (" << layers.size() << (layers.size() == 1 ? " layer, " : " layers, ")
            << shown << " of " << total << " points)\n";
  return kOk;
}

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* command = app.add_subcommand("view", "Write point and mesh files as one self-contained HTML 3D viewer");
  command->add_option("files", args->files, "files ReadPoints reads (PLY/OFF/OBJ faces shown as meshes), .normals files, Scanalyze .conf files (a layer per scan)")->required();
  command->add_option("-o,--output", args->output, "the HTML page (default: view.html)");
  command->add_option("--budget", args->budget, "points embedded at most, over all files (default: 2000000)")
      ->check(CLI::PositiveNumber);
  command->add_option("--title", args->title, "the page title (default: the file names)");
  command->add_option("--color", args->color, "the column shown first");
  command->add_option("--up", args->up, "the up axis of the orbit camera: x, y or z (default: z)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  return [args] { return view(*args); };
}

}  // namespace pcflow::cli
