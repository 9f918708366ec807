// The orthographic camera of geometry/render/camera.hpp: the view presets'
// axes, parsing view directions, and fitCamera's placement of a box's corners
// inside the viewport with the margin kept.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/render/camera.hpp"

using namespace pcflow;

namespace {

// Components are sums of products of sines and cosines of the angles: exact
// to a few ulps, and cos(90°) = 6e-17 rather than 0.
constexpr double kAxisTolerance = 1e-12;

bool near(const Vec3& a, const Vec3& b, double tolerance = kAxisTolerance) {
  return (a - b).norm() <= tolerance;
}

std::array<Vec3, 8> corners(const BoundingBox& box) {
  std::array<Vec3, 8> out;
  for (int c = 0; c < 8; ++c)
    out[static_cast<std::size_t>(c)] = Vec3((c & 1) ? box.max.x() : box.min.x(),
                                            (c & 2) ? box.max.y() : box.min.y(),
                                            (c & 4) ? box.max.z() : box.min.z());
  return out;
}

struct ScreenExtent {
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX;
  double minY = minX, maxY = -minX;
  double minDepth = minX, maxDepth = -minX;
};

ScreenExtent projectCorners(const Camera& camera, const BoundingBox& box) {
  ScreenExtent e;
  for (const Vec3& corner : corners(box)) {
    const Vec3 p = camera.project(corner);
    e.minX = std::min(e.minX, p.x());
    e.maxX = std::max(e.maxX, p.x());
    e.minY = std::min(e.minY, p.y());
    e.maxY = std::max(e.maxY, p.y());
    e.minDepth = std::min(e.minDepth, p.z());
    e.maxDepth = std::max(e.maxDepth, p.z());
  }
  return e;
}

}  // namespace

TEST_CASE("view presets map the world axes as documented", "[render]") {
  const ViewBasis front = viewBasis(ViewDirection::front());
  CHECK(near(front.right, Vec3::UnitX()));
  CHECK(near(front.up, Vec3::UnitZ()));
  CHECK(near(front.forward, Vec3::UnitY()));

  const ViewBasis side = viewBasis(ViewDirection::side());
  CHECK(near(side.right, Vec3::UnitY()));
  CHECK(near(side.up, Vec3::UnitZ()));
  CHECK(near(side.forward, -Vec3::UnitX()));

  const ViewBasis top = viewBasis(ViewDirection::top());
  CHECK(near(top.right, Vec3::UnitX()));
  CHECK(near(top.up, Vec3::UnitY()));
  CHECK(near(top.forward, -Vec3::UnitZ()));

  // iso: the eye at (+x, -y, +z); right horizontal, up = right × forward.
  const ViewBasis iso = viewBasis(ViewDirection::iso());
  CHECK(near(iso.forward, -Vec3(1, -1, 1) / std::sqrt(3.0)));
  CHECK(near(iso.right, Vec3(1, 1, 0) / std::sqrt(2.0)));
  CHECK(near(iso.up, Vec3(-1, 1, 2) / std::sqrt(6.0)));
}

TEST_CASE("viewBasis is right-handed and orthonormal for any direction", "[render]") {
  for (const ViewDirection view : {ViewDirection{-170, -90}, ViewDirection{30, 20}, ViewDirection{400, -45},
                                   ViewDirection{12.5, 89.9}, ViewDirection{200, 90}}) {
    INFO("azimuth " << view.azimuth << ", elevation " << view.elevation);
    const ViewBasis b = viewBasis(view);
    CHECK(b.right.norm() == Approx(1).epsilon(1e-12));
    CHECK(b.up.norm() == Approx(1).epsilon(1e-12));
    CHECK(b.forward.norm() == Approx(1).epsilon(1e-12));
    CHECK(std::abs(b.right.dot(b.up)) < kAxisTolerance);
    CHECK(std::abs(b.right.dot(b.forward)) < kAxisTolerance);
    CHECK(near(b.right.cross(b.forward), b.up));
    CHECK(b.right.z() == 0);  // horizontal, so z stays up on screen
    if (std::abs(view.elevation) < 90) CHECK(b.up.z() > 0);
  }
  CHECK_THROWS_AS(viewBasis({0, 90.5}), std::invalid_argument);
  CHECK_THROWS_AS(viewBasis({std::numeric_limits<double>::quiet_NaN(), 0}), std::invalid_argument);
}

TEST_CASE("parseViewDirection reads presets and angle pairs", "[render]") {
  CHECK(parseViewDirection("iso") == ViewDirection::iso());
  CHECK(parseViewDirection("FRONT") == ViewDirection::front());
  CHECK(parseViewDirection("Top") == ViewDirection::top());
  CHECK(parseViewDirection("side") == ViewDirection::side());
  CHECK(parseViewDirection("[30, 20]") == ViewDirection{30, 20});
  CHECK(parseViewDirection("30,20") == ViewDirection{30, 20});
  CHECK(parseViewDirection("[30 20]") == ViewDirection{30, 20});
  CHECK(parseViewDirection(" -45  +10.5 ") == ViewDirection{-45, 10.5});
  CHECK(parseViewDirection("0, -90") == ViewDirection{0, -90});

  for (const char* bad : {"", "isometric", "30", "30 20 10", "[30, 20", "30, 20]]", "[[30, 20]]", "30 x",
                          "30 91", "0 -90.5", "nan 0", "inf 0", "30,,20x"}) {
    INFO("'" << bad << "'");
    CHECK_THROWS_AS(parseViewDirection(bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(parseViewDirection("north"), Catch::Matchers::Contains("iso, front, top, side"));
}

TEST_CASE("formatViewDirection names presets and parses back", "[render]") {
  CHECK(formatViewDirection(ViewDirection::iso()) == "iso");
  CHECK(formatViewDirection(ViewDirection::side()) == "side");
  CHECK(formatViewDirection({30, 20}) == "[30, 20]");
  CHECK(formatViewDirection({-12.25, 1.5}) == "[-12.25, 1.5]");
  for (const ViewDirection view : {ViewDirection::front(), ViewDirection{30, 20}, ViewDirection{-12.25, 1.5}})
    CHECK(parseViewDirection(formatViewDirection(view)) == view);
}

TEST_CASE("fitCamera puts the 8 box corners inside the viewport, touching the margin", "[render]") {
  const BoundingBox box{Vec3(-1, 0.5, 2), Vec3(3, 1.5, 2.5)};
  struct Case {
    ViewDirection view;
    PixelRect viewport;
  };
  for (const Case& c : {Case{ViewDirection::iso(), {}}, Case{ViewDirection::front(), {}},
                        Case{ViewDirection::top(), {}}, Case{ViewDirection::side(), {}},
                        Case{{30, 20}, {100, 50, 400, 300}}, Case{{-120, -60}, {0, 0, 200, 700}}}) {
    const CameraOptions options{.width = 1024, .height = 768, .view = c.view, .margin = 0.05, .viewport = c.viewport};
    const PixelRect viewport = c.viewport.empty() ? PixelRect{0, 0, 1024, 768} : c.viewport;
    INFO("view " << c.view.azimuth << ", " << c.view.elevation << " in " << viewport.width << " x "
                 << viewport.height);
    const Camera camera = fitCamera(box, options);
    CHECK(camera.width == 1024);
    CHECK(camera.height == 768);
    const ScreenExtent e = projectCorners(camera, box);
    const double margin = 0.05 * std::min(viewport.width, viewport.height);
    const double left = viewport.x + margin, right = viewport.x + viewport.width - margin;
    const double top = viewport.y + margin, bottom = viewport.y + viewport.height - margin;
    // Positions of about 1000 pixels: a few ulps of that.
    const double eps = 1e-9;
    CHECK(e.minX >= left - eps);
    CHECK(e.maxX <= right + eps);
    CHECK(e.minY >= top - eps);
    CHECK(e.maxY <= bottom + eps);
    const bool touchesX = std::abs(e.minX - left) < eps && std::abs(e.maxX - right) < eps;
    const bool touchesY = std::abs(e.minY - top) < eps && std::abs(e.maxY - bottom) < eps;
    CHECK((touchesX || touchesY));
    CHECK((e.minX + e.maxX) / 2 == Approx(viewport.x + viewport.width / 2.0).margin(eps));
    CHECK((e.minY + e.maxY) / 2 == Approx(viewport.y + viewport.height / 2.0).margin(eps));
    // The depth range is that of the corners.
    CHECK(camera.nearDepth == Approx(e.minDepth).margin(eps));
    CHECK(camera.farDepth == Approx(e.maxDepth).margin(eps));
    CHECK(camera.nearDepth < camera.farDepth);
  }
}

TEST_CASE("fitCamera maps the front view with x to the right and z up", "[render]") {
  // Box 4 × 1 × 2 seen from the front: screen extent 4 wide, 2 high. Usable
  // area 1024 - 2·38.4 by 768 - 2·38.4: the width limits, scale 947.2 / 4.
  const BoundingBox box{Vec3(0, 0, 0), Vec3(4, 1, 2)};
  const Camera camera = fitCamera(box, {.view = ViewDirection::front()});
  CHECK(camera.scale == Approx(947.2 / 4).epsilon(1e-12));
  const Vec3 center = camera.project(Vec3(2, 0.5, 1));
  CHECK(center.x() == Approx(512).epsilon(1e-12));
  CHECK(center.y() == Approx(384).epsilon(1e-12));
  const Vec3 right = camera.project(Vec3(3, 0.5, 1));
  const Vec3 up = camera.project(Vec3(2, 0.5, 2));
  const Vec3 far = camera.project(Vec3(2, 1, 1));
  CHECK(right.x() - center.x() == Approx(camera.scale));
  CHECK(up.y() - center.y() == Approx(-camera.scale));  // y grows downwards
  CHECK(far.z() - center.z() == Approx(0.5));            // depth: larger is farther
  CHECK(camera.toPixels(0.5) == Approx(0.5 * camera.scale));
}

TEST_CASE("fitCamera fits a box flat on screen by its other direction", "[render]") {
  // A segment along x seen from the top has no height on screen.
  const BoundingBox segment{Vec3(-1, 2, 0), Vec3(1, 2, 0)};
  const Camera camera = fitCamera(segment, {.width = 400, .height = 300, .view = ViewDirection::top()});
  CHECK(camera.scale == Approx((400 - 2 * 15.0) / 2).epsilon(1e-12));
  CHECK(std::isfinite(camera.scale));
}

TEST_CASE("fitCamera shows a single point or an empty box as a unit cube", "[render]") {
  // The unit cube from the front is 1 × 1 on screen: scale min(947.2, 691.2).
  const Vec3 point(5, -2, 7);
  const Camera single = fitCamera(BoundingBox{point, point}, {.view = ViewDirection::front()});
  CHECK(single.scale == Approx(691.2).epsilon(1e-12));
  CHECK(single.project(point).x() == Approx(512).epsilon(1e-12));
  CHECK(single.project(point).y() == Approx(384).epsilon(1e-12));

  // A segment along the view direction is a point on screen too.
  const Camera along = fitCamera(BoundingBox{Vec3(0, -1, 0), Vec3(0, 1, 0)}, {.view = ViewDirection::front()});
  CHECK(along.scale == Approx(691.2).epsilon(1e-12));

  const Camera empty = fitCamera(BoundingBox{}, {.view = ViewDirection::front()});
  CHECK(empty.scale == Approx(691.2).epsilon(1e-12));
  CHECK(empty.project(Vec3::Zero()).x() == Approx(512).epsilon(1e-12));
  CHECK(empty.project(Vec3::Zero()).y() == Approx(384).epsilon(1e-12));
}

TEST_CASE("fitCamera of positions skips non-finite ones", "[render]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> positions = {{0, 0, 0}, {nan, 0, 0}, {2, 2, 2}};
  const std::vector<Vec3> finite = {{0, 0, 0}, {2, 2, 2}};
  const Camera a = fitCamera(positions);
  const Camera b = fitCamera(finite);
  CHECK(a.scale == b.scale);
  CHECK(a.center == b.center);
  CHECK(std::isfinite(a.scale));
}

TEST_CASE("fitCamera rejects bad sizes, margins, viewports and views", "[render]") {
  const BoundingBox box{Vec3::Zero(), Vec3::Ones()};
  CHECK_THROWS_AS(fitCamera(box, {.width = 0}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.height = kMaxImageSide + 1}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.margin = 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.margin = -0.01}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.viewport = {900, 0, 200, 100}}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.viewport = {-1, 0, 200, 100}}), std::invalid_argument);
  CHECK_THROWS_AS(fitCamera(box, {.view = {0, -91}}), std::invalid_argument);
  CHECK_NOTHROW(fitCamera(box, {.margin = 0.49}));
}
