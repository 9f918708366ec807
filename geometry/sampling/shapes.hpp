// Analytic shapes sampled uniformly by area, with exact ground truth
// (normal, principal curvatures and directions, H, K) at every sample: the
// test bed of every estimator in pcflow (survey §6.2: shapes scaled to
// about [-1, 1]^3, ground truth from the implicit form).
//
//   SampledShape torus = sampleShape({.shape = Shape::torus, .count = 50000, .seed = 1});
//
// Shapes, all centred at the origin (parameters in SampleOptions):
//   sphere     |x|^2 = R^2                                   radius R
//   torus      (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2, axis z   majorRadius R, minorRadius r
//   ellipsoid  x^2/a^2 + y^2/b^2 + z^2/c^2 = 1                semiAxes (a, b, c)
//   hyperboloid  x^2 + y^2 - z^2 = a^2, |z| <= sqrt(1 - a^2)  hyperboloidWaist a (one sheet, K < 0)
//   goursat    |s x|_4^4 - |s x|^2 - 1/2 = 0, s = 1.272       (a rounded cube, K of both signs)
//   cube       the surface of [-h, h]^3, h = side/2              boxSide (sharp edges and corners)
//   rounded_box  the points at distance ρ from the inner box [-a, a]^3, a = h - ρ:
//              flat faces, quarter-cylinder fillets of radius ρ along the 12
//              edges, sphere octants of radius ρ at the 8 corners; it spans
//              [-h, h]^3 like the cube                          boxSide, roundingRadius ρ
// and height fields z = f(x, y) over (x, y) in [-w, w]^2 (halfWidth w):
//   plane      f = 0
//   wave1      f = A cos(ω x)                                waveAmplitude A, waveFrequency ω
//   wave2      f = A cos(ω x) cos(ω y)                       waveAmplitude A, waveFrequency ω
//   sharp      f = -exp(-(x - c)^2 / s^2) - exp(-(x + c)^2 / s^2)   sharpCenter c, sharpWidth s
//   paraboloid f = a (x^2 + y^2)                             quadricCoefficient a
//   saddle     f = a (x^2 - y^2)                             quadricCoefficient a
// With the defaults the torus spans [-1.35, 1.35] in x and y and sharp dips
// to z ≈ -1.02 near x = ±0.1; all others lie in [-1, 1]^3 (hyperboloid,
// goursat, cube and rounded_box touch its faces).
//
// Edge distance (SampledShape::edgeDistance, cube and rounded_box only): on
// the cube, the Euclidean distance from the sample to the nearest of the 12
// edges; on the rounded box, the distance to the nearest fillet (0 on a
// fillet or a corner; on a face, the distance within the face to the line
// where a fillet begins, which is also the Euclidean distance to the nearest
// point of any fillet). With ρ -> 0 the second tends to the first. Both are
// min(a - |u|, a - |v|) for a face sample with in-face coordinates (u, v).
//
// Conventions (those of implicit_curvature.hpp): closed shapes have outward
// normals, height fields the normal with n_z > 0 (the hyperboloid: away from
// its axis); the cube's faces and the rounded box's flat faces have zero
// curvature, its fillets kmin = 0 along the edge and kmax = 1/ρ around it,
// its corners kmin = kmax = 1/ρ; curvature is positive
// where the surface bends away from the normal (outward sphere: +1/R);
// kmin <= kmax, H = (kmin + kmax)/2, K = kmin kmax; (dmin, dmax, normal) is
// right-handed and orthonormal, and on umbilic points (sphere, plane) it is
// tangentBasis(normal).
//
// Determinism: sample i is drawn from Random(seed, i) alone (its rejection
// loop consumes only that stream), so the output is bit-identical at any
// thread count, and sample i does not depend on `count`.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class Shape {
  sphere, torus, ellipsoid, plane, wave1, wave2, sharp, paraboloid, saddle, hyperboloid, goursat, cube, rounded_box
};

struct SampleOptions {
  Shape shape = Shape::sphere;
  std::size_t count = 10000;      // number of samples
  std::uint64_t seed = 0;         // sample i uses Random(seed, i)

  double radius = 1;              // sphere radius R > 0
  double majorRadius = 1;         // torus: ring radius R (centre of the tube)
  double minorRadius = 0.35;      // torus: tube radius r, 0 < r < R
  Vec3 semiAxes = Vec3(1, 0.6, 0.4);  // ellipsoid: a, b, c > 0 along x, y, z

  double halfWidth = 1;           // height fields: (x, y) uniform in [-w, w]^2, w > 0
  double waveAmplitude = 0.2;     // wave1, wave2: A
  double waveFrequency = 5;       // wave1, wave2: ω (radians per unit length)
  double sharpCenter = 0.1;       // sharp: the two troughs sit at x = ±c
  double sharpWidth = 0.1;        // sharp: s > 0 (the default s^2 = 0.01)
  double quadricCoefficient = 0.5;  // paraboloid, saddle: a (z in [0, 1] and [-0.5, 0.5] with w = 1)
  double hyperboloidWaist = 0.5;    // hyperboloid: the narrowest ring's radius a, 0 < a < 1

  double boxSide = 2;             // cube, rounded_box: the box spans [-side/2, side/2]^3
  double roundingRadius = 0.2;    // rounded_box: ρ, 0 < ρ < side/2
};

// One array per quantity, all of length `count`; names follow the
// PointCloud column names (docs/attributes.md).
struct SampledShape {
  std::vector<Vec3> positions;
  std::vector<Vec3> normal;       // unit, outward (closed) or n_z > 0 (height fields)
  std::vector<Vec3> dmin;         // unit principal directions; dmax = normal × dmin
  std::vector<Vec3> dmax;
  std::vector<double> kmin;       // kmin <= kmax
  std::vector<double> kmax;
  std::vector<double> meanCurvature;   // (kmin + kmax) / 2
  std::vector<double> gaussCurvature;  // kmin kmax
  // cube, rounded_box: the distance to the nearest edge (see above); empty
  // for the shapes without edges.
  std::vector<double> edgeDistance;
};

// Whether the shape has edges (cube, rounded_box): SampledShape::edgeDistance is filled.
bool hasEdges(Shape shape);

// Throws std::invalid_argument when a parameter of options.shape is out of
// its range (what sampleShape and the distances of shape_distance.hpp check).
void validateShapeOptions(const SampleOptions& options);

// Samples options.count points uniformly by area on options.shape, in
// parallel; progress receives the number of samples finished. Throws
// std::invalid_argument when a parameter of the chosen shape is out of its
// range (non-positive radius, r >= R, ρ >= side/2, ...); parameters of other
// shapes are ignored.
SampledShape sampleShape(const SampleOptions& options, const ProgressFn& progress = {});

// A torus with axis z as an nu × nv grid of quads, two triangles each,
// wrapping around in both directions: closed, nu nv vertices, 2 nu nv
// triangles, oriented outward. Vertex i nv + j sits at u = 2 pi i / nu
// around the axis and v = 2 pi j / nv around the tube.
struct GridMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<Index, 3>> faces;
};
GridMesh torusGridMesh(int nu, int nv, double majorRadius = 1, double minorRadius = 0.35);

// "sphere", "torus", ... (the enumerator's name).
std::string_view shapeName(Shape shape);

// Inverse of shapeName; throws std::invalid_argument naming the valid shapes.
Shape parseShape(std::string_view name);

// All shape names, in the enumeration's order.
std::span<const std::string_view> shapeNames();

}  // namespace pcflow
