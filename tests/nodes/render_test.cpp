// Render: what lands in the PNG for points and meshes, colours and their
// colorbar, holes in red, determinism, and the errors a user can make.
#include <catch2/catch.hpp>

#include "pcflow/geometry/io/png.hpp"
#include "pcflow/geometry/render/render.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "support/files.hpp"
#include "support/run_pipeline.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

struct PixelCounts {
  std::size_t drawn = 0;  // not the white background
  std::size_t red = 0;    // boundary red
};

PixelCounts countPixels(const RgbImage& image, int fromX = 0) {
  PixelCounts counts;
  for (int y = 0; y < image.height; ++y)
    for (int x = fromX; x < image.width; ++x) {
      const std::uint8_t* p = &image.pixels[3 * (static_cast<std::size_t>(y) * image.width + x)];
      if (p[0] != 255 || p[1] != 255 || p[2] != 255) ++counts.drawn;
      if (p[0] > 200 && p[1] < 60 && p[2] < 60) ++counts.red;
    }
  return counts;
}

std::string spherePipeline(const std::filesystem::path& png, const std::string& renderParams) {
  return "pcflow: 1\nnodes:\n"
         "  sphere: { type: Sample, params: { shape: sphere, n: 4000, seed: 1 } }\n"
         "  picture:\n    type: Render\n    in: { points: sphere }\n"
         "    params: { path: \"" + png.string() + "\", size: [320, 240]" + renderParams + " }\n";
}

// A 10 x 10 grid of quads (two triangles each) in the plane z = 0, with the
// four middle quads left out: one outer border and one hole.
void writeGridWithHole(const std::filesystem::path& file) {
  std::string vertices, faces;
  int faceCount = 0;
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) vertices += std::to_string(i * 0.1) + " " + std::to_string(j * 0.1) + " 0\n";
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      if ((i == 4 || i == 5) && (j == 4 || j == 5)) continue;
      const int a = j * 11 + i, b = a + 1, c = a + 12, d = a + 11;
      faces += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
      faces += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
      faceCount += 2;
    }
  test::writeFile(file, "OFF\n121 " + std::to_string(faceCount) + " 0\n" + vertices + faces);
}

}  // namespace

TEST_CASE("Render draws a sampled sphere into a PNG of the asked size", "[nodes][render]") {
  test::TempDir work;
  test::runPipeline(spherePipeline(work / "sphere.png", ""));
  const RgbImage image = readPng(work / "sphere.png");
  CHECK(image.width == 320);
  CHECK(image.height == 240);
  // The fitted box is the cube [-1, 1]^3; seen from iso it is 3.27 high
  // (2 (cos e + sin e sqrt 2), e = 35.26 deg), fitted into 240 - 2 * 12
  // margin pixels: 66 pixels a unit, so the sphere is a disk of area
  // pi 66^2 = 13.7k pixels, which the splats fill.
  const std::size_t drawn = countPixels(image).drawn;
  CHECK(drawn > 9'000);
  CHECK(drawn < 20'000);
}

TEST_CASE("Render colours by one component of a vector column, NAME[i]", "[nodes][render]") {
  test::TempDir work;
  test::runPipeline(spherePipeline(work / "z.png", ", color: \"normal[2]\""));
  test::runPipeline(spherePipeline(work / "x.png", ", color: \"normal[0]\""));
  // two scalar pictures, each with a colorbar: the components differ, so do they
  CHECK(readPng(work / "z.png").pixels != readPng(work / "x.png").pixels);
}

TEST_CASE("Render gives the same bytes at 1 and 2 threads", "[nodes][render]") {
  test::TempDir work;
  test::runPipeline(spherePipeline(work / "one.png", ", color: truth.kmax"), {.threads = 1});
  test::runPipeline(spherePipeline(work / "two.png", ", color: truth.kmax"), {.threads = 2});
  CHECK(test::readFile(work / "one.png") == test::readFile(work / "two.png"));
}

TEST_CASE("Render colours by a scalar column with a colorbar, and by normals without one", "[nodes][render]") {
  test::TempDir work;
  const std::string withColumn =
      "pcflow: 1\nnodes:\n"
      "  sphere: { type: Sample, params: { shape: ellipsoid, n: 4000, seed: 1 } }\n"
      "  scalar: { type: Render, in: { points: sphere }, params: { path: \"" + (work / "scalar.png").string() +
      "\", size: [320, 240], color: truth.mean_curvature } }\n"
      "  normals: { type: Render, in: { points: sphere }, params: { path: \"" + (work / "normal.png").string() +
      "\", size: [320, 240], color: normal } }\n"
      "  grey: { type: Render, in: { points: sphere }, params: { path: \"" + (work / "grey.png").string() +
      "\", size: [320, 240] } }\n";
  test::runPipeline(withColumn);
  // the colorbar panel takes the right of the picture; without colours it is empty
  const int panel = frameLayout({.width = 320, .height = 240, .colorbar = ColorbarOptions{.label = "truth.mean_curvature"}})
                        .colorbar.x;
  // the gradient runs from viridis(0) at the bottom to viridis(1) at the top
  // (sampled at row centres, so within a step of the ends)
  auto gradientEnds = [&](const RgbImage& image) {
    bool low = false, high = false;
    for (int y = 0; y < image.height; ++y)
      for (int x = panel; x < image.width; ++x) {
        const std::uint8_t* p = &image.pixels[3 * (static_cast<std::size_t>(y) * image.width + x)];
        auto near = [&](const Rgb& c) { return std::abs(p[0] - c.r) + std::abs(p[1] - c.g) + std::abs(p[2] - c.b) <= 12; };
        low = low || near(colormapColor(Colormap::viridis, 0));
        high = high || near(colormapColor(Colormap::viridis, 1));
      }
    return low && high;
  };
  CHECK(gradientEnds(readPng(work / "scalar.png")));
  CHECK(!gradientEnds(readPng(work / "normal.png")));
  // grey and colour pictures of the same points differ
  CHECK(readPng(work / "normal.png").pixels != readPng(work / "grey.png").pixels);
}

TEST_CASE("Render draws the edges of a mesh's hole in red, unless boundary is off", "[nodes][render]") {
  test::TempDir work;
  writeGridWithHole(work / "grid.off");
  auto render = [&](const std::string& params) {
    test::runPipeline("pcflow: 1\nnodes:\n  grid: { type: ReadMesh, params: { path: \"" + (work / "grid.off").string() +
                      "\" } }\n  picture: { type: Render, in: { mesh: grid }, params: { path: \"" +
                      (work / "grid.png").string() + "\", size: [320, 240], view: top" + params + " } }\n");
    return countPixels(readPng(work / "grid.png"));
  };
  // Seen from the top the grid is a square of side 240 - 2 * 12 (margin) =
  // 216 pixels with a hole of 216 / 5 = 43: 44.8k pixels of surface, a border
  // 4 * 216 pixels long and a hole's 4 * 43, the boundary 2 pixels wide.
  const PixelCounts withBoundary = render("");
  CHECK(withBoundary.drawn > 216 * 216 - 43 * 43 - 500);
  CHECK(withBoundary.drawn < 216 * 216 - 43 * 43 + 2500);
  CHECK(withBoundary.red > 2 * 4 * (216 + 43) * 8 / 10);
  CHECK(withBoundary.red < 2 * 4 * (216 + 43) * 12 / 10);
  CHECK(render(", boundary: false").red == 0);
}

TEST_CASE("Render reports a missing input, an unknown column and a bad view", "[nodes][render][bad_input]") {
  test::TempDir work;
  try {
    loadPipelineText("pcflow: 1\nnodes:\n  picture: { type: Render, params: { path: out.png } }\n", test::testRegistry());
    FAIL("loaded");
  } catch (const PipelineError& error) {
    CHECK_THAT(error.what(), Catch::Contains("needs input 'points' or 'mesh'"));
  }
  CHECK_THAT(test::runError(spherePipeline(work / "a.png", ", color: curvature")),
             Catch::Contains("curvature") && Catch::Contains("mean_curvature"));
  CHECK_THAT(test::runError(spherePipeline(work / "b.png", ", view: [10, 120]")), Catch::Contains("elevation"));
  CHECK_THAT(test::runError(spherePipeline(work / "c.png", ", color: \"normal[3]\"")), Catch::Contains("3 components"));
  // Sample's exact values are truth.*: never drawn in place of a missing estimate
  CHECK_THAT(test::runError(spherePipeline(work / "d.png", ", color: kmax")),
             Catch::Contains("no column 'kmax', only its ground truth 'truth.kmax'") &&
                 Catch::Contains("write `color: truth.kmax`"));
  CHECK_THAT(test::runError(spherePipeline(work / "e.png", ", color: \"dmin[2]\"")),
             Catch::Contains("write `color: truth.dmin[2]`"));
  CHECK(work.entries().empty());  // nothing half-written
}

TEST_CASE("Render shades a mesh smooth by its vertex normals when it carries them", "[nodes][render]") {
  test::TempDir work;
  // the unit square seen from the top; the file's normals lean 60 degrees
  // away from the view, so the headlight lights it at cos 60 = 0.5
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\n";
  const std::string normals = "property float nx\nproperty float ny\nproperty float nz\n";
  const std::string faces = "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string lean = " 0.8660254 0 0.5\n";
  test::writeFile(work / "plain.ply", header + faces + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  test::writeFile(work / "leaning.ply", header + normals + faces + "0 0 0" + lean + "1 0 0" + lean + "1 1 0" + lean +
                                            "0 1 0" + lean + "3 0 1 2\n3 0 2 3\n");
  auto centre = [&](const char* file, const char* shading) {
    test::runPipeline("pcflow: 1\nnodes:\n  m: { type: ReadMesh, params: { path: \"" + (work / file).string() +
                      "\" } }\n  picture: { type: Render, in: { mesh: m }, params: { path: \"" +
                      (work / "m.png").string() + "\", size: [64, 64], view: top, boundary: false, shading: " +
                      shading + " } }\n");
    const RgbImage image = readPng(work / "m.png");
    return static_cast<int>(image.pixels[3 * (32 * static_cast<std::size_t>(image.width) + 32)]);
  };
  const int facing = centre("plain.ply", "smooth");
  const int leaning = centre("leaning.ply", "smooth");
  CHECK(leaning < facing);
  // ambient 0.25: 0.25 + 0.75 * 0.5 = 0.625 of the full shade
  CHECK(std::abs(leaning - facing * 0.625) <= 2);
  CHECK(centre("leaning.ply", "flat") == facing);  // flat shading uses the faces' own normals
}
