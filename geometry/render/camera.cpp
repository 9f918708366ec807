#include "pcflow/geometry/render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcflow {

namespace {

constexpr double kPi = 3.141592653589793;

struct Preset {
  std::string_view name;
  ViewDirection view;
};
const std::array<Preset, 4> kPresets = {{{"iso", ViewDirection::iso()},
                                         {"front", ViewDirection::front()},
                                         {"top", ViewDirection::top()},
                                         {"side", ViewDirection::side()}}};

[[noreturn]] void badView(std::string_view text, const std::string& why) {
  throw std::invalid_argument("view '" + std::string(text) + "': " + why +
                              "; expected iso, front, top, side or [azimuth, elevation] in degrees");
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string formatNumber(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace

ViewDirection parseViewDirection(std::string_view text) {
  const std::string name = lowercase(text);
  for (const Preset& preset : kPresets)
    if (name == preset.name) return preset.view;
  // "[a, e]", "a,e", "a e": two numbers between optional brackets.
  std::string body = name;
  for (char& c : body)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::array<double, 2> angles{};
  std::size_t count = 0;
  const char* cursor = body.data();
  const char* end = body.data() + body.size();
  while (cursor < end) {
    if (*cursor == ' ' || *cursor == '\t') {
      ++cursor;
      continue;
    }
    if (count == 2) badView(text, "more than two numbers");
    const char* start = *cursor == '+' ? cursor + 1 : cursor;
    const auto result = std::from_chars(start, end, angles[count]);
    if (result.ec != std::errc() || (result.ptr != end && *result.ptr != ' '))
      badView(text, "not a preset or a pair of numbers");
    cursor = result.ptr;
    ++count;
  }
  if (count != 2) badView(text, "not a preset or a pair of numbers");
  // Reject a bracket that is opened and not closed, or closed twice: the
  // numbers alone decide, but "[30, 20" is a typo worth reporting.
  if (std::count(name.begin(), name.end(), '[') != std::count(name.begin(), name.end(), ']') ||
      std::count(name.begin(), name.end(), '[') > 1)
    badView(text, "unbalanced brackets");
  const ViewDirection view{angles[0], angles[1]};
  if (!std::isfinite(view.azimuth) || !std::isfinite(view.elevation) || view.elevation < -90 ||
      view.elevation > 90)
    badView(text, "the elevation must lie in [-90, 90] and both angles be finite");
  return view;
}

std::string formatViewDirection(const ViewDirection& view) {
  for (const Preset& preset : kPresets)
    if (view == preset.view) return std::string(preset.name);
  return "[" + formatNumber(view.azimuth) + ", " + formatNumber(view.elevation) + "]";
}

ViewBasis viewBasis(const ViewDirection& view) {
  if (!std::isfinite(view.azimuth) || !std::isfinite(view.elevation) || view.elevation < -90 ||
      view.elevation > 90)
    throw std::invalid_argument("view direction: elevation " + formatNumber(view.elevation) +
                                " and azimuth " + formatNumber(view.azimuth) +
                                " must be finite, the elevation in [-90, 90]");
  const double a = view.azimuth * kPi / 180;
  const double e = view.elevation * kPi / 180;
  ViewBasis basis;
  const Vec3 eye(std::cos(e) * std::sin(a), -std::cos(e) * std::cos(a), std::sin(e));
  basis.forward = -eye;
  basis.right = Vec3(std::cos(a), std::sin(a), 0);
  basis.up = basis.right.cross(basis.forward).normalized();
  return basis;
}

Camera fitCamera(const BoundingBox& inputBox, const CameraOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide ||
      options.height > kMaxImageSide)
    throw std::invalid_argument("camera: image size " + std::to_string(options.width) + " x " +
                                std::to_string(options.height) + " is outside 1.." +
                                std::to_string(kMaxImageSide));
  if (!(options.margin >= 0 && options.margin < 0.5))
    throw std::invalid_argument("camera: margin " + formatNumber(options.margin) +
                                " must lie in [0, 0.5)");
  PixelRect viewport = options.viewport;
  if (viewport.empty()) viewport = {0, 0, options.width, options.height};
  if (viewport.x < 0 || viewport.y < 0 || viewport.x + viewport.width > options.width ||
      viewport.y + viewport.height > options.height)
    throw std::invalid_argument("camera: the viewport is not inside the image");

  const ViewBasis basis = viewBasis(options.view);
  BoundingBox box = inputBox;
  if (box.empty()) box = {Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  const Vec3 center = 0.5 * (box.min + box.max);

  // Extent of the 8 corners along right, up and forward, relative to the centre.
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 high = -low;
  auto extents = [&](const BoundingBox& b) {
    low.setConstant(std::numeric_limits<double>::infinity());
    high = -low;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p((corner & 1) ? b.max.x() : b.min.x(), (corner & 2) ? b.max.y() : b.min.y(),
                   (corner & 4) ? b.max.z() : b.min.z());
      const Vec3 d = p - center;
      const Vec3 q(d.dot(basis.right), d.dot(basis.up), d.dot(basis.forward));
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
  };
  extents(box);
  const double tiny = 1e-12 * (1 + center.cwiseAbs().maxCoeff());
  if (high.x() - low.x() <= tiny && high.y() - low.y() <= tiny) {
    // A single point (or a segment along the view): show a unit cube around it.
    box = {center - Vec3::Constant(0.5), center + Vec3::Constant(0.5)};
    extents(box);
  }

  const double marginPixels = options.margin * std::min(viewport.width, viewport.height);
  const double usableX = viewport.width - 2 * marginPixels;
  const double usableY = viewport.height - 2 * marginPixels;
  const double extentX = high.x() - low.x();
  const double extentY = high.y() - low.y();
  double scale = std::numeric_limits<double>::infinity();
  if (extentX > tiny) scale = std::min(scale, usableX / extentX);
  if (extentY > tiny) scale = std::min(scale, usableY / extentY);

  Camera camera;
  camera.width = options.width;
  camera.height = options.height;
  camera.right = basis.right;
  camera.up = basis.up;
  camera.forward = basis.forward;
  camera.scale = scale;
  // The centre of the projected extent goes to the centre of the viewport.
  camera.center = center + basis.right * (0.5 * (low.x() + high.x())) +
                  basis.up * (0.5 * (low.y() + high.y()));
  camera.originX = viewport.x + 0.5 * viewport.width;
  camera.originY = viewport.y + 0.5 * viewport.height;
  // camera.center differs from the box centre along right and up only, so
  // depths measured from either are the same.
  camera.nearDepth = low.z();
  camera.farDepth = high.z();
  return camera;
}

Camera fitCamera(Positions positions, const CameraOptions& options) {
  return fitCamera(boundingBox(positions), options);
}

}  // namespace pcflow
