// CGAL peer of the scale-space meshing benchmark (bench/scale-space):
// Scale_space_surface_reconstruction_3, Digne et al.'s method as CGAL 5.5
// ships it.
//
//   cgal_scale_space alpha|advancing-front POINTS.bin --out MESH.ply [--threads T]
//                    [--iterations I] [--neighbors K] [--samples S]
//
// Library calls timed ("seconds"; "smooth_seconds" and "mesh_seconds" are its
// two parts), on the .bin points (float64) converted to CGAL points first:
//   Scale_space_surface_reconstruction_3 reconstruct(points), then
//   reconstruct.increase_scale(I, Weighted_PCA_smoother(K, S)) (default 4
//   iterations, K = 12 neighbors and S = 300 samples: CGAL's defaults, the
//   radius estimated from the mean distance to the K-th neighbor over S
//   sampled points, at the first iteration, and kept),
//   reconstruct.reconstruct_surface(mesher) with
//     alpha            Alpha_shape_mesher(smoother.squared_radius()) (no
//                      shells, not forced manifold: what CGAL's default
//                      reconstruct_surface() does);
//     advancing-front  Advancing_front_mesher() (no facet length bound,
//                      radius ratio bound 5, beta 0.52: CGAL's defaults).
// The facets index the points in their input order (CGAL keeps it), so the
// mesh written is the facets on the original points: the back-projection to
// the input scale. Threads: tbb::global_control (the smoother runs on TBB;
// the meshers are sequential). Prints one JSON line: tool, method, n,
// threads, seconds, smooth_seconds, mesh_seconds, write_seconds, triangles,
// vertices, peak_rss_mib, params (squared_radius: the smoother's).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Scale_space_reconstruction_3/Advancing_front_mesher.h>
#include <CGAL/Scale_space_reconstruction_3/Alpha_shape_mesher.h>
#include <CGAL/Scale_space_reconstruction_3/Weighted_PCA_smoother.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>
#include <tbb/global_control.h>

#include <array>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../../neighborhoods/peers/harness_common.hpp"

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Reconstruction = CGAL::Scale_space_surface_reconstruction_3<Kernel>;
using Smoother = CGAL::Scale_space_reconstruction_3::Weighted_PCA_smoother<Kernel>;
using Alpha_mesher = CGAL::Scale_space_reconstruction_3::Alpha_shape_mesher<Kernel>;
using Front_mesher = CGAL::Scale_space_reconstruction_3::Advancing_front_mesher<Kernel>;

namespace {

struct Options {
  std::string method;  // alpha | advancing-front
  std::string points, out;
  int threads = 1, iterations = 4, neighbors = 12, samples = 300;
};

void usage() {
  std::cerr << "usage: cgal_scale_space alpha|advancing-front POINTS.bin --out MESH.ply [--threads T]\n"
               "                        [--iterations I] [--neighbors K] [--samples S]\n";
}

Options parse_args(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { usage(); harness::fail(a + " needs a value"); }
      return argv[++i];
    };
    if (a == "--threads") o.threads = harness::parse_positive(a, value());
    else if (a == "--iterations") o.iterations = harness::parse_positive(a, value());
    else if (a == "--neighbors") o.neighbors = harness::parse_positive(a, value());
    else if (a == "--samples") o.samples = harness::parse_positive(a, value());
    else if (a == "--out") o.out = value();
    else if (a == "-h" || a == "--help") { usage(); std::exit(0); }
    else if (a.rfind("--", 0) == 0) { usage(); harness::fail("unknown option " + a); }
    else positional.push_back(a);
  }
  if (positional.size() != 2) { usage(); harness::fail("expected METHOD and POINTS.bin"); }
  o.method = positional[0];
  o.points = positional[1];
  if (o.method != "alpha" && o.method != "advancing-front") { usage(); harness::fail("unknown method '" + o.method + "'"); }
  if (o.out.empty()) { usage(); harness::fail("--out MESH.ply is required"); }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_args(argc, argv);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
  const std::vector<harness::Vec3> raw = harness::read_bin(o.points);
  if (raw.size() <= static_cast<std::size_t>(o.neighbors))
    harness::fail("'" + o.points + "' holds " + std::to_string(raw.size()) + " points, not more than --neighbors");
  std::vector<Point> points;
  points.reserve(raw.size());
  for (const auto& p : raw) points.emplace_back(p[0], p[1], p[2]);

  const auto t0 = harness::Clock::now();
  Reconstruction reconstruct(points.begin(), points.end());
  Smoother smoother(static_cast<unsigned>(o.neighbors), static_cast<unsigned>(o.samples));
  reconstruct.increase_scale(static_cast<std::size_t>(o.iterations), smoother);
  const double smooth_seconds = harness::seconds_since(t0);
  const auto t1 = harness::Clock::now();
  if (o.method == "alpha") reconstruct.reconstruct_surface(Alpha_mesher(smoother.squared_radius()));
  else reconstruct.reconstruct_surface(Front_mesher());
  const double mesh_seconds = harness::seconds_since(t1);
  const double seconds = harness::seconds_since(t0);

  const auto t2 = harness::Clock::now();
  std::vector<std::array<std::size_t, 3>> facets(reconstruct.facets_begin(), reconstruct.facets_end());
  if (!CGAL::IO::write_PLY(o.out, points, facets)) harness::fail("cannot write '" + o.out + "'");
  const double write_seconds = harness::seconds_since(t2);

  std::ostringstream js;
  js.precision(6);
  js << std::fixed << "{\"tool\":\"cgal\",\"method\":\"" << o.method << "\",\"n\":" << raw.size()
     << ",\"threads\":" << o.threads << ",\"seconds\":" << seconds << ",\"smooth_seconds\":" << smooth_seconds
     << ",\"mesh_seconds\":" << mesh_seconds << ",\"write_seconds\":" << write_seconds
     << ",\"triangles\":" << facets.size() << ",\"vertices\":" << points.size();
  js.precision(1);
  js << ",\"peak_rss_mib\":" << harness::peak_rss_mib() << std::defaultfloat;
  js.precision(17);
  js << ",\"params\":{\"iterations\":" << o.iterations << ",\"neighbors\":" << o.neighbors << ",\"samples\":" << o.samples
     << ",\"squared_radius\":" << smoother.squared_radius() << "},\"cgal\":\"" << CGAL_VERSION_STR << "\"}";
  std::cout << js.str() << std::endl;
  return 0;
}
