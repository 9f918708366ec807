// The data and scoring side of the hole-filling benchmark (README.md here,
// issue 13): cut ball-shaped holes out of a cloud with a known surface, and
// score any method's filled points against that surface with one set of rules.
//
//   hole_bench cut TRUTH DIR --radius R --holes K [--shape NAME] [--seed S]
//   hole_bench score OUTPUT DIR --rule flag|far|mesh
//
// cut: TRUTH is a point file (a Sample shape's PLY with its `normal`, or the
// bunny's .xyz). s is its mean nearest-neighbour distance. K centres are
// chosen on the surface: TRUTH's points in a fixed pseudo-random order
// (mix64(seed ^ i)), each accepted when its ball of radius (R + 3) s is
// disc-like (every truth point in it within half that radius of their PCA
// plane: one sheet, not two), lies inside a height field's square, or, with
// no --shape, above the lowest 10% of the cloud in y (the bunny's base, where
// the scanned model has holes of its own), and its centre is at least
// 3 R s + 6 s from every centre accepted before. K = 1 takes the first centre
// of the K = 5 sequence. Removes every point within R s of a centre. Writes
// into DIR: holed.ply (x y z, with nx ny nz when TRUTH has normals: pcflow's
// input), holed.bin and holed.normals.bin (the peers', point_files.hpp),
// removed.bin, and case.json; prints case.json: spacing (s), nn_cv (the
// coefficient of variation of TRUTH's nearest-neighbour distances), density
// (points per unit area of a uniform random sampling whose mean
// nearest-neighbour distance is s: 1 / (2 s)^2), points, removed, shape,
// normals, holes [{centre, radius}].
//
// score: the filled points of OUTPUT by one rule,
//   flag   OUTPUT's rows whose `filled` column is 1 (pcflow's MLSHoleFill);
//   far    OUTPUT's points farther than 0.5 s from every point of holed.bin
//          (an upsampler's output: PCL's MLS; OUTPUT may be a .bin);
//   mesh   OUTPUT's triangles sampled uniformly at `density` (area times
//          points per area, pcflow's sampleMesh, seed 1), kept inside the
//          hole balls grown by s (a reconstruction: Open3D's Poisson);
// then prints, over the filled points: filled; rms and max distance to the
// true surface (exact, distancesToShape, with --shape in case.json; else to
// the plane of the nearest point of holed + removed, inside a hole a removed
// one, fitted by PCA to its 10 nearest points of holed + removed); rms_inside
// and filled_inside (the same over the filled points not polluting: within
// 0.5 s of a hole ball); coverage (the fraction of removed points with
// a filled point within 1.5 s); pollution (filled points more than 0.5 s
// outside every hole ball); nn_mean (mean distance of a filled point to its
// nearest other point of holed + filled, in s) and nn_cv (their coefficient
// of variation) and cv_ratio (nn_cv / case.json's nn_cv).
// Errors: a message on stderr and exit status 2.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../common/harness_args.hpp"
#include "../common/point_files.hpp"
#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/write_points.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/mesh_sampling.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;
namespace fs = std::filesystem;

namespace {

const char* const kUsage =
    "usage: hole_bench cut TRUTH DIR --radius R --holes K [--shape NAME] [--seed S]\n"
    "       hole_bench score OUTPUT DIR --rule flag|far|mesh\n";

constexpr double kCandidateMargin = 3;     // spacings beyond the hole that must be one sheet (and inside the patch)
constexpr double kSeparationMargin = 6;    // spacings between hole balls beyond 3 R
constexpr double kBaseFraction = 0.1;      // no --shape: no centre in the lowest 10% in y
constexpr double kCoverageRadius = 1.5;    // spacings
constexpr double kPollutionMargin = 0.5;   // spacings outside every ball
constexpr double kFarFromInput = 0.5;      // spacings: an upsampler's new point
constexpr double kMeshBallGrowth = 1;      // spacings: Poisson's samples kept in the balls grown by this
constexpr std::size_t kPlaneNeighbors = 10;

bool isHeightField(Shape shape) {
  return shape == Shape::plane || shape == Shape::wave1 || shape == Shape::wave2 || shape == Shape::sharp ||
         shape == Shape::paraboloid || shape == Shape::saddle;
}

struct Hole {
  Vec3 centre;
  double radius;
};

// Distance of each query to its nearest point of `points` (the nearest other
// point, at a positive distance, when the queries are among the points).
std::vector<double> nearestDistances(Positions points, Positions queries, bool queriesInPoints) {
  const KdTree tree(points);
  std::vector<double> result(queries.size());
  std::vector<Index> index;
  std::vector<double> squared;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (queriesInPoints) tree.knnDistinct(queries[i], 1, index, squared);
    else tree.knn(queries[i], 1, index, squared);
    result[i] = squared.empty() ? std::nan("") : std::sqrt(squared[0]);
  }
  return result;
}

struct MeanCv {
  double mean = 0, cv = 0;
};
MeanCv meanCv(const std::vector<double>& values) {
  if (values.empty()) return {std::nan(""), std::nan("")};
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double var = 0;
  for (const double v : values) var += (v - mean) * (v - mean);
  return {mean, std::sqrt(var / n) / mean};
}

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

int cut(const bench::HarnessArgs& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("cut expects TRUTH DIR");
  const fs::path dir = args.positional[1];
  const double radiusSpacings = std::stod(args.option("radius", "0"));
  const int holeCount = std::stoi(args.option("holes", "0"));
  const std::uint64_t seed = std::stoull(args.option("seed", "1"));
  if (!(radiusSpacings > 0)) throw std::invalid_argument("--radius (in spacings) must be positive");
  if (holeCount < 1) throw std::invalid_argument("--holes must be at least 1");
  const std::string shapeName = args.option("shape", "");
  const bool analytic = !shapeName.empty();
  const Shape shape = analytic ? parseShape(shapeName) : Shape::sphere;
  const SampleOptions shapeOptions{.shape = shape};

  const PointTable truth = readPoints(args.positional[0]);
  const Positions points = truth.positions;
  if (points.size() < 100) throw std::invalid_argument("'" + args.positional[0] + "' holds under 100 points");
  const ColumnData* normalColumn = truth.find("normal");
  const bool withNormals = normalColumn != nullptr && normalColumn->width == 3;

  const MeanCv nn = meanCv(nearestDistances(points, points, true));
  const double s = nn.mean, radius = radiusSpacings * s, reach = radius + kCandidateMargin * s;

  double minY = points[0].y(), maxY = points[0].y();
  for (const Vec3& p : points) minY = std::min(minY, p.y()), maxY = std::max(maxY, p.y());
  const double baseY = minY + kBaseFraction * (maxY - minY);

  std::vector<std::uint64_t> rank(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) rank[i] = mix64(seed ^ i);
  std::vector<Index> order(points.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return rank[a] < rank[b] || (rank[a] == rank[b] && a < b); });

  const KdTree tree(points);
  std::vector<Hole> holes;
  std::vector<Index> index;
  std::vector<double> squared;
  // K = 1 is the first of the 5-hole sequence, so the 1-hole case's hole is one of the 5.
  const int sequenceLength = std::max(holeCount, 5);
  for (const Index i : order) {
    if (static_cast<int>(holes.size()) == sequenceLength) break;
    const Vec3& c = points[i];
    if (analytic && isHeightField(shape) &&
        (std::abs(c.x()) > shapeOptions.halfWidth - reach || std::abs(c.y()) > shapeOptions.halfWidth - reach))
      continue;
    if (!analytic && c.y() < baseY) continue;
    if (std::any_of(holes.begin(), holes.end(), [&](const Hole& h) {
          return (h.centre - c).norm() < 3 * radius + kSeparationMargin * s;
        }))
      continue;
    tree.radius(c, reach, index, squared);
    PlaneFit fit;
    fit.init(c);
    for (const Index j : index) fit.add(points[j], 1.0);
    if (fit.finalize() == FitStatus::undefined) continue;
    const bool oneSheet = std::all_of(index.begin(), index.end(), [&](Index j) {
      return std::abs((points[j] - fit.centroid()).dot(fit.normal())) <= reach / 2;
    });
    if (oneSheet) holes.push_back({c, radius});
  }
  if (static_cast<int>(holes.size()) < sequenceLength)
    throw std::runtime_error("found only " + std::to_string(holes.size()) + " hole centres of " +
                             std::to_string(sequenceLength) + " at radius " + std::to_string(radiusSpacings) +
                             " spacings");
  holes.resize(static_cast<std::size_t>(holeCount));

  std::vector<Vec3> kept, keptNormals, removed;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool inside = std::any_of(holes.begin(), holes.end(), [&](const Hole& h) {
      return (points[i] - h.centre).squaredNorm() <= h.radius * h.radius;
    });
    if (inside) {
      removed.push_back(points[i]);
    } else {
      kept.push_back(points[i]);
      if (withNormals)
        keptNormals.emplace_back(normalColumn->values[3 * i], normalColumn->values[3 * i + 1],
                                 normalColumn->values[3 * i + 2]);
    }
  }
  fs::create_directories(dir);
  writeBin(dir / "holed.bin", kept);
  writeBin(dir / "removed.bin", removed);
  PointsView view{kept, {}};
  if (withNormals) {
    writeBin(dir / "holed.normals.bin", keptNormals);
    view.columns.push_back({"normal", 3, ColumnType::f64, keptNormals.data()->data(), keptNormals.size()});
  }
  writePoints(view, dir / "holed.ply");

  nlohmann::json line = {{"spacing", s},
                         {"nn_cv", nn.cv},
                         {"density", 1 / (4 * s * s)},
                         {"points", points.size()},
                         {"removed", removed.size()},
                         {"shape", analytic ? nlohmann::json(shapeName) : nlohmann::json()},
                         {"normals", withNormals},
                         {"radius_spacings", radiusSpacings},
                         {"holes", nlohmann::json::array()}};
  for (const Hole& h : holes) line["holes"].push_back({{"centre", vec(h.centre)}, {"radius", h.radius}});
  std::ofstream(dir / "case.json") << line.dump() << "\n";
  std::cout << line.dump() << std::endl;
  return 0;
}

std::vector<Vec3> readAnyPoints(const fs::path& file) {
  if (file.extension() == ".bin") return readBin(file);
  return readPoints(file).positions;
}

// The filled points of OUTPUT by `rule` (see the top of this file).
std::vector<Vec3> filledPoints(const fs::path& output, const std::string& rule, const nlohmann::json& info,
                               const std::vector<Hole>& holes, Positions holed) {
  const double s = info.at("spacing").get<double>();
  std::vector<Vec3> filled;
  if (rule == "flag") {
    const PointTable table = readPoints(output);
    const ColumnData* flag = table.find("filled");
    if (flag == nullptr || flag->width != 1) throw std::invalid_argument("'" + output.string() + "' has no `filled` column");
    for (std::size_t i = 0; i < table.positions.size(); ++i)
      if (flag->values.at(i) == 1) filled.push_back(table.positions[i]);
  } else if (rule == "far") {
    const std::vector<Vec3> out = readAnyPoints(output);
    const std::vector<double> d = nearestDistances(holed, out, false);
    for (std::size_t i = 0; i < out.size(); ++i)
      if (d[i] > kFarFromInput * s) filled.push_back(out[i]);
  } else if (rule == "mesh") {
    const TriangleMesh mesh = triangulate(readPoints(output));
    const double grown = kMeshBallGrowth * s;
    std::vector<std::array<Index, 3>> near;
    double area = 0;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[t[0]];
      const Vec3& b = mesh.vertices[t[1]];
      const Vec3& c = mesh.vertices[t[2]];
      const Vec3 centroid = (a + b + c) / 3;
      const double extent = std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
      if (std::any_of(holes.begin(), holes.end(), [&](const Hole& h) {
            return (centroid - h.centre).norm() <= h.radius + grown + extent;
          })) {
        near.push_back(t);
        area += 0.5 * (b - a).cross(c - a).norm();
      }
    }
    const auto count = static_cast<std::size_t>(std::llround(area * info.at("density").get<double>()));
    if (near.empty() || count == 0) return filled;
    const SampledMesh samples = sampleMesh(mesh.vertices, near, {.count = count, .seed = 1});
    for (const Vec3& p : samples.positions)
      if (std::any_of(holes.begin(), holes.end(), [&](const Hole& h) { return (p - h.centre).norm() <= h.radius + grown; }))
        filled.push_back(p);
  } else {
    throw std::invalid_argument("--rule must be flag, far or mesh, not '" + rule + "'");
  }
  return filled;
}

// Distance of each filled point to the plane of its nearest truth point
// (holed + removed: inside a hole, a removed point), fitted by PCA to that
// point's kPlaneNeighbors nearest truth points.
std::vector<double> distancesToLocalPlanes(Positions filled, Positions removed, Positions holed) {
  std::vector<Vec3> truth(holed.begin(), holed.end());
  truth.insert(truth.end(), removed.begin(), removed.end());
  const KdTree tree(truth);
  std::vector<Index> index;
  std::vector<double> squared;
  std::vector<double> result(filled.size());
  for (std::size_t i = 0; i < filled.size(); ++i) {
    tree.knn(filled[i], 1, index, squared);
    const Vec3 r = truth[index.at(0)];
    tree.knn(r, kPlaneNeighbors, index, squared);
    PlaneFit fit;
    fit.init(r);
    for (const Index j : index) fit.add(truth[j], 1.0);
    result[i] = fit.finalize() == FitStatus::undefined ? std::nan("")
                                                       : std::abs((filled[i] - fit.centroid()).dot(fit.normal()));
  }
  return result;
}

int score(const bench::HarnessArgs& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("score expects OUTPUT DIR");
  const fs::path output = args.positional[0], dir = args.positional[1];
  std::ifstream infoFile(dir / "case.json");
  if (!infoFile) throw std::invalid_argument("no '" + (dir / "case.json").string() + "': run `hole_bench cut` first");
  const nlohmann::json info = nlohmann::json::parse(infoFile);
  const double s = info.at("spacing").get<double>();
  std::vector<Hole> holes;
  for (const auto& h : info.at("holes"))
    holes.push_back({Vec3(h["centre"][0], h["centre"][1], h["centre"][2]), h["radius"].get<double>()});
  const std::vector<Vec3> holed = readBin(dir / "holed.bin"), removed = readBin(dir / "removed.bin");

  const std::vector<Vec3> filled = filledPoints(output, args.option("rule", ""), info, holes, holed);
  nlohmann::json line = {{"filled", filled.size()}};
  if (filled.empty()) {
    line.update({{"rms", nullptr}, {"max", nullptr}, {"rms_inside", nullptr}, {"filled_inside", 0}, {"coverage", 0.0}, {"pollution", 0},
                 {"nn_mean", nullptr}, {"nn_cv", nullptr}, {"cv_ratio", nullptr}});
    std::cout << line.dump() << std::endl;
    return 0;
  }
  const std::vector<double> distances =
      info.at("shape").is_null() ? distancesToLocalPlanes(filled, removed, holed)
                                 : distancesToShape({.shape = parseShape(info["shape"].get<std::string>())}, filled);
  auto outside = [&](const Vec3& p) {
    return std::all_of(holes.begin(), holes.end(),
                       [&](const Hole& h) { return (p - h.centre).norm() - h.radius > kPollutionMargin * s; });
  };
  double sum = 0, sumInside = 0, max = 0;
  std::size_t finite = 0, finiteInside = 0;
  for (std::size_t i = 0; i < filled.size(); ++i) {
    const double d = distances[i];
    if (!std::isfinite(d)) continue;
    sum += d * d, max = std::max(max, d), ++finite;
    if (!outside(filled[i])) sumInside += d * d, ++finiteInside;
  }
  auto rootMean = [](double squares, std::size_t count) {
    return finiteOrNull(count ? std::sqrt(squares / static_cast<double>(count)) : std::nan(""));
  };
  const std::vector<double> toFilled = nearestDistances(filled, removed, false);
  const auto covered = static_cast<std::size_t>(
      std::count_if(toFilled.begin(), toFilled.end(), [&](double d) { return d <= kCoverageRadius * s; }));
  const auto polluting = std::count_if(filled.begin(), filled.end(), outside);
  std::vector<Vec3> result(holed);
  result.insert(result.end(), filled.begin(), filled.end());
  const MeanCv nn = meanCv(nearestDistances(result, filled, true));

  line.update({{"rms", rootMean(sum, finite)},
               {"max", finiteOrNull(finite ? max : std::nan(""))},
               {"rms_inside", rootMean(sumInside, finiteInside)},
               {"filled_inside", finiteInside},
               {"coverage", removed.empty() ? 1.0 : static_cast<double>(covered) / static_cast<double>(removed.size())},
               {"pollution", polluting},
               {"nn_mean", finiteOrNull(nn.mean / s)},
               {"nn_cv", finiteOrNull(nn.cv)},
               {"cv_ratio", finiteOrNull(nn.cv / info.at("nn_cv").get<double>())}});
  std::cout << line.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const bench::HarnessArgs args = bench::parseHarnessArgs(argc, argv);
    if (args.op == "cut") return cut(args);
    if (args.op == "score") return score(args);
    std::cerr << kUsage;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n" << kUsage;
    return 2;
  }
}
