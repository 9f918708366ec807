// The analytic definitions behind geometry/sampling/shapes.hpp that both the sampler
// (shapes.cpp) and the exact distances (shape_distance.cpp) evaluate: the
// height fields with their derivatives, the Goursat quartic, the rounded
// box's inner box. One definition each, so that the samples and the
// distances can never describe two different surfaces.
#pragma once
#include "pcflow/geometry/sampling/shapes.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow::shape_fields {

// f and its first two derivatives at (x, y).
struct HeightDerivatives {
  double f = 0, fx = 0, fy = 0, fxx = 0, fxy = 0, fyy = 0;
};

// The height field z = f(x, y) of options.shape (plane, wave1, wave2,
// sharp, paraboloid, saddle; f = 0 for any other shape).
HeightDerivatives heightField(const SampleOptions& options, double x, double y);

bool isHeightField(Shape shape);

// Goursat: F(x) = G(s x) with G(y) = |y|_4^4 - |y|^2 - 1/2 and s the scale
// that brings the surface into [-1, 1]^3 (shapes.cpp derives it).
// F < 0 inside, so ∇F points outward.
extern const double kGoursatScale;
double goursatValue(const Vec3& x);
Vec3 goursatGradient(const Vec3& x);
Mat3 goursatHessian(const Vec3& x);

// cube and rounded_box are the points at distance roundingRadius from the
// inner box [-a, a]^3, a = side/2 - roundingRadius (the cube: radius 0).
double boxRoundingRadius(const SampleOptions& options);
double boxInnerHalfSide(const SampleOptions& options);

}  // namespace pcflow::shape_fields
