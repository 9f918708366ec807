// Triangles of geometry/render/mesh.hpp: coverage against the exact pixel-centre
// test, the top-left rule (no cracks, no double paint), depth, flat and smooth
// shading, boundary and wireframe edges, meshBoundaryEdges, meshVertexNormals.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "geometry/render/render_test_util.hpp"
#include "pcflow/geometry/render/mesh.hpp"

using namespace pcflow;
using pcflow::test::coveredPixels;
using pcflow::test::pixelCamera;
using pcflow::test::pixelsOfColor;
using Face = std::array<Index, 3>;

namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{200, 0, 0};
constexpr Rgb kBlue{0, 0, 200};

// Coverage of each face drawn alone: how many faces paint each pixel.
std::vector<int> paintCounts(int width, int height, const std::vector<Vec3>& positions, const std::vector<Face>& faces) {
  std::vector<int> counts(static_cast<std::size_t>(width * height), 0);
  for (const Face& face : faces) {
    Canvas canvas(width, height, kWhite);
    const std::vector<Face> one = {face};
    drawMesh(canvas, pixelCamera(width, height), {.positions = positions, .faces = one}, {.boundary = false});
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += canvas.depth.depth[i] != DepthBuffer::kEmpty;
  }
  return counts;
}

// (b - a) × (p - a) in y-down pixel coordinates.
double cross(const Vec3& a, const Vec3& b, double px, double py) {
  return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
}

// An open grid of nx × ny quads, two triangles each, in the plane z = 0.
struct Grid {
  std::vector<Vec3> positions;
  std::vector<Face> faces;
};
Grid openGrid(int nx, int ny, double cell, Vec3 origin) {
  Grid grid;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) grid.positions.push_back(origin + Vec3(i * cell, j * cell, 0));
  auto vertex = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      grid.faces.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      grid.faces.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  return grid;
}

// A UV sphere of radius 1, outward (right-hand rule), with poles as single vertices.
Grid uvSphere(int slices, int stacks) {
  Grid sphere;
  sphere.positions.push_back({0, 0, 1});
  for (int j = 1; j < stacks; ++j) {
    const double theta = M_PI * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2 * M_PI * i / slices;
      sphere.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  sphere.positions.push_back({0, 0, -1});
  const auto south = static_cast<Index>(sphere.positions.size() - 1);
  auto ring = [slices](int j, int i) { return static_cast<Index>(1 + (j - 1) * slices + (i % slices)); };
  for (int i = 0; i < slices; ++i) {
    sphere.faces.push_back({0, ring(1, i), ring(1, i + 1)});
    sphere.faces.push_back({south, ring(stacks - 1, i + 1), ring(stacks - 1, i)});
  }
  for (int j = 1; j < stacks - 1; ++j)
    for (int i = 0; i < slices; ++i) {
      sphere.faces.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      sphere.faces.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
  return sphere;
}

}  // namespace

TEST_CASE("a triangle covers exactly the pixel centres inside it", "[render]") {
  // Vertices chosen so that no pixel centre lies within 0.01 pixel of an
  // edge (checked; snapping to 1/256 pixel moves an edge by under 0.003): then the
  // top-left rule does not matter and the covered set is the centres
  // strictly inside, in either winding.
  const std::vector<Vec3> positions = {{10.97, 4.27, 0}, {49.88, 12.73, 0}, {22.49, 40.06, 0}};
  for (const Face face : {Face{0, 1, 2}, Face{0, 2, 1}}) {
    const std::vector<Face> faces = {face};
    Canvas canvas(64, 48, kWhite);
    const MeshDrawResult result =
        drawMesh(canvas, pixelCamera(64, 48), {.positions = positions, .faces = faces}, {.boundary = false});
    const Vec3 &a = positions[0], &b = positions[1], &c = positions[2];
    const double area2 = cross(a, b, c.x(), c.y());
    std::size_t inside = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Signed distances to the edges, positive inside.
        const double e[3] = {cross(a, b, px, py) / area2 * (b - a).norm(), cross(b, c, px, py) / area2 * (c - b).norm(),
                             cross(c, a, px, py) / area2 * (a - c).norm()};
        for (double distance : e) REQUIRE(std::abs(distance) > 0.01);
        const bool in = e[0] > 0 && e[1] > 0 && e[2] > 0;
        inside += in;
        CHECK((canvas.depth.at(x, y) != DepthBuffer::kEmpty) == in);
      }
    CHECK(result.pixelsCovered == inside);
    // And the count is the area to within the perimeter.
    const double area = std::abs(area2) / 2;
    const double perimeter = (b - a).norm() + (c - b).norm() + (a - c).norm();
    CHECK(std::abs(static_cast<double>(inside) - area) <= perimeter);
  }
}

TEST_CASE("two triangles sharing an edge leave no crack and paint no pixel twice", "[render]") {
  // The square [2, 30]^2 split along each diagonal: the diagonal passes
  // through 28 pixel centres; the outer edges pass through none, so the union
  // is exactly the 28 × 28 pixels.
  const std::vector<Vec3> positions = {{2, 2, 0}, {30, 2, 0}, {30, 30, 0}, {2, 30, 0}};
  for (const std::vector<Face>& faces : {std::vector<Face>{{0, 1, 2}, {0, 2, 3}}, std::vector<Face>{{0, 1, 3}, {1, 2, 3}},
                                         std::vector<Face>{{2, 1, 0}, {3, 2, 0}}}) {
    const std::vector<int> counts = paintCounts(32, 32, positions, faces);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const bool inSquare = x >= 2 && x < 30 && y >= 2 && y < 30;
        INFO("pixel (" << x << ", " << y << ")");
        REQUIRE(counts[static_cast<std::size_t>(y * 32 + x)] == (inSquare ? 1 : 0));
      }
  }
}

TEST_CASE("a fan of triangles with edges through pixel centres paints each pixel once", "[render]") {
  // An octagon around the pixel centre (16.5, 16.5): horizontal, vertical and
  // diagonal spokes run through pixel centres, and all 8 faces share the
  // centre vertex, which lies on a pixel centre.
  const Vec3 centre(16.5, 16.5, 0);
  std::vector<Vec3> positions = {centre};
  const int ring[8][2] = {{10, 0}, {7, 7}, {0, 10}, {-7, 7}, {-10, 0}, {-7, -7}, {0, -10}, {7, -7}};
  for (const auto& offset : ring) positions.push_back(centre + Vec3(offset[0], offset[1], 0));
  std::vector<Face> faces;
  for (Index k = 0; k < 8; ++k) faces.push_back({0, 1 + k, 1 + (k + 1) % 8});
  const std::vector<int> counts = paintCounts(34, 34, positions, faces);
  int strictlyInside = 0;
  for (int y = 0; y < 34; ++y)
    for (int x = 0; x < 34; ++x) {
      const int count = counts[static_cast<std::size_t>(y * 34 + x)];
      INFO("pixel (" << x << ", " << y << ")");
      REQUIRE(count <= 1);
      // Strictly inside the octagon: on the inner side of all 8 outer edges.
      bool inside = true;
      for (int k = 0; k < 8; ++k) {
        const Vec3& a = positions[static_cast<std::size_t>(1 + k)];
        const Vec3& b = positions[static_cast<std::size_t>(1 + (k + 1) % 8)];
        if (cross(a, b, x + 0.5, y + 0.5) <= 0) inside = false;
      }
      if (inside) {
        ++strictlyInside;
        REQUIRE(count == 1);
      }
    }
  CHECK(counts[16 * 34 + 16] == 1);  // the shared vertex's pixel
  CHECK(strictlyInside > 250);  // the octagon's area is 8 · 35 = 280
}

TEST_CASE("the nearer face wins, and a depth tie goes to the lower face index", "[render]") {
  // Two copies of one square at depths 1 and 2, coloured red and blue.
  const std::vector<Vec3> positions = {{4, 4, 1}, {20, 4, 1}, {20, 20, 1}, {4, 20, 1},
                                       {4, 4, 2}, {20, 4, 2}, {20, 20, 2}, {4, 20, 2}};
  const std::vector<Face> faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const std::vector<Rgb> colors = {kRed, kRed, kBlue, kBlue};
  Canvas canvas(24, 24, kWhite);
  drawMesh(canvas, pixelCamera(24, 24), {.positions = positions, .faces = faces, .faceColors = colors},
           {.boundary = false});
  CHECK(canvas.color.at(10, 10) == kRed);
  CHECK(canvas.depth.at(10, 10) == 1.0f);
  // Reversed order: the near faces come last and still win.
  const std::vector<Face> reversed = {{4, 5, 6}, {4, 6, 7}, {0, 1, 2}, {0, 2, 3}};
  const std::vector<Rgb> reversedColors = {kBlue, kBlue, kRed, kRed};
  Canvas second(24, 24, kWhite);
  drawMesh(second, pixelCamera(24, 24), {.positions = positions, .faces = reversed, .faceColors = reversedColors},
           {.boundary = false});
  CHECK(second.color == canvas.color);

  // The same square twice at one depth: the lower index wins.
  const std::vector<Face> twice = {{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}};
  Canvas tie(24, 24, kWhite);
  drawMesh(tie, pixelCamera(24, 24), {.positions = positions, .faces = twice, .faceColors = reversedColors},
           {.boundary = false});
  CHECK(tie.color.at(10, 10) == kBlue);
  CHECK(pixelsOfColor(tie.color, kRed) == 0);
}

TEST_CASE("depth is interpolated linearly across a face", "[render]") {
  // The plane depth = x / 4 + y / 8 + 1, exact at every pixel centre.
  auto depthAt = [](double x, double y) { return x / 4 + y / 8 + 1; };
  const std::vector<Vec3> positions = {{1, 1, depthAt(1, 1)}, {39, 3, depthAt(39, 3)}, {5, 29, depthAt(5, 29)}};
  const std::vector<Face> faces = {{0, 1, 2}};
  Canvas canvas(40, 30, kWhite);
  drawMesh(canvas, pixelCamera(40, 30), {.positions = positions, .faces = faces});
  int checked = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const float d = canvas.depth.at(x, y);
      if (d == DepthBuffer::kEmpty) continue;
      ++checked;
      // Float depth: relative error 6e-8 of values up to 15.
      REQUIRE(d == Approx(depthAt(x + 0.5, y + 0.5)).margin(2e-6));
    }
  CHECK(checked > 300);
}

TEST_CASE("flat shading is Lambert with a headlight, on both sides", "[render]") {
  // A face facing the camera: shade 1. A face tilted by 60°: |n·v| = 0.5,
  // shade 0.25 + 0.75 / 2 = 0.625, 205 · 0.625 = 128.1.
  const double s = std::sqrt(3.0);
  const std::vector<Vec3> positions = {{2, 2, 0}, {12, 2, 0}, {2, 12, 0},
                                       {20, 2, 0}, {30, 2, 10 * s}, {20, 12, 0}};
  for (const std::vector<Face>& faces : {std::vector<Face>{{0, 1, 2}, {3, 4, 5}}, std::vector<Face>{{0, 2, 1}, {3, 5, 4}}}) {
    Canvas canvas(32, 16, kWhite);
    drawMesh(canvas, pixelCamera(32, 16), {.positions = positions, .faces = faces}, {.boundary = false});
    CHECK(canvas.color.at(4, 4) == kDefaultSurfaceColor);
    CHECK(canvas.color.at(22, 4) == Rgb{128, 128, 128});
  }
  // ambient = 1: no shading at all.
  const std::vector<Face> tilted = {{3, 4, 5}};
  Canvas flat(32, 16, kWhite);
  drawMesh(flat, pixelCamera(32, 16), {.positions = positions, .faces = tilted}, {.color = {10, 20, 30}, .ambient = 1});
  CHECK(flat.color.at(22, 4) == Rgb{10, 20, 30});
}

TEST_CASE("smooth shading interpolates the vertex normals", "[render]") {
  // A flat face with vertex normals all at 60° to the view: shade 0.625 everywhere.
  const std::vector<Vec3> positions = {{2, 2, 0}, {30, 2, 0}, {2, 30, 0}};
  const std::vector<Face> faces = {{0, 1, 2}};
  const Vec3 n(std::sqrt(0.75), 0, 0.5);
  const std::vector<Vec3> normals = {n, n, n};
  Canvas canvas(32, 32, kWhite);
  drawMesh(canvas, pixelCamera(32, 32), {.positions = positions, .faces = faces, .vertexNormals = normals},
           {.shading = MeshShading::smooth, .boundary = false});
  CHECK(canvas.color.at(5, 5) == Rgb{128, 128, 128});
  CHECK(canvas.color.at(20, 6) == Rgb{128, 128, 128});
  // Flat shading ignores them: the face itself faces the camera.
  Canvas flat(32, 32, kWhite);
  drawMesh(flat, pixelCamera(32, 32), {.positions = positions, .faces = faces, .vertexNormals = normals},
           {.boundary = false});
  CHECK(flat.color.at(5, 5) == kDefaultSurfaceColor);

  // Normals (±sin α, 0, cos α) at x = 2 and x = 30: the interpolated normal at
  // the face's middle column points at the camera, the shade rises to 1 there.
  const Vec3 left(-0.8, 0, 0.6), right(0.8, 0, 0.6);
  const std::vector<Vec3> spread = {left, right, left};
  Canvas smooth(32, 32, kWhite);
  drawMesh(smooth, pixelCamera(32, 32), {.positions = positions, .faces = faces, .vertexNormals = spread},
           {.shading = MeshShading::smooth, .boundary = false});
  // At pixel centre (16.5, 2.5) the weights are (13.5/28 left-ish): x weight of
  // right = 14.5 / 28, normal ∝ (0.8 (2·14.5/28 - 1), 0, 0.6).
  const double nx = 0.8 * (2 * 14.5 / 28 - 1);
  const double expected = 205 * (0.25 + 0.75 * 0.6 / std::hypot(nx, 0.6));
  CHECK(std::abs(smooth.color.at(16, 2).r - expected) <= 0.51);
  CHECK(smooth.color.at(16, 2).r > smooth.color.at(3, 2).r + 40);
}

TEST_CASE("vertex colours are interpolated and face colours win over them", "[render]") {
  const std::vector<Vec3> positions = {{0, 0, 0}, {40, 0, 0}, {0, 40, 0}};
  const std::vector<Face> faces = {{0, 1, 2}};
  const std::vector<Rgb> vertexColors = {{0, 0, 0}, {160, 0, 0}, {0, 80, 0}};
  Canvas canvas(40, 40, kWhite);
  drawMesh(canvas, pixelCamera(40, 40), {.positions = positions, .faces = faces, .vertexColors = vertexColors},
           {.ambient = 1, .boundary = false});
  // At (10.5, 20.5) the weights of vertices 1 and 2 are x/40 and y/40:
  // red 160 · 10.5/40 = 42, green 80 · 20.5/40 = 41.
  CHECK(canvas.color.at(10, 20) == Rgb{42, 41, 0});
  const std::vector<Rgb> faceColors = {kBlue};
  Canvas faced(40, 40, kWhite);
  drawMesh(faced, pixelCamera(40, 40),
           {.positions = positions, .faces = faces, .vertexColors = vertexColors, .faceColors = faceColors},
           {.ambient = 1, .boundary = false});
  CHECK(faced.color.at(10, 20) == kBlue);
}

TEST_CASE("meshBoundaryEdges of an open grid is its perimeter", "[render]") {
  const int nx = 5, ny = 3;
  const Grid grid = openGrid(nx, ny, 1, Vec3::Zero());
  std::set<std::array<Index, 2>> expected;
  auto vertex = [](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  auto add = [&](Index a, Index b) { expected.insert({std::min(a, b), std::max(a, b)}); };
  for (int i = 0; i < nx; ++i) add(vertex(i, 0), vertex(i + 1, 0)), add(vertex(i, ny), vertex(i + 1, ny));
  for (int j = 0; j < ny; ++j) add(vertex(0, j), vertex(0, j + 1)), add(vertex(nx, j), vertex(nx, j + 1));
  const std::vector<std::array<Index, 2>> boundary = meshBoundaryEdges(grid.faces);
  CHECK(boundary.size() == 2 * (nx + ny));
  CHECK(std::set<std::array<Index, 2>>(boundary.begin(), boundary.end()) == expected);
  CHECK(std::is_sorted(boundary.begin(), boundary.end()));

  // A closed surface has none; a lone triangle has its 3 edges; a face with a
  // repeated vertex has one proper edge.
  CHECK(meshBoundaryEdges(uvSphere(12, 6).faces).empty());
  const std::vector<Face> lone = {{4, 2, 7}};
  CHECK(meshBoundaryEdges(lone) == std::vector<std::array<Index, 2>>{{2, 4}, {2, 7}, {4, 7}});
  const std::vector<Face> sliver = {{3, 1, 3}};
  CHECK(meshBoundaryEdges(sliver) == std::vector<std::array<Index, 2>>{{1, 3}});
}

TEST_CASE("meshVertexNormals of a sphere mesh are radial", "[render]") {
  // By symmetry each normal lies in its vertex's meridian plane. The bands
  // above and below a ring at polar angle θ have areas in the ratio
  // sin(θ - h/2) : sin(θ + h/2) and normals h/2 either side, tilting the sum
  // by about (h²/4) cot θ: at most h/4 on the rings next to the poles (θ = h).
  const Grid sphere = uvSphere(64, 32);
  const std::vector<Vec3> normals = meshVertexNormals(sphere.positions, sphere.faces);
  REQUIRE(normals.size() == sphere.positions.size());
  double worst = 1;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    CHECK(normals[i].norm() == Approx(1).epsilon(1e-12));
    worst = std::min(worst, normals[i].dot(sphere.positions[i]));
  }
  const double h = M_PI / 32;
  CHECK(worst > std::cos(h / 4));
  CHECK(worst < 1 - 1e-6);  // but they are not exactly radial: the check can fail
  // Reversed winding reverses them; a vertex without a face gets zero.
  std::vector<Face> flipped = sphere.faces;
  for (Face& f : flipped) std::swap(f[1], f[2]);
  std::vector<Vec3> positions = sphere.positions;
  positions.push_back({5, 5, 5});
  const std::vector<Vec3> inward = meshVertexNormals(positions, flipped);
  CHECK(inward[0].dot(sphere.positions[0]) == Approx(-1));
  CHECK(inward.back() == Vec3::Zero());
  const std::vector<Face> bad = {{0, 1, 99999}};
  CHECK_THROWS_AS(meshVertexNormals(sphere.positions, bad), std::invalid_argument);
}

TEST_CASE("boundary edges of an open mesh are drawn in red, a closed mesh has none", "[render]") {
  // A 4 × 4 grid of 8-pixel cells from (4, 4) to (36, 36), facing the camera.
  const Grid grid = openGrid(4, 4, 8, Vec3(4, 4, 0));
  Canvas canvas(40, 40, kWhite);
  const MeshStyle style;
  const MeshDrawResult result =
      drawMesh(canvas, pixelCamera(40, 40), {.positions = grid.positions, .faces = grid.faces}, style);
  CHECK(result.boundaryEdges == 16);
  // The border (2 pixels wide) is red, the inside grey.
  for (int k = 4; k < 36; ++k) {
    CHECK(canvas.color.at(k, 4) == style.boundaryColor);
    CHECK(canvas.color.at(4, k) == style.boundaryColor);
    CHECK(canvas.color.at(k, 36) == style.boundaryColor);  // the far edges
    CHECK(canvas.color.at(36, k) == style.boundaryColor);
  }
  CHECK(canvas.color.at(20, 20) == kDefaultSurfaceColor);
  CHECK(canvas.color.at(10, 27) == kDefaultSurfaceColor);
  // Boundary off: no red at all.
  Canvas plain(40, 40, kWhite);
  drawMesh(plain, pixelCamera(40, 40), {.positions = grid.positions, .faces = grid.faces}, {.boundary = false});
  CHECK(pixelsOfColor(plain.color, style.boundaryColor) == 0);

  // A closed sphere: no boundary edge, no red pixel.
  const Grid sphere = uvSphere(24, 12);
  const Camera camera = fitCamera(sphere.positions, {.width = 80, .height = 80, .view = ViewDirection::front()});
  Canvas closed(80, 80, kWhite);
  const MeshDrawResult closedResult = drawMesh(closed, camera, {.positions = sphere.positions, .faces = sphere.faces});
  CHECK(closedResult.boundaryEdges == 0);
  CHECK(closedResult.pixelsCovered > 3000);  // a disk of radius 36
  CHECK(pixelsOfColor(closed.color, style.boundaryColor) == 0);
}

TEST_CASE("a hole's rim is drawn in red where it is visible", "[render]") {
  // A grid with its middle 2 × 2 cells removed: the hole's 8 edges are
  // boundary too, 16 + 8 in all.
  Grid grid = openGrid(6, 6, 6, Vec3(2, 2, 0));
  std::vector<Face> holed;
  for (std::size_t f = 0; f < grid.faces.size(); ++f) {
    const int cell = static_cast<int>(f / 2), i = cell % 6, j = cell / 6;
    if (i >= 2 && i < 4 && j >= 2 && j < 4) continue;
    holed.push_back(grid.faces[f]);
  }
  Canvas canvas(40, 40, kWhite);
  const MeshStyle style;
  const MeshDrawResult result = drawMesh(canvas, pixelCamera(40, 40), {.positions = grid.positions, .faces = holed});
  CHECK(result.boundaryEdges == 24 + 8);
  // The hole spans x, y in [14, 26]: its rim is red, its inside background.
  CHECK(canvas.color.at(20, 14) == style.boundaryColor);
  CHECK(canvas.color.at(14, 20) == style.boundaryColor);
  CHECK(canvas.color.at(20, 20) == kWhite);
}

TEST_CASE("the wireframe draws every edge over the faces", "[render]") {
  const Grid grid = openGrid(4, 4, 8, Vec3(4, 4, 0));
  const MeshStyle style{.wireframe = true, .boundary = false};
  Canvas canvas(40, 40, kWhite);
  drawMesh(canvas, pixelCamera(40, 40), {.positions = grid.positions, .faces = grid.faces}, style);
  // The inner grid line x = 20 and the diagonal of the cell at (4, 4).
  CHECK(canvas.color.at(20, 9) == style.wireColor);
  CHECK(canvas.color.at(8, 8) == style.wireColor);
  CHECK(canvas.color.at(22, 10) == kDefaultSurfaceColor);
  // An edge behind other faces stays hidden: a grid at depth 5 behind a
  // square at depth 0 that covers it all.
  std::vector<Vec3> positions = grid.positions;
  for (Vec3& p : positions) p.z() = 5;
  const std::size_t base = positions.size();
  for (const Vec3& corner : {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(40, 40, 0), Vec3(0, 40, 0)}) positions.push_back(corner);
  std::vector<Face> faces = grid.faces;
  const auto b = static_cast<Index>(base);
  faces.push_back({b, b + 1, b + 2});
  faces.push_back({b, b + 2, b + 3});
  Canvas hidden(40, 40, kWhite);
  drawMesh(hidden, pixelCamera(40, 40), {.positions = positions, .faces = faces}, style);
  CHECK(pixelsOfColor(hidden.color, kDefaultSurfaceColor) == 40 * 40 - pixelsOfColor(hidden.color, style.wireColor));
  CHECK(hidden.color.at(20, 9) == kDefaultSurfaceColor);
}

TEST_CASE("drawMesh skips faces with non-finite vertices and rejects bad input", "[render]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> positions = {{2, 2, 0}, {12, 2, 0}, {2, 12, 0}, {nan, 5, 0}};
  const std::vector<Face> faces = {{0, 1, 2}, {0, 1, 3}};
  Canvas canvas(16, 16, kWhite);
  const Camera camera = pixelCamera(16, 16);
  const MeshDrawResult result = drawMesh(canvas, camera, {.positions = positions, .faces = faces}, {.boundary = false});
  CHECK(result.facesSkipped == 1);
  CHECK(result.pixelsCovered == coveredPixels(canvas));
  CHECK(result.pixelsCovered > 0);

  const std::vector<Face> outOfRange = {{0, 1, 4}};
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = outOfRange}), std::invalid_argument);
  const std::vector<Rgb> twoColors(2, kRed);
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces, .vertexColors = twoColors}),
                  std::invalid_argument);
  const std::vector<Rgb> oneColor(1, kRed);
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces, .faceColors = oneColor}),
                  std::invalid_argument);
  const std::vector<Vec3> oneNormal(1, Vec3::UnitZ());
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces, .vertexNormals = oneNormal}),
                  std::invalid_argument);
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces}, {.ambient = -0.1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces}, {.boundaryWidth = 0}),
                  std::invalid_argument);
  CHECK_THROWS_AS(drawMesh(canvas, camera, {.positions = positions, .faces = faces}, {.edgeDepthBias = -1}),
                  std::invalid_argument);
}

TEST_CASE("a mesh drawn after points depth-tests against them", "[render]") {
  // An earlier layer at depth 1 over the left half: a face at depth 2 shows
  // only on the right, one at depth 0 everywhere.
  const std::vector<Vec3> positions = {{0, 0, 2}, {20, 0, 2}, {20, 20, 2}, {0, 20, 2}};
  const std::vector<Face> faces = {{0, 1, 2}, {0, 2, 3}};
  Canvas canvas(20, 20, kWhite);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 10; ++x) canvas.depth.depth[canvas.depth.index(x, y)] = 1;
  const MeshDrawResult result = drawMesh(canvas, pixelCamera(20, 20), {.positions = positions, .faces = faces});
  CHECK(result.pixelsCovered == 200);
  CHECK(canvas.color.at(5, 10) == kWhite);
  CHECK(canvas.color.at(15, 10) == kDefaultSurfaceColor);
  CHECK(canvas.depth.at(5, 10) == 1.0f);
  CHECK(canvas.depth.at(15, 10) == 2.0f);
}

TEST_CASE("boundary edges stay hidden behind a nearer earlier layer", "[render]") {
  // An earlier layer at depth 0 covers the image; the open square behind it
  // at depth 10 must not show its red rim through it.
  Canvas canvas(20, 20, kWhite);
  std::fill(canvas.depth.depth.begin(), canvas.depth.depth.end(), 0.0f);
  const std::vector<Vec3> positions = {{4, 4, 10}, {16, 4, 10}, {16, 16, 10}, {4, 16, 10}};
  const std::vector<Face> faces = {{0, 1, 2}, {0, 2, 3}};
  const MeshStyle style;
  const MeshDrawResult result = drawMesh(canvas, pixelCamera(20, 20), {.positions = positions, .faces = faces}, style);
  CHECK(result.pixelsCovered == 0);
  CHECK(result.boundaryEdges == 4);
  CHECK(pixelsOfColor(canvas.color, style.boundaryColor) == 0);
  CHECK(pixelsOfColor(canvas.color, kWhite) == 400);
}

TEST_CASE("an edge much longer than the image is still drawn where it crosses it", "[render]") {
  // One big triangle whose top edge runs along y = 10 from x = -5000 to
  // 5000: the image sees 40 pixels of it, 2 rows wide.
  const std::vector<Vec3> positions = {{-5000, 10, 0}, {5000, 10, 0}, {0, 5000, 0}};
  const std::vector<Face> faces = {{0, 1, 2}};
  Canvas canvas(40, 30, kWhite);
  const MeshStyle style;
  drawMesh(canvas, pixelCamera(40, 30), {.positions = positions, .faces = faces}, style);
  for (int x = 0; x < 40; ++x) {
    INFO("column " << x);
    CHECK(canvas.color.at(x, 10) == style.boundaryColor);
    CHECK(canvas.color.at(x, 11) == style.boundaryColor);
    CHECK(canvas.color.at(x, 12) == kDefaultSurfaceColor);
    CHECK(canvas.color.at(x, 9) == kWhite);
  }
}
