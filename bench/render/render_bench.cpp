// Timings of renderScene at 1024 x 768: a 1M-point torus shaded by its
// normals (lambert), by eye-dome lighting (no normals) and through a
// colormap with its colorbar; a 200k-triangle torus mesh; and writePng of
// the picture. Each at 1 and 2 TBB threads, the median of 3 runs.
//
//   pcflow_render_bench [points=1000000] [png=render_bench.png]
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/render/render.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

constexpr int kRuns = 3;

double medianSeconds(int threads, const std::function<void()>& work) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  std::array<double, kRuns> seconds{};
  for (double& s : seconds) {
    const auto start = std::chrono::steady_clock::now();
    work();
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[kRuns / 2];
}


}  // namespace

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1'000'000;
  const std::string png = argc > 2 ? argv[2] : "render_bench.png";
  const SampledShape torus = sampleShape({.shape = Shape::torus, .count = count, .seed = 1});
  const GridMesh mesh = torusGridMesh(400, 250);
  const RenderOptions options{.width = 1024, .height = 768};

  Colorized colors;
  RgbImage image;
  const ColorbarOptions colorbar{.colormap = Colormap::coolwarm, .label = "mean_curvature"};
  struct Case {
    std::string name;
    std::function<void()> work;
  };
  const std::vector<Case> cases = {
      {"points, lambert (normals)",
       [&] { image = renderScene({.points = {{.data = {.positions = torus.positions, .normals = torus.normal}}}}, options); }},
      {"points, EDL (no normals)",
       [&] { image = renderScene({.points = {{.data = {.positions = torus.positions}}}}, options); }},
      {"colorize (coolwarm, symmetric)",
       [&] { colors = colorize(torus.meanCurvature, {.colormap = Colormap::coolwarm, .symmetric = true}); }},
      {"points, colormap + colorbar",
       [&] {
         ColorbarOptions bar = colorbar;
         bar.range = colors.range;
         RenderOptions withBar = options;
         withBar.colorbar = bar;
         image = renderScene({.points = {{.data = {.positions = torus.positions, .colors = colors.colors}}}}, withBar);
       }},
      {"mesh, " + std::to_string(mesh.faces.size() / 1000) + "k triangles, smooth",
       [&] {
         image = renderScene({.meshes = {{.data = {.positions = mesh.positions, .faces = mesh.faces},
                                          .style = {.shading = MeshShading::smooth}}}},
                             options);
       }},
      {"mesh, flat + wireframe",
       [&] {
         image = renderScene({.meshes = {{.data = {.positions = mesh.positions, .faces = mesh.faces},
                                          .style = {.wireframe = true}}}},
                             options);
       }},
      {"writePng 1024 x 768", [&] { writePng(image, png); }},
  };

  std::printf("%zu points, %zu-vertex mesh, %d x %d, median of %d\n\n", count, mesh.positions.size(),
              options.width, options.height, kRuns);
  std::printf("| %-34s | %10s | %10s |\n", "case", "1 thread", "2 threads");
  std::printf("|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(12, '-').c_str(), std::string(12, '-').c_str());
  for (const Case& c : cases) {
    const double one = medianSeconds(1, c.work);
    const double two = medianSeconds(2, c.work);
    std::printf("| %-34s | %7.0f ms | %7.0f ms |\n", c.name.c_str(), 1e3 * one, 1e3 * two);
  }
  return 0;
}
