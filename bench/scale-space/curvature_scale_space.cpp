// Figure 2 of Digne et al. 2011: the mean curvature of a noisy unit sphere
// estimated after 1, 2, 3, 4 and 10 iterations of the projection filter T_r
// (from each step's motion, Theorem 2: MCMStep's mean_curvature) and of
// iterated MLS2 projection (MLSProject degree 2, then the curvature of a
// degree-2 fit over the same ball), mean and standard deviation over all
// points, with the same radius for both.
//
//   curvature_scale_space [--points N] [--radius R] [--seed S]
//
// Prints one JSON line per method, noise level and iteration count.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pcflow/geometry/curvature/curvature_estimation.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/smoothing/mean_curvature_motion.hpp"
#include "pcflow/geometry/smoothing/mls_projection.hpp"

using namespace pcflow;

namespace {

struct MeanStd {
  double mean = 0, std = 0;
  std::size_t count = 0;
};

MeanStd meanStd(const std::vector<double>& values) {
  MeanStd s;
  for (double v : values)
    if (std::isfinite(v)) {
      s.mean += v;
      ++s.count;
    }
  s.mean /= static_cast<double>(s.count);
  for (double v : values)
    if (std::isfinite(v)) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(s.count));
  return s;
}

void print(const char* method, double noise, int iterations, const MeanStd& s, double radius, std::size_t n) {
  std::printf("{\"method\": \"%s\", \"noise\": %g, \"iterations\": %d, \"mean\": %.4f, \"std\": %.4f, "
              "\"points\": %zu, \"evaluated\": %zu, \"radius\": %g}\n",
              method, noise, iterations, s.mean, s.std, n, s.count, radius);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 20000;
  double radius = 0.2;
  std::uint64_t seed = 1;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string flag = argv[a];
    if (flag == "--points") n = std::strtoull(argv[a + 1], nullptr, 10);
    else if (flag == "--radius") radius = std::atof(argv[a + 1]);
    else if (flag == "--seed") seed = std::strtoull(argv[a + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = n, .seed = seed});
  const std::vector<int> reported = {1, 2, 3, 4, 10};
  for (double noise : {0.01, 0.05, 0.1}) {
    const NoiseResult noisy = addNoise(sphere.positions, {}, {.positionSigma = noise, .seed = seed + 1});
    // T_r: the curvature from the motion of step k, signed by the true outward normal
    for (int k : reported) {
      const MeanCurvatureMotion motion = meanCurvatureMotion(
          noisy.positions, {.radius = radius, .iterations = static_cast<std::size_t>(k)}, sphere.normal);
      print("Tr", noise, k, meanStd(motion.meanCurvature), radius, n);
    }
    // MLS2: k projections, each from the last; then the degree-2 fit's mean curvature at each point
    std::vector<Vec3> points = noisy.positions;
    for (int k = 1; k <= reported.back(); ++k) {
      const NeighborLists balls = radiusAll(points, radius);
      points = mlsProject(points, balls, {.radius = radius, .degree = 2}, sphere.normal).positions;
      if (std::find(reported.begin(), reported.end(), k) == reported.end()) continue;
      const NeighborLists after = radiusAll(points, radius);
      const CurvatureEstimates estimates = estimateCurvature(
          points, sphere.normal, after, {.method = CurvatureMethod::jet, .kernel = Kernel::constant, .degree = 2});
      print("MLS2", noise, k, meanStd(estimates.meanCurvature), radius, n);
    }
  }
}
