// pcflow's harness of the denoising benchmark (README.md here): the peers'
// command line and one-line JSON (peers/denoise_harness.hpp, included), so
// that run.sh runs every tool the same way on the same files.
//
//   pcflow_denoise mederos|fleishman|mls POINTS.bin --out OUT.bin [--normals-out NORMALS.bin]
//                  [--threads T] [--k K] [--repeats R] [--passes P]
//                  [--sigma-g SPACINGS] [--sigma-w SPACINGS] [--spacing S]
//
// What the nodes compute, through the functions they call:
//   mederos, fleishman  RadiusGraph grown (k_seed 8, radius sigma_w, as the
//                       paper's §3) -> RobustDenoise: grownAll + robustDenoise,
//                       `passes` of them (later passes grow their own
//                       neighborhoods inside robustDenoise);
//   mls                 KNN (k, the point itself included) -> MLSProject
//                       (radius auto, degree 2): knnAll + mlsProject.
// "seconds" is the neighborhoods (tree build included) plus the denoiser, as
// the peers time their own k-d trees; "neighbors_seconds" the first part.
//
// Lengths: s is the cloud's spacing, estimateSpacing (what `N spacing`
// resolves to in a pipeline), timed on its own as "spacing_seconds", or
// --spacing S given. sigma_w defaults to s sqrt(K / pi), the radius whose
// disc holds about K points (radiusForNeighbors; PCL MLS gets the same
// radius): every tool then sees neighborhoods of about K points. sigma_g
// defaults to 1 spacing, the node's default (the paper's h); the tolerance is
// the node's 0.001 spacing.
//
// "dropped": the points left where they were (status undefined: too few or
// collinear neighbors); their normals are zero.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "peers/denoise_harness.hpp"
#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"
#include "pcflow/geometry/smoothing/mls_projection.hpp"
#include "pcflow/geometry/smoothing/robust_denoise.hpp"

using namespace pcflow;

namespace {

constexpr std::size_t kSeed = 8;          // RadiusGraph grown's k_seed (the paper's)
constexpr double kToleranceSpacings = 0.001;  // RobustDenoise's default tolerance

struct Denoised {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<FitStatus> status;
  double neighborSeconds = 0;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Denoised robust(Positions points, const RobustDenoiseOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const NeighborLists lists =
      grownAll(points, {.radius = options.sigmaW, .kSeed = options.kSeed, .maxNeighbors = options.maxNeighbors});
  Denoised out;
  out.neighborSeconds = secondsSince(start);
  RobustDenoised result = robustDenoise(points, lists, options);
  out.positions = std::move(result.position);
  out.normals = std::move(result.normal);
  out.status = std::move(result.status);
  return out;
}

Denoised mls(Positions points, std::size_t k) {
  const auto start = std::chrono::steady_clock::now();
  const NeighborLists lists = knnAll(points, {.k = k});
  Denoised out;
  out.neighborSeconds = secondsSince(start);
  MlsProjection result = mlsProject(points, lists, {.radius = 0, .degree = 2});
  out.positions = std::move(result.positions);
  out.normals = std::move(result.normal);
  out.status = std::move(result.status);
  return out;
}

denoise::Vec3 toRow(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

int main(int argc, char** argv) {
  const denoise::Tool_spec spec{
      "pcflow_denoise",
      {"mederos", "fleishman", "mls"},
      {{"--passes", "P  mederos, fleishman: RobustDenoise's passes (default 1)"},
       {"--sigma-g", "G  mederos, fleishman: sigma_g in spacings (default 1, the node's)"},
       {"--sigma-w", "W  mederos, fleishman: sigma_w, the grown radius, in spacings (default sqrt(K/pi))"},
       {"--max-neighbors", "M  mederos, fleishman: keep at most M of each grown neighborhood, grown nearest-first "
                           "(RadiusGraph's and RobustDenoise's max_neighbors; default 0: all within sigma_w)"},
       {"--spacing", "S  the spacing (default: estimated, timed as spacing_seconds)"}}};
  const denoise::Options opt = denoise::parse_args(argc, argv, spec);
  const int passes = denoise::positive_integer(opt, "--passes", 1);
  if (opt.method == "mls" && (opt.extra.count("--passes") || opt.extra.count("--sigma-g") || opt.extra.count("--sigma-w") ||
                              opt.extra.count("--max-neighbors")))
    harness::fail("--passes, --sigma-g, --sigma-w and --max-neighbors are for mederos and fleishman");
  const int maxNeighbors = opt.extra.count("--max-neighbors") ? denoise::positive_integer(opt, "--max-neighbors", 1) : 0;
  const std::vector<denoise::Vec3> raw = denoise::read_input(opt);
  std::vector<Vec3> points(raw.size());
  std::transform(raw.begin(), raw.end(), points.begin(), [](const denoise::Vec3& p) { return Vec3(p[0], p[1], p[2]); });

  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt.threads));
  const auto k = static_cast<std::size_t>(opt.k);
  try {
    std::vector<double> spacingSeconds;
    double spacing = denoise::positive_number(opt, "--spacing", 0);
    if (spacing == 0) {
      const auto start = std::chrono::steady_clock::now();
      spacing = estimateSpacing(points);
      spacingSeconds.push_back(secondsSince(start));
    }
    const RobustDenoiseOptions robustOptions{
        .method = opt.method == "fleishman" ? DenoiseMethod::fleishman : DenoiseMethod::mederos,
        .sigmaG = denoise::positive_number(opt, "--sigma-g", 1) * spacing,
        .sigmaW = denoise::positive_number(opt, "--sigma-w", std::sqrt(static_cast<double>(k) / std::numbers::pi)) *
                  spacing,
        .tolerance = kToleranceSpacings * spacing,
        .passes = passes,
        .kSeed = kSeed,
        .maxNeighbors = static_cast<std::size_t>(maxNeighbors)};

    Denoised result;
    std::vector<double> seconds, neighborSeconds;
    for (int r = 0; r < opt.repeats; ++r) {
      result = {};
      const auto start = std::chrono::steady_clock::now();
      result = opt.method == "mls" ? mls(points, k) : robust(points, robustOptions);
      seconds.push_back(secondsSince(start));
      neighborSeconds.push_back(result.neighborSeconds);
    }

    denoise::Rows rows{{}, {}, 0};
    rows.positions.reserve(points.size());
    rows.normals.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      rows.positions.push_back(toRow(result.positions[i]));
      rows.normals.push_back(toRow(result.normals[i]));
      if (result.status[i] == FitStatus::undefined) ++rows.dropped;
    }
    denoise::write_outputs(opt, rows);
    std::vector<std::pair<std::string, double>> params{{"spacing", spacing}};
    if (opt.method == "mls") {
      params.push_back({"degree", 2});
    } else {
      params.insert(params.end(), {{"passes", passes},
                                   {"sigma_g", robustOptions.sigmaG},
                                   {"sigma_w", robustOptions.sigmaW},
                                   {"k_seed", static_cast<double>(kSeed)},
                                   {"max_neighbors", static_cast<double>(maxNeighbors)}});
    }
    std::vector<denoise::Timings> more{{"neighbors_seconds", neighborSeconds}};
    if (!spacingSeconds.empty()) more.push_back({"spacing_seconds", spacingSeconds});
    denoise::print_json("pcflow", opt, points.size(), seconds, more, rows.dropped, params);
  } catch (const std::exception& error) {
    harness::fail(error.what());
  }
  return 0;
}
