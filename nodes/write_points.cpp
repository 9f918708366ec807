// WritePoints: a PointCloud as PLY (binary or ascii) or XYZ, every column a
// property; written to a temporary name and renamed when complete.
#include "pcflow/geometry/io/write_points.hpp"

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/output_file.hpp"
#include "pcflow/nodes/point_table_conversion.hpp"

namespace pcflow::nodes {

static NodeSpec writePointsSpec() {
  return NodeSpec("WritePoints", "Write a point cloud as PLY (binary or ascii) or XYZ")
      .category("sinks")
      .version(1)
      .input("points", typeOf<PointCloud>())
      .param(Param::outputPath("path").doc("the file to write; its folder is created"))
      .param(Param::choice("format", {"auto", "ply", "ply_ascii", "xyz"}).def("auto").doc(
          "auto: from the extension (.xyz -> xyz, otherwise binary ply)"))
      .doc("PLY: x y z as doubles, then every column as properties (normal -> nx ny nz). XYZ: x y z, plus "
           "nx ny nz when the cloud has normals. The file appears complete or not at all.");
}

static void runWritePoints(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const std::filesystem::path path = context.text("path");
  std::string format = context.text("format");
  if (format == "auto") {
    const std::string extension = lowercaseExtension(path);
    format = extension == ".xyz" ? "xyz" : "ply";
  }
  const PointFormat pointFormat = format == "xyz" ? PointFormat::xyz : format == "ply_ascii" ? PointFormat::ply_ascii : PointFormat::ply;
  if (pointFormat == PointFormat::xyz && !cloud.columns().empty() && !(cloud.columns().size() == 1 && cloud.has("normal")))
    context.warn("XYZ keeps positions and normals only; the other columns are not written");
  context.throwIfCancelled();
  createOutputFolder(path);
  context.wrote(writePoints(toPointsView(cloud), path, pointFormat, context.progress(cloud.size())));
}

void addWritePoints(Registry& registry) { registry.add(writePointsSpec(), runWritePoints); }

}  // namespace pcflow::nodes
