// The data and scoring side of the denoising benchmark (README.md here):
// what the Compare node scores, on the benchmark's .bin files, through the
// same functions (geometry/metrics.hpp, sampling/shape_distance.hpp,
// meshing/mesh_distance.hpp).
//
//   denoise_score to-bin CLOUD.ply POINTS.bin
//   denoise_score score TRUTH.ply INPUT.bin OUT.bin [--normals NORMALS.bin]
//                 (--shape NAME | --mesh MESH.off) --noise FRACTION [--edge-band SPACINGS]
//
// to-bin: the positions of a point file (bench/denoise/make_data.yaml's
// output) as the peers' .bin.
//
// score: TRUTH.ply is the clean Sample output (truth.normal, and
// truth.edge_distance for the shapes with edges), INPUT.bin the noisy points
// the tool was given, OUT.bin (and NORMALS.bin) what it returned, row for
// row. Prints one JSON object:
//   rms, max         the distance of OUT to the true surface (the Sample shape
//                    with its default parameters, as make_data.yaml samples it,
//                    or the mesh's triangles);
//   normal_rms       the RMS unoriented angle to truth.normal, degrees, over
//                    the points with a normal (normal_undefined: zero normals);
//   normal_rms_near_edges, near_edge_points  the same over the points whose
//                    truth.edge_distance is below edge-band (default 2) spacings
//                    of TRUTH (Compare's `near_edges: 2 spacing`), when TRUTH
//                    has that column;
//   moved_beyond_3sigma  the points with |OUT - INPUT| > 3 sigma, sigma =
//                    FRACTION x TRUTH's bounding-box diagonal (AddNoise's
//                    position_sigma);
//   sigma, spacing   those two lengths;
//   input_spacing    INPUT's spacing, what `N spacing` resolves to on it (the
//                    run gives it to the tools that take a radius).
// Errors: a message on stderr and exit status 2.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/harness_args.hpp"
#include "../common/point_files.hpp"
#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/meshing/mesh_distance.hpp"
#include "pcflow/geometry/metrics.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;

namespace {

const char* const kUsage =
    "usage: denoise_score to-bin CLOUD.ply POINTS.bin\n"
    "       denoise_score score TRUTH.ply INPUT.bin OUT.bin [--normals NORMALS.bin]\n"
    "                     (--shape NAME | --mesh MESH.off) --noise FRACTION [--edge-band SPACINGS]\n";

double positiveNumber(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value) || value <= 0)
    throw std::invalid_argument(flag + " expects a positive number, got '" + text + "'");
  return value;
}

std::vector<Vec3> vectorColumn(const PointTable& table, const std::string& name) {
  const ColumnData* column = table.find(name);
  if (column == nullptr || column->width != 3) throw std::runtime_error("the truth has no vector column `" + name + "`");
  std::vector<Vec3> values(table.positions.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = Vec3(column->values[3 * i], column->values[3 * i + 1], column->values[3 * i + 2]);
  return values;
}

// |p - q| of every row.
std::vector<double> moves(Positions from, Positions to) {
  std::vector<double> lengths(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) lengths[i] = (to[i] - from[i]).norm();
  return lengths;
}

void requireRows(const std::vector<Vec3>& rows, std::size_t count, const std::string& what) {
  if (rows.size() != count)
    throw std::runtime_error(what + " has " + std::to_string(rows.size()) + " rows, the truth " + std::to_string(count));
}

int score(const bench::HarnessArgs& args) {
  if (args.positional.size() != 3) throw std::invalid_argument("score expects TRUTH.ply INPUT.bin OUT.bin");
  const PointTable truth = readPoints(args.positional[0]);
  const std::vector<Vec3> input = readBin(args.positional[1]);
  const std::vector<Vec3> output = readBin(args.positional[2]);
  const std::size_t count = truth.positions.size();
  requireRows(input, count, "INPUT.bin");
  requireRows(output, count, "OUT.bin");
  const double noise = positiveNumber("--noise", args.option("noise", ""));
  const double band = positiveNumber("--edge-band", args.option("edge-band", "2"));

  std::vector<double> distances;
  if (args.options.count("mesh")) {
    const TriangleMesh mesh = readMesh(args.option("mesh", ""));
    distances = TriangleMeshDistance(mesh.vertices, mesh.triangles).distances(output);
  } else if (args.options.count("shape")) {
    distances = distancesToShape({.shape = parseShape(args.option("shape", ""))}, output);
  } else {
    throw std::invalid_argument("score needs --shape NAME or --mesh MESH.off");
  }
  const double sigma = noise * boundingBoxDiagonal(truth.positions);
  const double spacing = estimateSpacing(truth.positions);

  std::ostringstream js;
  js.precision(9);
  bool first = true;
  const auto field = [&](const char* name, double value) {
    js << (first ? "" : ",") << "\"" << name << "\":";
    first = false;
    if (std::isfinite(value)) js << value; else js << "null";
  };
  js << "{";
  field("rms", rmsMagnitude(distances).value);
  field("max", maxMagnitude(distances).value);
  field("moved_beyond_3sigma", static_cast<double>(countAbove(moves(input, output), 3 * sigma).value));
  field("sigma", sigma);
  field("spacing", spacing);
  field("input_spacing", estimateSpacing(input));
  if (args.options.count("normals")) {
    const std::vector<Vec3> normals = readBin(args.option("normals", ""));
    requireRows(normals, count, "NORMALS.bin");
    const std::vector<Vec3> truthNormals = vectorColumn(truth, "truth.normal");
    const ErrorSummary all = rmsAngleDegrees(normals, truthNormals);
    field("normal_rms", all.value);
    field("normal_undefined", static_cast<double>(all.undefined));
    if (const ColumnData* edges = truth.find("truth.edge_distance")) {
      std::vector<std::uint8_t> far(count);
      for (std::size_t i = 0; i < count; ++i) far[i] = edges->values[i] < band * spacing ? 0 : 1;  // NaN: far
      const ErrorSummary near = rmsAngleDegrees(normals, truthNormals, {}, far);
      field("normal_rms_near_edges", near.value);
      field("near_edge_points", static_cast<double>(near.evaluated + near.undefined));
    }
  }
  js << "}";
  std::cout << js.str() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const bench::HarnessArgs args = bench::parseHarnessArgs(argc, argv);
    if (args.op == "to-bin") {
      if (args.positional.size() != 2) throw std::invalid_argument("to-bin expects CLOUD.ply POINTS.bin");
      const std::filesystem::path target = args.positional[1];
      writeBin(target.string() + ".tmp", readPoints(args.positional[0]).positions);
      std::filesystem::rename(target.string() + ".tmp", target);
      return 0;
    }
    if (args.op == "score") return score(args);
    std::cerr << kUsage;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n" << kUsage;
    return 2;
  }
}
