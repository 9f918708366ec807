// Crop: the points inside a ball or an axis-aligned box (PointCloud::selectRows),
// optionally with the region's rim flagged as `boundary` (FloaterParam's outer loop).
#include <algorithm>
#include <cstdint>
#include <string>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/lengths.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/origin_column.hpp"

namespace pcflow::nodes {

static NodeSpec cropSpec() {
  return NodeSpec("Crop", "The points inside a ball or an axis-aligned box, their rim optionally flagged")
      .category("attributes")
      .version(1)
      .input("points", typeOf<PointCloud>())
      .output("points", typeOf<PointCloud>(),
              {.doc = "the points inside, in the input's order, every column kept; `origin` the input row (or the "
                      "input's own `origin`); `boundary` (u8, only when `rim` > 0) 1 within `rim` of the region's "
                      "border"})
      .param(Param::choice("shape", {"ball", "box"}).def("ball").doc(
          "ball: |p − center| <= radius; box: min <= p <= max, each coordinate"))
      .param(Param::reals("center").size(3).def(std::vector<double>{0, 0, 0}).doc("ball: its centre"))
      .param(Param::length("radius").def("1").above(0).doc("ball: its radius"))
      .param(Param::reals("min").size(3).def(std::vector<double>{-1, -1, -1}).doc("box: its lowest corner"))
      .param(Param::reals("max").size(3).def(std::vector<double>{1, 1, 1}).doc("box: its highest corner"))
      .param(Param::length("rim").def("0").min(0).doc(
          "> 0: flag the kept points within this distance of the region's border in a `boundary` column (the "
          "border of a patch cut from a surface); 0: no column"))
      // `boundary` only with a rim
      .probeColumns("points",
                    [](const ParamValues& params, const std::optional<std::vector<std::string>>& passed)
                        -> std::optional<std::vector<std::string>> {
                      if (!passed) return std::nullopt;
                      std::vector<std::string> columns = *passed;
                      std::vector<std::string> added{"origin"};
                      if (std::get<Length>(params.at("rim")).value > 0) added.push_back("boundary");
                      for (const std::string& name : added)
                        if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
                      return columns;
                    })
      .doc("A point on the border is inside; an empty selection is an error. The rim is a band `rim` deep, as "
           "thick as the sampling makes it: FloaterParam puts every point of its outer loop on the circle, so a "
           "band more than one point deep folds the triangles between its points there (a real hole's rim, from "
           "HoleDetect, is one point deep).");
}

static Vec3 vec3Param(NodeContext& context, std::string_view name) {
  const std::vector<double>& v = context.reals(name);
  return Vec3(v[0], v[1], v[2]);
}

static void runCrop(NodeContext& context) {
  const PointCloud& cloud = context.in<PointCloud>("points");
  const bool ball = context.text("shape") == "ball";
  const Vec3 center = vec3Param(context, "center"), low = vec3Param(context, "min"), high = vec3Param(context, "max");
  const double radius = ball ? resolveLength(context, "radius", cloud) : 0;
  if (!ball && !(low.array() <= high.array()).all())
    throw std::invalid_argument("the box's min must not exceed its max in any coordinate");
  // how far inside the region p is: its distance to the border (negative outside)
  auto depth = [&](const Vec3& p) {
    if (ball) return radius - (p - center).norm();
    return std::min((p - low).minCoeff(), (high - p).minCoeff());
  };
  std::vector<Index> rows;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (depth(cloud.positions()[i]) >= 0) rows.push_back(static_cast<Index>(i));
  if (rows.empty())
    throw std::invalid_argument("no point of the " + std::to_string(cloud.size()) + " is inside the " +
                                (ball ? "ball" : "box") + "; check `" + (ball ? "center` and `radius" : "min` and `max") +
                                "` against the cloud's extent");
  PointCloud cropped = withOrigin(cloud.selectRows(rows), cloud, rows);
  const double rim = resolveLength(context, "rim", cloud);
  if (rim > 0) {
    std::vector<std::uint8_t> boundary(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) boundary[k] = depth(cloud.positions()[rows[k]]) <= rim ? 1 : 0;
    const auto flagged = std::size_t(std::count(boundary.begin(), boundary.end(), 1));
    if (flagged == rows.size() || flagged == 0)
      context.warn(std::string(flagged ? "every" : "no") + " point kept is within the rim (" + shortNumber(rim) +
                   " of the region's surface" + (ball ? "" : ", every face of the box counting, a flat one too") +
                   "): the `boundary` flags say nothing; choose a rim of about a spacing");
    cropped = cropped.with(Column::typed("boundary", 1, std::move(boundary)));
  }
  context.note("kept", std::to_string(rows.size()) + " of " + std::to_string(cloud.size()));
  context.set("points", std::move(cropped));
}

void addCrop(Registry& registry) { registry.add(cropSpec(), runCrop); }

}  // namespace pcflow::nodes
