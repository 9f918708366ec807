#include "pcflow/geometry/curvature/implicit_curvature.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcflow {

std::pair<Vec3, Vec3> tangentBasis(const Vec3& unitNormal) {
  // Duff et al. 2017, Listing 3 (branchless ONB): the sign choice keeps
  // 1 / (sign + n_z) away from 1 / 0, which Frisvad's 2012 form hits at -z.
  const double x = unitNormal.x(), y = unitNormal.y(), z = unitNormal.z();
  const double sign = std::copysign(1.0, z);
  const double a = -1.0 / (sign + z);
  const double b = x * y * a;
  return {Vec3(1.0 + sign * x * x * a, sign * b, -sign * x), Vec3(b, sign + y * y * a, -y)};
}

SurfaceDifferential implicitSurfaceDifferential(const Vec3& gradient, const Mat3& hessian) {
  const double gradientNorm = gradient.norm();
  if (!std::isfinite(gradientNorm) || !(gradientNorm > 0))
    throw std::invalid_argument(
        "implicitSurfaceDifferential: the gradient is zero or not finite, so the point is not a "
        "regular point of the surface");

  const Vec3 normal = gradient / gradientNorm;
  const auto [t1, t2] = tangentBasis(normal);
  // Goldman 2005, §4: the shape operator is S = P Hs P / |g| with
  // P = I - n n^T. Since P t = t for tangents, its matrix in the tangent
  // basis (t1, t2) is W_ij = t_i^T Hs t_j / |g|: the eigenvector along n
  // (eigenvalue 0) never enters, so it cannot be confused with a principal
  // direction whatever the curvatures are.
  const Mat3 symmetric = 0.5 * (hessian + hessian.transpose());
  const Vec3 h1 = symmetric * t1, h2 = symmetric * t2;
  return fromTangentShapeOperator(normal, t1, t2, t1.dot(h1) / gradientNorm, t1.dot(h2) / gradientNorm,
                                  t2.dot(h2) / gradientNorm);
}

SurfaceDifferential fromTangentShapeOperator(const Vec3& normal, const Vec3& t1, const Vec3& t2, double a, double b,
                                             double c) {
  SurfaceDifferential result;
  result.normal = normal;
  // Eigenvalues of [[a, b], [b, c]]: (a + c)/2 ± sqrt(((a - c)/2)^2 + b^2).
  const double mean = 0.5 * (a + c);
  const double halfGap = std::hypot(0.5 * (a - c), b);
  const double scale = std::abs(a) + 2 * std::abs(b) + std::abs(c);
  if (halfGap <= 16 * std::numeric_limits<double>::epsilon() * scale) {
    // Umbilic up to rounding: the computed directions would be rounding
    // noise, so every tangent is taken as principal (see the header).
    result.kmin = result.kmax = mean;
    result.dmin = t1;
    result.dmax = t2;
  } else {
    result.kmin = mean - halfGap;
    result.kmax = mean + halfGap;
    // The kmax eigenvector makes the angle theta = atan2(2b, a - c) / 2 with
    // t1 (tan 2 theta = 2b / (a - c), the branch picking the larger root).
    const double theta = 0.5 * std::atan2(2 * b, a - c);
    const double cosTheta = std::cos(theta), sinTheta = std::sin(theta);
    result.dmax = cosTheta * t1 + sinTheta * t2;
    result.dmin = sinTheta * t1 - cosTheta * t2;  // = dmax rotated by -90°: dmax = n × dmin
  }
  result.meanCurvature = 0.5 * (result.kmin + result.kmax);
  result.gaussCurvature = result.kmin * result.kmax;
  return result;
}

}  // namespace pcflow
