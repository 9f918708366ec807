// An orthographic camera for the software renderer, fitted to the bounding
// box of what is drawn.
//
// Conventions: z is up. A view direction is given by where the eye sits,
// seen from the scene: azimuth a and elevation e in degrees put it along
//   eye(a, e) = (cos e sin a, -cos e cos a, sin e),
// so azimuth 0 looks from -y, azimuth 90 from +x, and elevation 90 from
// straight above. The camera looks along forward = -eye(a, e); the image's
// right is (cos a, sin a, 0) (horizontal, so z stays up on screen for
// |e| < 90) and up = right × forward. Presets:
//   front  (0, 0)        looks along +y:   x right, z up
//   side   (90, 0)       looks along -x:   y right, z up (the right-hand side)
//   top    (0, 90)       looks along -z:   x right, y up
//   iso    (45, 35.26)   looks along -(1, -1, 1)/√3: the eye at (+x, -y, +z),
//                        the elevation atan(1/√2) of a cube's diagonal
//
// A world point p maps to continuous pixel coordinates
//   x = originX + scale (p - center)·right,   y = originY - scale (p - center)·up
// (pixel (i, j) has its centre at (i + 0.5, j + 0.5); y grows downwards) and a
// depth (p - center)·forward: world units, larger is farther.
#pragma once
#include <span>
#include <string>
#include <string_view>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/render/image.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct ViewDirection {
  double azimuth = 45;                      // degrees, any value
  double elevation = 35.264389682754654;    // degrees, in [-90, 90]; atan(1/√2)

  static ViewDirection iso() { return {}; }
  static ViewDirection front() { return {0, 0}; }
  static ViewDirection side() { return {90, 0}; }
  static ViewDirection top() { return {0, 90}; }
  friend bool operator==(const ViewDirection&, const ViewDirection&) = default;
};

// "iso", "front", "top", "side" (case-insensitive), or "[azimuth, elevation]"
// in degrees (brackets optional, comma or blank separated: "30,20", "[30 20]").
// std::invalid_argument naming the accepted forms otherwise, or when the
// elevation is outside [-90, 90].
ViewDirection parseViewDirection(std::string_view text);
// The preset's name when it is one, else "[azimuth, elevation]" (%.6g each);
// parseViewDirection reads it back.
std::string formatViewDirection(const ViewDirection& view);

// The camera's orthonormal frame for a view direction (see the header comment).
struct ViewBasis {
  Vec3 right;
  Vec3 up;
  Vec3 forward;  // into the screen, away from the eye
};
// std::invalid_argument for a non-finite angle or an elevation outside [-90, 90].
ViewBasis viewBasis(const ViewDirection& view);

struct Camera {
  int width = 0;                  // image size in pixels
  int height = 0;
  Vec3 right = Vec3::UnitX();     // orthonormal, from viewBasis
  Vec3 up = Vec3::UnitY();
  Vec3 forward = -Vec3::UnitZ();
  Vec3 center = Vec3::Zero();     // the world point that lands at (originX, originY)
  double originX = 0;
  double originY = 0;
  double scale = 1;               // pixels per world unit
  // The depth range of the fitted box; EDL places its virtual eye in front
  // of nearDepth. Drawing is not clipped to it.
  double nearDepth = 0;
  double farDepth = 0;

  // (pixel x, pixel y, depth) of a world point.
  Vec3 project(const Vec3& p) const {
    const Vec3 d = p - center;
    return {originX + scale * d.dot(right), originY - scale * d.dot(up), d.dot(forward)};
  }
  // A world length (a point radius) in pixels.
  double toPixels(double worldLength) const { return worldLength * scale; }
};

struct CameraOptions {
  int width = 1024;               // image size in pixels
  int height = 768;
  ViewDirection view = {};        // iso
  // Empty space around the box on every side, as a fraction of the
  // viewport's smaller side.
  double margin = 0.05;
  // The part of the image the box is fitted into (a colorbar or a title can
  // keep the rest); empty: the whole image.
  PixelRect viewport = {};
};

// The orthographic camera that shows the whole box as large as the viewport
// allows with the margin kept: the 8 corners, projected, lie within the
// viewport shrunk by the margin, touching it on at least one axis and centred
// on both. A box that is flat on screen in one direction is fitted by the
// other; a single point or an empty box (shown as the unit cube around its
// centre, or the origin) gets a scale from its size alone.
// std::invalid_argument for a bad size, margin (not in [0, 0.5)), viewport
// (not inside the image) or view.
Camera fitCamera(const BoundingBox& box, const CameraOptions& options = {});

// fitCamera on the box of the positions (non-finite ones skipped).
Camera fitCamera(Positions positions, const CameraOptions& options = {});

}  // namespace pcflow
