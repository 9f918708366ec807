// Exact distance from a point to the surface of a Sample shape
// (geometry/sampling/shapes.hpp): the truth that a denoiser's output is scored
// against. The surface is what sampleShape samples, so the height fields
// are the patches over [-w, w]^2 (the closest point may lie on a patch's
// border) and the hyperboloid is cut at |z| = sqrt(1 - a^2).
//
//   const double d = distanceToShape({.shape = Shape::torus}, p);
//
// Closed forms for sphere, torus, plane, cube and rounded_box; elsewhere a
// closest-point solve that is exact to rounding (about 1e-14 of the shape's
// size), not to a tolerance:
//   ellipsoid    Eberly's robust bisection on the one root of the
//                Lagrange equation ("Distance from a point to an ellipse, an
//                ellipsoid, or a hyperellipsoid", 2013), with its special
//                cases on the coordinate planes;
//   height fields  minimise |(x, y, f(x, y)) - p|^2 on the square: the
//                distance to any surface point bounds the answer, so the
//                foot lies in a known window, which is scanned on a grid
//                finer than the shape's features; every local minimum of
//                the grid is refined by projected Newton on the square;
//   hyperboloid  the same on the meridian (a function of z alone, rotation
//                symmetry), z in [-z_max, z_max];
//   goursat      Newton on the Lagrange system x - p + λ∇F = 0, F = 0 from
//                the 4 nearest points of a fixed table of surface points
//                (spacing ~0.08) and from the radial projection; the
//                nearest foot that converged onto the surface.
//
// Conventions: the signed distance is negative inside the closed shapes
// (sphere, torus, ellipsoid, goursat, cube, rounded_box); for the open ones
// (height fields, hyperboloid) it is negative on the side opposite the
// shape's normal (below a height field, inside the hyperboloid), judged at
// the closest point. A non-finite point has a NaN distance. Every function
// throws std::invalid_argument for options that sampleShape rejects.
#pragma once
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// The closest point of the surface to `point`, and the signed distance.
struct ShapeFoot {
  Vec3 point = Vec3::Zero();
  double signedDistance = 0;
};

ShapeFoot closestPointOnShape(const SampleOptions& options, const Vec3& point);

// |signedDistanceToShape|: the Euclidean distance to the surface.
double distanceToShape(const SampleOptions& options, const Vec3& point);
double signedDistanceToShape(const SampleOptions& options, const Vec3& point);

// distanceToShape (signedDistanceToShape) of every point, in parallel
// (deterministic: each point on its own); progress counts points.
std::vector<double> distancesToShape(const SampleOptions& options, Positions points, const ProgressFn& progress = {});
std::vector<double> signedDistancesToShape(const SampleOptions& options, Positions points,
                                           const ProgressFn& progress = {});

}  // namespace pcflow
