// pcflow's side of bench/curvature/speed (see README.md there): the same
// files and the same one-line JSON reports as the peer harnesses in peers/,
// so that run.sh times every library on the same neighborhoods.
//
//   pcflow_curvature_speed make-data DIR [--n N] [--k K] [--noise FRACTION]
//   pcflow_curvature_speed time POINTS.bin --normals NORMALS.bin --neighbors KNN.bin
//                          [--threads T] [--repeats R] [--methods Jet,Mean,...] [--search excluded,included]
//
// make-data writes, per shape (torus, ellipsoid): SET.bin (points), SET.normals.bin
// (the exact normals of the clean sample), SET.knn.bin (the K nearest of every
// point, the point itself first) and SET.json (the exact mean curvatures, the
// noise and the mean neighborhood radius).
//
// time: one JSON line per method of curvatureMethodNames() (Jet at degree 2
// and 4), per search mode, each the median of R repeats:
//   excluded  estimateCurvature on the lists read from KNN.bin;
//   included  knnAll (tree build included) + estimateCurvature.
// Every method gets the true normals (those that need them use them; the
// others only turn their estimate to agree with them, as the peers' CGAL
// harness does with comply_wrt_given_normal), its defaultKernel and radius 0
// (each neighborhood's farthest neighbor).
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../common/harness_args.hpp"
#include "../../common/point_files.hpp"
#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/curvature/curvature_estimation.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;
using pcflow::bench::readBin;
using pcflow::bench::writeBin;
namespace fs = std::filesystem;

namespace {

// ---- Files shared with the peers -----------------------------------------
// Points and normals: the .bin of ../../common/point_files.hpp.
// Neighbors: uint64 n, uint32 k, then n*k uint32, list i at [i*k, (i+1)*k),
// nearest first, point i itself first. All little-endian.

void writeNeighbors(const fs::path& file, const NeighborLists& lists, std::uint32_t k) {
  std::ofstream out(file, std::ios::binary);
  const std::uint64_t n = lists.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(&k), sizeof k);
  out.write(reinterpret_cast<const char*>(lists.indices.data()),
            static_cast<std::streamsize>(lists.indices.size() * sizeof(Index)));
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
}

// The lists as NeighborLists, squared distances recomputed from `points`.
NeighborLists readNeighbors(const fs::path& file, Positions points) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t n = 0;
  std::uint32_t k = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n) || !in.read(reinterpret_cast<char*>(&k), sizeof k))
    throw std::runtime_error("cannot read '" + file.string() + "'");
  if (n != points.size() || k == 0)
    throw std::runtime_error("'" + file.string() + "' holds " + std::to_string(n) + " lists of " + std::to_string(k) +
                             " for " + std::to_string(points.size()) + " points");
  NeighborLists lists;
  lists.indices.resize(n * k);
  if (!in.read(reinterpret_cast<char*>(lists.indices.data()), static_cast<std::streamsize>(n * k * sizeof(Index))))
    throw std::runtime_error("'" + file.string() + "' is shorter than " + std::to_string(n) + " lists");
  lists.offsets.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) lists.offsets[i] = i * k;
  for (std::size_t i = 0; i < n * k; ++i)
    if (lists.indices[i] >= n) throw std::runtime_error("'" + file.string() + "': index out of range");
  return lists;
}

// ---- Data ----------------------------------------------------------------

// Mean H, mean |H| and mean (|kmin| + |kmax|)/2 over the points where they
// are finite: the check every harness prints, and make-data's ground truth.
struct CurvatureCheck {
  std::size_t defined = 0;
  double meanH = 0, meanAbsH = 0, meanAbsK = 0;
};

CurvatureCheck curvatureCheck(std::span<const double> kmin, std::span<const double> kmax,
                              std::span<const double> meanCurvature) {
  CurvatureCheck c;
  std::size_t withK = 0;
  for (std::size_t i = 0; i < meanCurvature.size(); ++i) {
    if (std::isfinite(meanCurvature[i])) {
      ++c.defined;
      c.meanH += meanCurvature[i];
      c.meanAbsH += std::abs(meanCurvature[i]);
    }
    if (std::isfinite(kmin[i]) && std::isfinite(kmax[i])) {
      ++withK;
      c.meanAbsK += 0.5 * (std::abs(kmin[i]) + std::abs(kmax[i]));
    }
  }
  const double nan = std::nan("");
  c.meanH = c.defined ? c.meanH / static_cast<double>(c.defined) : nan;
  c.meanAbsH = c.defined ? c.meanAbsH / static_cast<double>(c.defined) : nan;
  c.meanAbsK = withK ? c.meanAbsK / static_cast<double>(withK) : nan;
  return c;
}

// A JSON number, or null for NaN.
std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char s[32];
  std::snprintf(s, sizeof s, "%.9g", x);
  return s;
}

std::string checkFields(const CurvatureCheck& c, std::size_t n) {
  return "\"without_H\":" + std::to_string(n - c.defined) + ",\"mean_H\":" + number(c.meanH) +
         ",\"mean_abs_H\":" + number(c.meanAbsH) + ",\"mean_abs_k\":" + number(c.meanAbsK);
}

int makeData(const fs::path& dir, std::size_t n, std::size_t k, double noiseFraction) {
  fs::create_directories(dir);
  const std::string size = n % 1'000'000 == 0 ? std::to_string(n / 1'000'000) + "M" : std::to_string(n);
  for (Shape shape : {Shape::torus, Shape::ellipsoid}) {
    const SampledShape sample = sampleShape({.shape = shape, .count = n, .seed = 1});
    const double sigma = noiseFraction * boundingBoxDiagonal(sample.positions);
    const std::vector<Vec3> points = addNoise(sample.positions, {}, {.positionSigma = sigma, .seed = 2}).positions;
    NeighborLists lists = knnAll(points, {.k = k});
    // Point i first in its own list: an exact duplicate with a smaller index
    // would otherwise tie with it at distance 0 and come first (or, with more
    // than k duplicates, take its place).
    double meanRadius = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto first = lists.indices.begin() + static_cast<std::ptrdiff_t>(lists.offsets[i]);
      const auto self = std::find(first, first + static_cast<std::ptrdiff_t>(k), static_cast<Index>(i));
      if (self == first + static_cast<std::ptrdiff_t>(k))
        *first = static_cast<Index>(i);
      else
        std::iter_swap(first, self);
      meanRadius += (points[lists.indices[lists.offsets[i + 1] - 1]] - points[i]).norm();
    }
    meanRadius /= static_cast<double>(n);

    const std::string stem = std::string(shapeName(shape)) + "-" + size;
    writeBin(dir / (stem + ".bin"), points);
    writeBin(dir / (stem + ".normals.bin"), sample.normal);
    writeNeighbors(dir / (stem + ".knn.bin"), lists, static_cast<std::uint32_t>(k));
    std::ofstream meta(dir / (stem + ".json"));
    meta << "{\"set\":\"" << stem << "\",\"n\":" << n << ",\"k\":" << k << ",\"noise_sigma\":" << number(sigma)
         << ",\"mean_radius\":" << number(meanRadius) << ","
         << checkFields(curvatureCheck(sample.kmin, sample.kmax, sample.meanCurvature), n) << "}\n";
    if (!meta) throw std::runtime_error("cannot write the metadata of " + stem);
    std::cerr << "wrote " << (dir / stem).string() << ".{bin,normals.bin,knn.bin,json}\n";
  }
  return 0;
}

// ---- Timing --------------------------------------------------------------

struct TimeArgs {
  fs::path points, normals, neighbors;
  int threads = 1;
  std::size_t repeats = 3;
  std::vector<std::string> methods;  // empty: all of curvatureMethodNames()
  std::vector<std::string> search = {"excluded", "included"};
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> items;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int timeMethods(const TimeArgs& args) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(args.threads));
  const std::vector<Vec3> points = readBin(args.points);
  const std::vector<Vec3> normals = readBin(args.normals);
  if (normals.size() != points.size()) throw std::runtime_error("the points and normals files differ in count");
  const NeighborLists lists = readNeighbors(args.neighbors, points);
  const std::size_t n = points.size(), k = lists.of(0).size();

  std::vector<std::string> methods = args.methods;
  if (methods.empty())
    for (std::string_view name : curvatureMethodNames()) methods.emplace_back(name);
  for (const std::string& name : methods) {
    const CurvatureMethod method = parseCurvatureMethod(name);
    const std::vector<int> degrees = method == CurvatureMethod::jet ? std::vector<int>{2, 4} : std::vector<int>{2};
    for (int degree : degrees) {
      const CurvatureOptions options{.method = method, .kernel = defaultKernel(method), .radius = 0, .degree = degree};
      for (const std::string& search : args.search) {
        if (search != "excluded" && search != "included")
          throw std::invalid_argument("--search takes excluded and/or included, not '" + search + "'");
        std::string head = "{\"tool\":\"pcflow\",\"method\":\"" + name + "\",";
        if (method == CurvatureMethod::jet) head += "\"degree\":" + std::to_string(degree) + ",";
        head += "\"search\":\"" + search + "\",\"n\":" + std::to_string(n) + ",\"k\":" + std::to_string(k) +
                ",\"threads\":" + std::to_string(args.threads) + ",\"threads_used\":" + std::to_string(args.threads);
        // A method added later that cannot run on these inputs is reported, not fatal.
        try {
          std::vector<double> seconds;
          CurvatureEstimates estimates;
          for (std::size_t r = 0; r < args.repeats; ++r) {
            estimates = {};          // the previous result is freed before the clock starts,
            NeighborLists searched;  // the searched lists after it stops (as the peers' trees)
            const auto start = std::chrono::steady_clock::now();
            if (search == "excluded") {
              estimates = estimateCurvature(points, normals, lists, options);
            } else {
              searched = knnAll(points, {.k = k});
              estimates = estimateCurvature(points, normals, searched, options);
            }
            seconds.push_back(secondsSince(start));
          }
          const double s = median(seconds);
          std::string line = head + ",\"seconds\":[";
          for (std::size_t r = 0; r < seconds.size(); ++r) line += (r ? "," : "") + number(seconds[r]);
          line += "],\"s_per_1M\":" + number(s * 1e6 / static_cast<double>(n)) +
                  ",\"us_per_point_neighbor\":" + number(s * 1e6 / static_cast<double>(n * k)) + "," +
                  checkFields(curvatureCheck(estimates.kmin, estimates.kmax, estimates.meanCurvature), n) + "}";
          std::cout << line << std::endl;
        } catch (const std::exception& e) {
          std::string error = e.what();
          std::replace(error.begin(), error.end(), '"', '\'');
          std::cout << head << ",\"failed\":true,\"error\":\"" << error << "\"}" << std::endl;
        }
      }
    }
  }
  return 0;
}

int usage() {
  std::cerr << "usage: pcflow_curvature_speed make-data DIR [--n N] [--k K] [--noise FRACTION]\n"
               "       pcflow_curvature_speed time POINTS.bin --normals NORMALS.bin --neighbors KNN.bin\n"
               "                              [--threads T] [--repeats R] [--methods Jet,Mean,...]\n"
               "                              [--search excluded,included]\n";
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
    if (positional.size() != 1) return usage();
    if (op == "make-data")
      return makeData(positional[0], std::stoul(option("n", "1000000")), std::stoul(option("k", "30")),
                      std::stod(option("noise", "0.0001")));
    if (op != "time") return usage();
    TimeArgs args;
    args.points = positional[0];
    args.normals = option("normals", "");
    args.neighbors = option("neighbors", "");
    if (args.normals.empty() || args.neighbors.empty()) return usage();
    args.threads = std::stoi(option("threads", "1"));
    args.repeats = std::stoul(option("repeats", "3"));
    args.methods = splitList(option("methods", ""));
    args.search = splitList(option("search", "excluded,included"));
    if (args.threads < 1 || args.repeats < 1) throw std::invalid_argument("--threads and --repeats must be >= 1");
    return timeMethods(args);
  } catch (const std::exception& e) {
    std::cerr << "pcflow_curvature_speed: " << e.what() << "\n";
    return 1;
  }
}
