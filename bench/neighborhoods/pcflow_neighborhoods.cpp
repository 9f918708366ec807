// pcflow's side of bench/neighborhoods (see README.md there): the same
// command line and the same one-line JSON report as the peer harnesses in
// peers/, so that run.sh can time every library on the same files.
//
//   pcflow_neighborhoods make-data DIR [--bunny FILE] [--n N] [--quality-n N]
//   pcflow_neighborhoods knn|normals POINTS.bin [--threads T] [--k K] [--repeats R] [--out NORMALS.bin]
//   pcflow_neighborhoods orient POINTS.bin [--method mst|mst_shared_knn|scale_space|viewpoint] [...as above]
//   pcflow_neighborhoods quality NORMALS.bin TRUTH.bin POINTS.bin
//
// Timed, per repeat and from scratch each time:
//   knn      knnAll (tree build included), k nearest with the point itself;
//   normals  knnAll + pcaFrames: what KNN -> PCAFrame computes;
//   orient   on PCA normals computed first (not timed): mst = knnAll +
//            orientByMst, scale_space = estimateSpacing + orientByScaleSpace
//            (the OrientNormals node's auto radius), viewpoint =
//            orientTowardViewpoint from the bounding box centre;
//            mst_shared_knn = orientByMst alone, on the KNN the PCA used
//            (what pipelines/normals.yaml does: one KNN node feeds both).
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/harness_args.hpp"
#include "../common/point_files.hpp"
#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/geometry/io/scene_file.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "pcflow/geometry/random.hpp"
#include "pcflow/geometry/normals/scale_space_orientation.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;
namespace fs = std::filesystem;

namespace {

// ---- Data ----------------------------------------------------------------

// Noise levels of the quality table, as fractions of the bounding box diagonal.
constexpr double kQualityNoise[] = {0, 0.001, 0.0025, 0.005};

std::string noiseTag(double fraction) {
  std::ostringstream s;
  s << fraction * 100;
  return s.str();
}

struct NoisyShape {
  std::vector<Vec3> positions;
  std::vector<Vec3> normal;  // exact, of the clean sample
};

NoisyShape noisyShape(Shape shape, std::size_t n, double noiseFraction) {
  SampledShape sample = sampleShape({.shape = shape, .count = n, .seed = 1});
  const double sigma = noiseFraction * boundingBoxDiagonal(sample.positions);
  NoiseResult noisy = addNoise(sample.positions, {}, {.positionSigma = sigma, .seed = 2});
  return {std::move(noisy.positions), std::move(sample.normal)};
}

// bunny100k replicated to n points: copy c of point i is jittered by a
// Gaussian of 0.1 spacing per coordinate (copy 0 is the original), so the
// surface is sampled c times more densely and no two points coincide.
std::vector<Vec3> replicatedBunny(const fs::path& file, std::size_t n) {
  const std::vector<Vec3> base = readPoints(file).positions;
  const double sigma = 0.1 * estimateSpacing(base);
  std::vector<Vec3> points;
  points.reserve(n);
  for (std::size_t i = 0; points.size() < n; ++i) {
    const std::size_t copy = i / base.size();
    Vec3 p = base[i % base.size()];
    if (copy > 0) {
      Random rng(deriveSeed(7, copy), i % base.size());
      p += sigma * Vec3(rng.normal(), rng.normal(), rng.normal());
    }
    points.push_back(p);
  }
  return points;
}

int makeData(const fs::path& dir, std::size_t n, std::size_t qualityN, const fs::path& bunny) {
  fs::create_directories(dir);
  auto say = [](const fs::path& f) { std::cerr << "wrote " << f.string() << "\n"; };
  const std::string million = n % 1'000'000 == 0 ? std::to_string(n / 1'000'000) + "M" : std::to_string(n);
  for (Shape shape : {Shape::sphere, Shape::torus}) {
    const fs::path f = dir / (std::string(shapeName(shape)) + "-" + million + ".bin");
    writeBin(f, noisyShape(shape, n, 0.005).positions);
    say(f);
  }
  if (!bunny.empty()) {
    const fs::path f = dir / ("bunny-" + million + ".bin");
    writeBin(f, replicatedBunny(bunny, n));
    say(f);
    // The sibling .normals file (ground truth) is attached as `normal`.
    const PointTable table = readSceneFile(bunny).at(0).table;
    const ColumnData* normal = table.find("normal");
    if (normal == nullptr) throw std::runtime_error("no .normals file next to '" + bunny.string() + "'");
    std::vector<Vec3> truth(table.positions.size());
    for (std::size_t i = 0; i < truth.size(); ++i)
      truth[i] = Vec3(normal->values[3 * i], normal->values[3 * i + 1], normal->values[3 * i + 2]);
    writeBin(dir / "bunny100k.bin", table.positions);
    writeBin(dir / "bunny100k.truth.bin", truth);
    say(dir / "bunny100k.bin");
  }
  const std::string k = std::to_string(qualityN / 1000) + "k";
  for (Shape shape : {Shape::sphere, Shape::torus, Shape::ellipsoid})
    for (double noise : kQualityNoise) {
      const NoisyShape s = noisyShape(shape, qualityN, noise);
      const std::string stem = std::string(shapeName(shape)) + "-" + k + "-noise" + noiseTag(noise);
      writeBin(dir / (stem + ".bin"), s.positions);
      writeBin(dir / (stem + ".truth.bin"), s.normal);
      say(dir / (stem + ".bin"));
    }
  return 0;
}

// ---- Timed operations ----------------------------------------------------

std::vector<Vec3> pcaNormals(Positions points, std::size_t k) {
  return pcaFrames(points, knnAll(points, {.k = k}), {.tangentFrames = false}).normal;  // PCAFrame without `frames` wired
}

double peakRssMib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

struct Args {
  std::string op, input, out, method = "mst";
  int threads = 1;
  std::size_t k = 16, repeats = 3;
};

int runOperation(const Args& args) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(args.threads));
  const std::vector<Vec3> points = readBin(args.input);
  std::vector<Vec3> unoriented;
  NeighborLists sharedKnn;
  if (args.op == "orient") {
    sharedKnn = knnAll(points, {.k = args.k});
    unoriented = pcaFrames(points, sharedKnn).normal;
    if (args.method != "mst_shared_knn") sharedKnn = {};
  }

  std::vector<double> seconds;
  double check = 0;
  std::size_t notOriented = 0;
  std::vector<Vec3> result;
  for (std::size_t r = 0; r < args.repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    if (args.op == "knn") {
      const NeighborLists lists = knnAll(points, {.k = args.k});
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      check = 0;
      for (std::size_t i = 0; i < lists.size(); ++i) check += (points[lists.indices[lists.offsets[i + 1] - 1]] - points[i]).norm();
      continue;
    }
    if (args.op == "normals") {
      result = pcaNormals(points, args.k);
    } else if (args.method == "mst" || args.method == "mst_shared_knn") {
      Orientation o = args.method == "mst" ? orientByMst(points, unoriented, knnAll(points, {.k = args.k}))
                                           : orientByMst(points, unoriented, sharedKnn);
      result = std::move(o.normals);
      notOriented = o.unoriented;
    } else if (args.method == "scale_space") {
      const double radius = radiusForNeighbors(estimateSpacing(points), 60);
      Orientation o = orientByScaleSpace(points, unoriented, {.radius = radius});
      result = std::move(o.normals);
      notOriented = o.unoriented;
    } else if (args.method == "viewpoint") {
      const BoundingBox box = boundingBox(points);
      Orientation o = orientTowardViewpoint(points, unoriented, 0.5 * (box.min + box.max));
      result = std::move(o.normals);
    } else {
      throw std::invalid_argument("unknown method '" + args.method + "' (mst, mst_shared_knn, scale_space, viewpoint)");
    }
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  if (args.op == "normals") {
    check = 0;
    for (const Vec3& n : result) check += std::abs(n.z());
    check /= static_cast<double>(std::max<std::size_t>(result.size(), 1));
  } else if (args.op == "orient") {
    check = static_cast<double>(std::count_if(result.begin(), result.end(), [](const Vec3& n) { return n.z() > 0; }));
  }
  if (!args.out.empty()) writeBin(args.out, result);

  const std::string tool = args.op == "orient" ? "pcflow-" + args.method : "pcflow";
  std::printf("{\"tool\":\"%s\",\"op\":\"%s\",\"n\":%zu,\"k\":%zu,\"threads\":%d,\"seconds\":[", tool.c_str(),
              args.op.c_str(), points.size(), args.k, args.threads);
  for (std::size_t r = 0; r < seconds.size(); ++r) std::printf("%s%.6f", r ? "," : "", seconds[r]);
  std::printf("],\"peak_rss_mib\":%.1f,\"unoriented\":%zu,\"check\":%.9g}\n", peakRssMib(), notOriented, check);
  return 0;
}

// Prints two fractions: of normals whose sign agrees with the truth, up to
// one global flip (normals at exactly 90 degrees, or zero, count as wrong),
// and of points whose normal agrees in sign with its nearest neighbor's
// (consistency, which needs no truth: bunny100k's true normals are
// themselves flipped on whole patches).
int quality(const fs::path& normalsFile, const fs::path& truthFile, const fs::path& pointsFile) {
  const std::vector<Vec3> normals = readBin(normalsFile);
  const std::vector<Vec3> truth = readBin(truthFile);
  const std::vector<Vec3> points = readBin(pointsFile);
  if (normals.size() != truth.size() || normals.size() != points.size())
    throw std::runtime_error("the three files have different counts");
  std::size_t agree = 0, disagree = 0, consistent = 0;
  const NeighborLists nearest = knnAll(points, {.k = 1, .includeSelf = false});
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double d = normals[i].dot(truth[i]);
    agree += d > 0;
    disagree += d < 0;
    consistent += normals[i].dot(normals[nearest.of(i)[0]]) > 0;
  }
  const double n = static_cast<double>(std::max<std::size_t>(normals.size(), 1));
  std::printf("%.6f %.6f\n", static_cast<double>(std::max(agree, disagree)) / n, static_cast<double>(consistent) / n);
  return 0;
}

int usage() {
  std::cerr << "usage: pcflow_neighborhoods make-data DIR [--bunny FILE] [--n N] [--quality-n N]\n"
               "       pcflow_neighborhoods knn|normals|orient POINTS.bin [--threads T] [--k K] [--repeats R]\n"
               "                            [--method mst|mst_shared_knn|scale_space|viewpoint] [--out NORMALS.bin]\n"
               "       pcflow_neighborhoods quality NORMALS.bin TRUTH.bin POINTS.bin\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 3) return usage();
    const pcflow::bench::HarnessArgs cli = pcflow::bench::parseHarnessArgs(argc, argv);
    const std::string& op = cli.op;
    const std::vector<std::string>& positional = cli.positional;
    const auto option = [&](const std::string& name, const std::string& fallback) { return cli.option(name, fallback); };
    if (op == "make-data")
      return makeData(positional.at(0), std::stoul(option("n", "1000000")), std::stoul(option("quality-n", "200000")),
                      option("bunny", ""));
    if (op == "quality") return quality(positional.at(0), positional.at(1), positional.at(2));
    if (op != "knn" && op != "normals" && op != "orient") return usage();
    Args args{.op = op, .input = positional.at(0), .out = option("out", ""), .method = option("method", "mst")};
    args.threads = std::stoi(option("threads", "1"));
    args.k = std::stoul(option("k", "16"));
    args.repeats = std::stoul(option("repeats", "3"));
    return runOperation(args);
  } catch (const std::exception& e) {
    std::cerr << "pcflow_neighborhoods: " << e.what() << "\n";
    return 1;
  }
}
