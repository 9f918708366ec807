// Exact differential quantities of an implicit surface F(x) = 0 at a regular
// point, from the gradient g = ∇F and the Hessian Hs = ∇²F there
// (Goldman 2005, "Curvature formulas for implicit curves and surfaces").
// Ground truth for every analytic shape in pcflow (geometry/sampling/shapes.hpp) and
// for implicit polynomial benchmark surfaces.
//
// Conventions (pcflow-wide):
//   - The normal is n = g / |g|: it points towards F > 0. Writing a closed
//     surface with F < 0 inside (|x|^2 - R^2) makes it outward.
//   - Curvature is positive where the surface bends away from its normal:
//     the shape operator is S = dn = P Hs P / |g| (P = I - n n^T), so a
//     sphere of radius R with OUTWARD normal has kmin = kmax = H = +1/R, and
//     with inward normal -1/R. Along a unit tangent t the normal curvature is
//     k(t) = t^T S t = -n · γ''(0) for a unit-speed surface curve γ with
//     γ'(0) = t. This is the opposite sign of the survey's W = -dG (its
//     eq. 7–9 give H = -1/R for an outward sphere); K is the same in both.
//   - kmin <= kmax, H = (kmin + kmax) / 2, K = kmin · kmax.
//   - (dmin, dmax, n) is a right-handed orthonormal frame: dmax = n × dmin.
//     Where the point is umbilic to rounding (kmax - kmin within a few ulps
//     of the curvature) every tangent is principal and the frame is
//     tangentBasis(n), so spheres and planes get a deterministic direction
//     field, smooth on each open hemisphere n_z > 0 and n_z < 0.
#pragma once
#include <utility>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct SurfaceDifferential {
  Vec3 normal = Vec3::Zero();  // unit, g / |g|
  double kmin = 0;             // principal curvatures, kmin <= kmax
  double kmax = 0;
  double meanCurvature = 0;    // (kmin + kmax) / 2
  double gaussCurvature = 0;   // kmin · kmax
  Vec3 dmin = Vec3::Zero();    // unit principal directions, tangent,
  Vec3 dmax = Vec3::Zero();    // dmax = normal × dmin
};

// Differential quantities of {F = 0} at a point where ∇F = gradient and
// ∇²F = hessian (only its symmetric part is used). The result is unchanged
// when F is multiplied by a positive constant; multiplying by -1 flips the
// normal and the signs of kmin, kmax, H (and swaps the roles of min/max).
// Throws std::invalid_argument when the gradient is zero or not finite
// (a singular point has no tangent plane).
SurfaceDifferential implicitSurfaceDifferential(const Vec3& gradient, const Mat3& hessian);

// The principal curvatures and directions of a shape operator given by its
// symmetric matrix [[a, b], [b, c]] in an orthonormal tangent basis (t1, t2)
// of the unit normal n, with t1 × t2 = n, in the conventions above. Where
// kmax - kmin is rounding noise the directions are (t1, t2). The one 2x2
// readout of pcflow: the implicit ground truth and every fit end here.
SurfaceDifferential fromTangentShapeOperator(const Vec3& normal, const Vec3& t1, const Vec3& t2, double a, double b,
                                             double c);

// A deterministic orthonormal tangent pair (t1, t2) for a unit normal n with
// (t1, t2, n) right-handed (t1 × t2 = n). Duff et al. 2017, "Building an
// orthonormal basis, revisited", Listing 3: accurate for every n (no
// cancellation near n = -z), smooth on each open hemisphere n_z > 0 and
// n_z < 0, discontinuous across the equator n_z = 0. For n = +z it returns
// (x, y); for n = -z, (x, -y).
std::pair<Vec3, Vec3> tangentBasis(const Vec3& unitNormal);

}  // namespace pcflow
