// The data and scoring side of the hole-filling benchmark (README.md here,
// issue 13): cut ball-shaped holes out of a cloud with a known surface, and
// score any method's filled points against that surface with one set of rules.
//
//   hole_bench cut TRUTH DIR --radius R --holes K [--shape NAME] [--seed S]
//   hole_bench score OUTPUT DIR --rule flag|upsampled|samples
//
// Every length is in pcflow's spacing s of TRUTH (estimateSpacing,
// geometry/neighborhoods/spacing.hpp: the side of the square each point
// covers, sqrt(area / n); about twice the mean nearest-neighbour distance on
// a uniform random sampling), the unit of pcflow's `N spacing` lengths.
//
// cut: TRUTH is a point file (a Sample shape's PLY with its `normal`, or the
// bunny's .xyz). K centres are chosen on the surface: TRUTH's points in a
// fixed pseudo-random order (mix64(seed ^ i)), each accepted when its ball of
// radius (R + 3) s is disc-like (every truth point in it within half that
// radius of their PCA plane: one sheet, not two), lies inside a height
// field's square, or, with no --shape, above the lowest 10% of the cloud in y
// (the bunny's base, where the scanned model has holes of its own), and its
// centre is at least 3 R s + 6 s from every centre accepted before. K = 1
// takes the first centre of the K = 5 sequence. Removes every point within
// R s of a centre. Writes into DIR: holed.ply (x y z, with nx ny nz when
// TRUTH has normals: pcflow's input), holed.bin and holed.normals.bin (the
// peers', point_files.hpp), removed.bin, and case.json; prints case.json:
// spacing (s), nn_mean (the mean nearest-neighbour distance of TRUTH, in s),
// nn_cv (their coefficient of variation), density (points per unit area,
// 1 / s^2), points, removed, shape, normals, holes [{centre, radius}].
//
// score: a method's filled points and its polluting points by one rule, with
// "the balls" the hole balls grown by 0.5 s:
//   flag       filled: OUTPUT's rows whose `filled` column is 1 (pcflow's
//              MLSHoleFill) inside the balls; polluting: those outside.
//              The cloud after filling: OUTPUT.
//   upsampled  filled: OUTPUT's points inside the balls (PCL's MLS, which
//              rewrites the whole cloud; OUTPUT may be a .bin); polluting:
//              its new points (farther than 0.5 s from every point of
//              holed.bin) outside the balls. The cloud after filling: OUTPUT.
//   samples    filled: OUTPUT's points inside the balls (samples of a
//              reconstruction: Open3D's Poisson mesh, Poisson-disk sampled
//              near the holes by peers/open3d_poisson_fill.py); polluting:
//              none by construction (null). The cloud after filling: holed +
//              filled.
// then prints: filled; rms and max distance of the filled points to the true
// surface (exact, distancesToShape, with --shape in case.json; else to the
// plane of the nearest point of holed + removed, inside a hole a removed
// one, fitted by PCA to its 10 nearest points of holed + removed); coverage
// (the fraction of removed points with a filled point within 1.5 s);
// pollution and pollution_rms (the polluting points, and their RMS distance);
// with --own-holes FILE (pcflow's fill of the uncut truth, whose `hole_id`
// marks the rims of the truth's own holes: the bunny's bottom and scanner
// shadows), new points within a ball about one of those rims (its centroid,
// to its farthest point and kOwnHoleReach s more) are not pollution but
// own_holes: every method may fill those holes too;
// nn_mean (mean distance of a filled point to its nearest other point of the
// cloud after filling, in s), nn_cv (their coefficient of variation),
// nn_ratio and cv_ratio (over case.json's nn_mean and nn_cv).
// Errors: a message on stderr and exit status 2.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../common/harness_args.hpp"
#include "../common/point_files.hpp"
#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/write_points.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/sampling/shape_distance.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;
namespace fs = std::filesystem;

namespace {

const char* const kUsage =
    "usage: hole_bench cut TRUTH DIR --radius R --holes K [--shape NAME] [--seed S]\n"
    "       hole_bench score OUTPUT DIR --rule flag|upsampled|samples\n";

constexpr double kCandidateMargin = 3;     // spacings beyond the hole that must be one sheet (and inside the patch)
constexpr double kSeparationMargin = 6;    // spacings between hole balls beyond 3 R
constexpr double kBaseFraction = 0.1;      // no --shape: no centre in the lowest 10% in y
constexpr double kCoverageRadius = 1.5;    // spacings
constexpr double kBallGrowth = 0.5;        // spacings: filled points inside the balls grown by this, polluting outside
constexpr double kFarFromInput = 0.5;      // spacings: an upsampler's new point
constexpr double kOwnHoleReach = 2.0;      // spacings: beyond the rim of one of the truth's own holes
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
  const double s = estimateSpacing(points), radius = radiusSpacings * s, reach = radius + kCandidateMargin * s;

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
                         {"nn_mean", nn.mean / s},
                         {"nn_cv", nn.cv},
                         {"density", 1 / (s * s)},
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

// A method's points, sorted by `rule` (see the top of this file).
struct Fill {
  std::vector<Vec3> filled;          // inside the hole balls grown by kBallGrowth
  std::vector<Vec3> polluting;       // outside them
  bool pollutionDefined = true;      // false for `samples`: kept inside the balls by construction
  std::vector<Vec3> cloud;           // the cloud after filling (filled among its points)
};

Fill sortPoints(const fs::path& output, const std::string& rule, double s, const std::vector<Hole>& holes,
                Positions holed) {
  auto inBalls = [&](const Vec3& p) {
    return std::any_of(holes.begin(), holes.end(),
                       [&](const Hole& h) { return (p - h.centre).norm() <= h.radius + kBallGrowth * s; });
  };
  Fill fill;
  if (rule == "flag") {
    const PointTable table = readPoints(output);
    const ColumnData* flag = table.find("filled");
    if (flag == nullptr || flag->width != 1) throw std::invalid_argument("'" + output.string() + "' has no `filled` column");
    fill.cloud = table.positions;
    for (std::size_t i = 0; i < table.positions.size(); ++i)
      if (flag->values.at(i) == 1) (inBalls(table.positions[i]) ? fill.filled : fill.polluting).push_back(table.positions[i]);
  } else if (rule == "upsampled") {
    fill.cloud = readAnyPoints(output);
    const std::vector<double> d = nearestDistances(holed, fill.cloud, false);
    for (std::size_t i = 0; i < fill.cloud.size(); ++i) {
      if (inBalls(fill.cloud[i])) fill.filled.push_back(fill.cloud[i]);
      else if (d[i] > kFarFromInput * s) fill.polluting.push_back(fill.cloud[i]);
    }
  } else if (rule == "samples") {
    for (const Vec3& p : readAnyPoints(output))
      if (inBalls(p)) fill.filled.push_back(p);
    fill.pollutionDefined = false;
    fill.cloud.assign(holed.begin(), holed.end());
    fill.cloud.insert(fill.cloud.end(), fill.filled.begin(), fill.filled.end());
  } else {
    throw std::invalid_argument("--rule must be flag, upsampled or samples, not '" + rule + "'");
  }
  return fill;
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

  Fill fill = sortPoints(output, args.option("rule", ""), s, holes, holed);
  std::size_t ownHoles = 0;
  if (const std::string own = args.option("own-holes", ""); !own.empty()) {
    // each own hole as a ball: its rim's centroid, out to its farthest rim point and kOwnHoleReach s more
    const PointTable table = readPoints(own);
    const ColumnData* id = table.find("hole_id");
    if (id == nullptr) throw std::invalid_argument("'" + own + "' has no `hole_id` column");
    std::map<long, std::vector<Vec3>> rims;
    for (std::size_t i = 0; i < table.positions.size(); ++i)
      if (id->values.at(i) >= 1) rims[long(id->values.at(i))].push_back(table.positions[i]);
    std::vector<Hole> ownBalls;
    for (const auto& [key, rim] : rims) {
      Vec3 centre = Vec3::Zero();
      for (const Vec3& p : rim) centre += p;
      centre /= double(rim.size());
      double reach = 0;
      for (const Vec3& p : rim) reach = std::max(reach, (p - centre).norm());
      ownBalls.push_back({centre, reach + kOwnHoleReach * s});
    }
    std::vector<Vec3> kept;
    for (const Vec3& p : fill.polluting)
      if (std::any_of(ownBalls.begin(), ownBalls.end(), [&](const Hole& h) { return (p - h.centre).norm() <= h.radius; }))
        ++ownHoles;
      else
        kept.push_back(p);
    fill.polluting = std::move(kept);
  }
  const std::vector<Vec3>& filled = fill.filled;
  // RMS and max distance to the true surface
  auto distances = [&](Positions points) {
    return info.at("shape").is_null() ? distancesToLocalPlanes(points, removed, holed)
                                      : distancesToShape({.shape = parseShape(info["shape"].get<std::string>())}, points);
  };
  struct RmsMax {
    nlohmann::json rms, max;
  };
  auto rmsMax = [&](Positions points) {
    double sum = 0, max = 0;
    std::size_t finite = 0;
    for (const double d : distances(points))
      if (std::isfinite(d)) sum += d * d, max = std::max(max, d), ++finite;
    if (finite == 0) return RmsMax{};
    return RmsMax{std::sqrt(sum / static_cast<double>(finite)), max};
  };
  const RmsMax inHoles = rmsMax(filled), polluting = rmsMax(fill.polluting);

  const std::vector<double> toFilled = filled.empty() ? std::vector<double>(removed.size(), std::nan(""))
                                                      : nearestDistances(filled, removed, false);
  const auto covered = static_cast<std::size_t>(
      std::count_if(toFilled.begin(), toFilled.end(), [&](double d) { return d <= kCoverageRadius * s; }));
  const MeanCv nn = filled.empty() ? MeanCv{std::nan(""), std::nan("")}
                                   : meanCv(nearestDistances(fill.cloud, filled, true));

  const nlohmann::json line = {
      {"filled", filled.size()},
      {"rms", inHoles.rms},
      {"max", inHoles.max},
      {"coverage", removed.empty() ? 1.0 : static_cast<double>(covered) / static_cast<double>(removed.size())},
      {"pollution", fill.pollutionDefined ? nlohmann::json(fill.polluting.size()) : nlohmann::json()},
      {"own_holes", ownHoles},
      {"pollution_rms", polluting.rms},
      {"nn_mean", finiteOrNull(nn.mean / s)},
      {"nn_cv", finiteOrNull(nn.cv)},
      {"nn_ratio", finiteOrNull(nn.mean / s / info.at("nn_mean").get<double>())},
      {"cv_ratio", finiteOrNull(nn.cv / info.at("nn_cv").get<double>())}};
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
