// The data and scoring side of the scale-space meshing benchmark (README.md
// here): the peers' input files from a point file, and the score of a mesh
// against its input points and the true surface (Digne et al. 2011, Fig. 13).
//
//   mesh_score points FILE POINTS.bin [--normals-out NORMALS.bin] [--ply POINTS.ply]
//   mesh_score score MESH INPUT.bin [--shape NAME]
//
// points: FILE is any point file readPoints reads, or a Scanalyze .conf
// (geometry/io/scene_file.hpp: every scan it lists that exists, moved into
// the model's frame, merged in the file's order). Writes its positions as the
// peers' .bin (bench/common/point_files.hpp), its `normal` column as
// NORMALS.bin when asked (FILE must have one), and POINTS.ply for pcflow: x y
// z, with nx ny nz exactly when NORMALS.bin is written, so that every tool
// gets the same information. Prints {"points", "scans", "mean_nn" (the mean
// distance to the nearest other point), "spacing" (estimateSpacing, the unit
// of `N spacing`), "diagonal"}.
//
// score: MESH is a PLY, OFF or OBJ with faces (readMesh's triangulation;
// none: 0 triangles), INPUT.bin the points the tool meshed. Prints
//   triangles, vertices      the mesh's triangles (after readMesh drops those
//                            with a repeated corner) and vertices;
//   referenced_vertices      the vertices some triangle uses;
//   input_vertex_fraction    the fraction of INPUT's points that a referenced
//                            vertex sits on (within 1e-6 of INPUT's
//                            bounding-box diagonal: float32 writers round);
//   foreign_vertices         referenced vertices on no input point (Poisson's
//                            are all of them);
//   barycentre_rmse, barycentre_max  with --shape: the distance of the
//                            triangles' barycentres to the Sample shape with
//                            its default parameters (shape.yaml samples it so);
//   checks                   checkMesh's counts (geometry/meshing/mesh_checks.hpp):
//                            non-manifold edges and vertices, inconsistently
//                            oriented edges, duplicate and degenerate faces,
//                            boundary edges and loops, Euler characteristic,
//                            self-intersecting pairs;
//   warnings                 readMesh's.
// Errors: a message on stderr and exit status 2.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../common/harness_args.hpp"
#include "../common/point_files.hpp"
#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/scene_file.hpp"
#include "pcflow/geometry/io/write_points.hpp"
#include "pcflow/geometry/meshing/mesh_checks.hpp"
#include "pcflow/geometry/metrics.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;

namespace {

const char* const kUsage =
    "usage: mesh_score points FILE POINTS.bin [--normals-out NORMALS.bin] [--ply POINTS.ply]\n"
    "       mesh_score score MESH INPUT.bin [--shape NAME]\n";

// Vertices closer than this fraction of the input's diagonal to an input point sit on it.
constexpr double kSameVertex = 1e-6;

struct Cloud {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // empty unless every scan has a `normal` column
  std::size_t scans = 0;
};

Cloud readCloud(const std::filesystem::path& file) {
  Cloud cloud;
  bool allNormals = true;
  std::vector<Vec3> normals;
  for (const SceneCloud& scan : readSceneFile(file)) {
    for (const std::string& warning : scan.table.warnings) std::cerr << scan.name << ": " << warning << "\n";
    cloud.positions.insert(cloud.positions.end(), scan.table.positions.begin(), scan.table.positions.end());
    const ColumnData* normal = scan.table.find("normal");
    allNormals = allNormals && normal != nullptr && normal->width == 3;
    if (allNormals)
      for (std::size_t i = 0; i < scan.table.positions.size(); ++i)
        normals.emplace_back(normal->values[3 * i], normal->values[3 * i + 1], normal->values[3 * i + 2]);
    ++cloud.scans;
  }
  if (allNormals) cloud.normals = std::move(normals);
  return cloud;
}

double meanNearestDistance(Positions points) {
  const KdTree tree(points);
  std::vector<Index> index;
  std::vector<double> squared;
  double sum = 0;
  for (const Vec3& p : points) {
    tree.knnDistinct(p, 1, index, squared);
    sum += std::sqrt(squared.at(0));
  }
  return sum / static_cast<double>(points.size());
}

void writeAtomically(const std::filesystem::path& target, const auto& write) {
  const std::filesystem::path tmp = target.string() + ".tmp";
  write(tmp);
  std::filesystem::rename(tmp, target);
}

int points(const bench::HarnessArgs& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("points expects FILE POINTS.bin");
  const Cloud cloud = readCloud(args.positional[0]);
  if (cloud.positions.size() < 7) throw std::invalid_argument("'" + args.positional[0] + "' holds under 7 points");
  const bool withNormals = args.options.count("normals-out") > 0;
  if (withNormals && cloud.normals.empty())
    throw std::invalid_argument("--normals-out: '" + args.positional[0] + "' has no `normal` column");
  writeAtomically(args.positional[1], [&](const auto& path) { writeBin(path, cloud.positions); });
  if (withNormals)
    writeAtomically(args.option("normals-out", ""), [&](const auto& path) { writeBin(path, cloud.normals); });
  if (args.options.count("ply")) {
    PointsView view{cloud.positions, {}};
    if (withNormals)
      view.columns.push_back({"normal", 3, ColumnType::f64, cloud.normals.data()->data(), cloud.normals.size()});
    writePoints(view, args.option("ply", ""));  // atomic itself
  }
  const nlohmann::json line = {{"points", cloud.positions.size()},
                               {"scans", cloud.scans},
                               {"mean_nn", meanNearestDistance(cloud.positions)},
                               {"spacing", estimateSpacing(cloud.positions)},
                               {"diagonal", boundingBoxDiagonal(cloud.positions)}};
  std::cout << line.dump() << std::endl;
  return 0;
}

int score(const bench::HarnessArgs& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("score expects MESH INPUT.bin");
  const TriangleMesh mesh = triangulate(readPoints(args.positional[0]));
  const std::vector<Vec3> input = readBin(args.positional[1]);
  if (input.empty()) throw std::invalid_argument("'" + args.positional[1] + "' holds no points");

  std::vector<char> referenced(mesh.vertices.size(), 0);
  for (const auto& triangle : mesh.triangles)
    for (const Index v : triangle) {
      if (v >= mesh.vertices.size())
        throw std::runtime_error("'" + args.positional[0] + "': a triangle uses vertex " + std::to_string(v) +
                                 " of " + std::to_string(mesh.vertices.size()));
      referenced[v] = 1;
    }
  const KdTree tree(input);
  const double tolerance = kSameVertex * boundingBoxDiagonal(input);
  std::vector<char> covered(input.size(), 0);
  std::size_t referencedCount = 0, foreign = 0;
  std::vector<Index> index;
  std::vector<double> squared;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!referenced[v]) continue;
    ++referencedCount;
    tree.knn(mesh.vertices[v], 1, index, squared);
    if (squared.at(0) <= tolerance * tolerance) covered[index[0]] = 1;
    else ++foreign;
  }
  const auto coveredCount = static_cast<std::size_t>(std::count(covered.begin(), covered.end(), 1));

  nlohmann::json line = {{"triangles", mesh.triangles.size()},
                         {"vertices", mesh.vertices.size()},
                         {"referenced_vertices", referencedCount},
                         {"input_points", input.size()},
                         {"input_vertex_fraction", static_cast<double>(coveredCount) / static_cast<double>(input.size())},
                         {"foreign_vertices", foreign},
                         {"warnings", mesh.warnings}};
  const MeshChecks checks = checkMesh(mesh.vertices, mesh.triangles);
  line["checks"] = {{"non_manifold_edges", checks.nonManifoldEdges},
                    {"non_manifold_vertices", checks.nonManifoldVertices},
                    {"inconsistent_edges", checks.inconsistentEdges},
                    {"duplicate_faces", checks.duplicateFaces},
                    {"degenerate_faces", checks.degenerateFaces},
                    {"boundary_edges", checks.boundaryEdges},
                    {"boundary_loops", checks.boundaryLoops},
                    {"euler_characteristic", checks.eulerCharacteristic},
                    {"self_intersections", checks.selfIntersections}};
  if (args.options.count("shape")) {
    std::vector<Vec3> barycentres;
    barycentres.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      barycentres.push_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3);
    const std::vector<double> distances = distancesToShape({.shape = parseShape(args.option("shape", ""))}, barycentres);
    const double rmse = rmsMagnitude(distances).value, max = maxMagnitude(distances).value;
    line["barycentre_rmse"] = std::isfinite(rmse) ? nlohmann::json(rmse) : nlohmann::json();
    line["barycentre_max"] = std::isfinite(max) ? nlohmann::json(max) : nlohmann::json();
  }
  std::cout << line.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const bench::HarnessArgs args = bench::parseHarnessArgs(argc, argv);
    if (args.op == "points") return points(args);
    if (args.op == "score") return score(args);
    std::cerr << kUsage;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n" << kUsage;
    return 2;
  }
}
