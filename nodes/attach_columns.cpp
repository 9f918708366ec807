// AttachColumns: per-point columns from a text file whose rows follow the
// cloud's points (ground-truth normals shipped beside a cloud, like
// bunny100k.normals).
#include <algorithm>

#include "pcflow/geometry/io/xyz.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

// The column a file column joins: nx, ny, nz make `normal`.
static std::vector<std::string> joinedNames(const std::vector<std::string>& fileColumns) {
  std::vector<std::string> names;
  for (const auto& name : fileColumns) {
    const std::string joined = (name == "nx" || name == "ny" || name == "nz") ? "normal" : name;
    if (std::find(names.begin(), names.end(), joined) == names.end()) names.push_back(joined);
  }
  return names;
}

static NodeSpec attachColumnsSpec() {
  return NodeSpec("AttachColumns", "Add per-point columns read from a text file aligned with the points")
      .category("attributes")
      .version(1)
      .input("points", typeOf<PointCloud>())
      .output("points", typeOf<PointCloud>(), {.doc = "the input cloud with the file's columns added"})
      .param(Param::inputPath("path").doc("text file, one row per point, whitespace- or comma-separated"))
      .param(Param::texts("columns").doc("name of each file column; nx ny nz become `normal`"))
      .probeColumns("points",
                    [](const ParamValues& params, const std::optional<std::vector<std::string>>& passed)
                        -> std::optional<std::vector<std::string>> {
                      if (!passed) return std::nullopt;
                      auto columns = *passed;
                      for (const auto& name : joinedNames(std::get<std::vector<std::string>>(params.at("columns"))))
                        if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
                      return columns;
                    });
}

static void runAttachColumns(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const std::string& path = context.text("path");
  PointCloud result = cloud;
  for (auto& column : readColumnsText(path, context.texts("columns"))) {
    if (column.values.size() != cloud.size() * static_cast<std::size_t>(column.width))
      throw std::runtime_error("'" + path + "' has " + std::to_string(column.values.size() / static_cast<std::size_t>(column.width)) +
                               " rows; the cloud has " + std::to_string(cloud.size()) + " points");
    result = result.with(Column::fromValues(column.name, column.width, std::move(column.values)));
  }
  context.set("points", std::move(result));
}

void addAttachColumns(Registry& registry) { registry.add(attachColumnsSpec(), runAttachColumns); }

}  // namespace pcflow::nodes
