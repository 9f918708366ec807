// geometry/fits/wave_jet.hpp — WaveJets (survey §4.2.2.4, eq. 39-43;
// Bearzi, Digne & Chaine 2018): the height field over a tangent frame in
// polar coordinates, h(rho, theta) = sum phi_{k,n} rho^k e^{i n theta} over
// k <= d, |n| <= k, n = k mod 2 (eq. 39), read at the query.
//
// No solver of its own. rho^k e^{i n theta} = (u^2 + v^2)^((k - |n|) / 2)
// (u ± i v)^|n| is a homogeneous polynomial of degree k, and the k + 1 of
// them (distinct frequencies n) span those polynomials: the wavejets of order
// d span exactly the polynomials of degree <= d. The weighted least-squares
// wavejet fit of order d is therefore the same function as HeightFieldFit of
// degree d (for a real h the complex fit has no imaginary part), and its
// coefficients of order k <= 2 are the Taylor coefficients at (0, 0):
//   phi_00 = h,   phi_{1,±1} = (h_u ∓ i h_v) / 2,
//   phi_20 = (h_uu + h_vv) / 4,   phi_{2,±2} = (h_uu - h_vv ∓ 2 i h_uv) / 8,
// with phi_{k,-n} = conj(phi_{k,n}).
//
//   HeightFieldFit fit;
//   fit.init(query, pcaFrame, {.degree = d, .scale = r});  // d >= 2
//   for (Index j : nbrs.of(i)) fit.add(p[j], w_j);
//   if (fit.finalize() != FitStatus::undefined) {
//     const WaveJetCoefficients phi = waveJetCoefficients(fit.height(), fit.gradient(), fit.hessian());
//     SurfaceDifferential d = waveJetDifferential(fit.frame(), phi);
//   }
//
// The readout, in pcflow's signs (implicit_curvature.hpp; the survey's H
// has the other sign, K the same):
//   - K (eq. 40) and H (eq. 41) are those of the fitted surface at (0, 0),
//     slope included: exact in any frame. The survey prints eq. 41's
//     numerator as 2 phi20 (1 + 4 phi1-1 phi11) + 4 phi2-2 phi11^2 +
//     4 phi22 phi1-1^2, which is not eq. 9 once phi11 != 0; eq. 9 in the
//     phi's is 2 phi20 (1 + 2 phi1-1 phi11) - 4 phi2-2 phi11^2 -
//     4 phi22 phi1-1^2 (the same where phi11 = 0), which this file uses.
//   - kmin, kmax (eq. 42-43) assume the frame is the tangent plane. As
//     printed they are 2 (phi20 ± 2 Re phi22) = h_uu, h_vv: the normal
//     curvatures along the frame's axes, principal only where phi22 is real.
//     Read along the principal axes instead (the frame turned so that
//     phi22 is real and positive) they are 2 phi20 ± 4 |phi22|, the
//     eigenvalues of h's Hessian, the larger at the angle -arg(phi22) / 2
//     from the frame's tangent. In pcflow's signs kmin = -2 phi20 - 4 |phi22|
//     along that angle and kmax = -2 phi20 + 4 |phi22| at a right angle from
//     it, both directions in the frame's plane; the normal is the frame's.
//     In a frame tilted against the surface by the slope g = (h_u, h_v)
//     these are the eigenvalues of -Hess h, not of the shape operator
//     I^-1 II = -(I + g g^T)^-1 Hess h / sqrt(1 + |g|^2): by Ostrowski's
//     theorem the surface's i-th principal curvature is eq. 42-43's times a
//     factor in [(1 + |g|^2)^-3/2, (1 + |g|^2)^-1/2]. There, and only there,
//     H != (kmin + kmax) / 2 and K != kmin kmax: what sets WaveJets'
//     principal curvatures apart from 2-Monge's (survey §4.2.2.4, §7).
#pragma once
#include <Eigen/Core>
#include <complex>

#include "pcflow/geometry/fits/height_field_fit.hpp"
#include "pcflow/geometry/curvature/implicit_curvature.hpp"

namespace pcflow {

// phi_{k,n} of eq. 39 for k <= 2, in the frame's units (rho in lengths:
// phi_{k,n} has the dimension length^(1 - k)). "m" in a name is a minus.
struct WaveJetCoefficients {
  std::complex<double> phi00, phi1m1, phi11, phi2m2, phi20, phi22;
};

// The coefficients of the height field whose value, first derivatives
// (h_u, h_v) and second derivatives (h_uu, h_uv, h_vv) at (0, 0) are given:
// HeightFieldFit's height(), gradient() and hessian().
WaveJetCoefficients waveJetCoefficients(double height, const Eigen::Vector2d& gradient, const Eigen::Vector3d& hessian);

// K (eq. 40), H (eq. 41), kmin, kmax and their directions (eq. 42-43) in
// `frame`, the one the coefficients were fitted in; normal: the frame's.
SurfaceDifferential waveJetDifferential(const TangentFrame& frame, const WaveJetCoefficients& phi);

}  // namespace pcflow
