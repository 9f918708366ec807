// ReadPoints: a point file (PLY, XYZ, PCD, OFF, OBJ), or the scans of a
// Scanalyze .conf merged, as a PointCloud.
#include "pcflow/geometry/io/read_points.hpp"

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::nodes {

static ReadOptions readOptions(const ParamValues& params) {
  ReadOptions options;
  if (auto columns = params.find("columns"); columns != params.end())
    options.columns = std::get<std::vector<std::string>>(columns->second);
  options.dropInvalid = std::get<bool>(params.at("drop_invalid"));
  return options;
}

static NodeSpec readPointsSpec() {
  return NodeSpec("ReadPoints", "Read a point file: PLY, XYZ, PCD, OFF or OBJ vertices, or a Scanalyze .conf's scans as one cloud")
      .category("sources")
      .version(1)
      .output("points", typeOf<PointCloud>(), {.doc = "positions and every per-vertex property as a column"})
      .param(Param::inputPath("path")
                 .doc("the file; relative paths start from the working directory")
                 .alsoReads([](const std::string& path) {
                   std::vector<std::string> files;
                   for (const auto& file : filesAlsoRead(path)) files.push_back(file.string());
                   return files;
                 }))
      .param(Param::texts("columns").optional().doc(
          "XYZ only (or a .conf of XYZ scans): the name of each column, e.g. [x, y, z, intensity] (default: x y z, "
          "or x y z nx ny nz)"))
      .param(Param::boolean("drop_invalid").def(false).doc(
          "drop points with NaN or infinite coordinates (with a warning) instead of failing"))
      .probeColumns("points",
                    [](const ParamValues& params, const auto&) -> std::optional<std::vector<std::string>> {
                      return probeColumns(std::get<std::string>(params.at("path")), readOptions(params));
                    })
      .doc("PLY ascii and binary (both endians): scalar vertex properties become columns (`nx ny nz` -> "
           "`normal`, `red green blue` -> `color`), other elements (faces, `range_grid`) are skipped. XYZ: 3 or 6 "
           "columns, or a declared `columns` list. PCD v0.5 and v0.7: ascii, binary, binary_compressed. OFF and "
           "OBJ: vertices. A Scanalyze `.conf` (the Stanford scans' `bun.conf`): every scan it lists that exists, "
           "moved into the model's frame (a `normal` turned by the scan's rotation) and concatenated in file order, "
           "with an i32 column `scan`, the scan's position among those read (0-based); only the columns every scan "
           "has are kept (a warning names the others), a missing scan is a warning, and none existing an error.");
}

static void runReadPoints(NodeContext& context) {
  const std::string& path = context.text("path");
  PointTable table = readPoints(path, readOptions(context.params()));
  for (const auto& warning : table.warnings) context.warn(warning);
  if (table.positions.empty()) throw std::runtime_error("'" + path + "' holds no points");
  context.note("points", std::to_string(table.positions.size()));
  context.set("points", toPointCloud(std::move(table)));
}

void addReadPoints(Registry& registry) { registry.add(readPointsSpec(), runReadPoints); }

}  // namespace pcflow::nodes
