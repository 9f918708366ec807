// Radial weighting kernels Omega(t) on t = d / r (survey §5.2, eq. 57, Fig. 6),
// with their first and second derivatives with respect to t.
//
// Every kernel is 0 for t >= 1 (the constant kernel: 1 on [0, 1], 0 beyond),
// so a neighbor exactly at the evaluation radius gets weight 0 under the
// compact kernels, as eq. 57 prescribes. Derivatives are those of the branch
// that holds at t: the one-sided values at t = 1 are not returned, 0 is. The
// domain is t >= 0 (a distance over a radius); NaN gives 0.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <concepts>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pcflow {

enum class Kernel {
  constant,  // Omega = 1: uniform weights (survey Table 2, "constant")
  gaussian,  // Omega = exp(-t^2 / (2 sigma^2)), sigma = 0.4, truncated at t = 1
  biweight,  // Omega = (1 - t^2)^2, the "quartic" of the survey's experiments
  wendland,  // Omega = (1 - t)^4 (4 t + 1) [Wen95]
  bump,      // Omega = exp(-t^2 / (1 - t^2)) = exp(1 - 1/(1 - t^2)) [BLM22], survey §4.3.3
};

// Width of the truncated Gaussian. The survey (Fig. 6) does not give one and
// Ponca's GaussianWeightKernel uses sigma = 1, which leaves Omega(1) = 0.61:
// truncating that at t = 1 would be a step of 61%. sigma = 0.4 makes the
// Gaussian comparable to the quartic the survey standardises on (half value
// at t = 0.47 against 0.54; weighted disk area 2 pi sigma^2 (1 - e^-3.125) =
// 0.96 against pi/3 = 1.05) and leaves a step of Omega(1-) = e^-3.125 = 0.044.
inline constexpr double gaussianKernelSigma = 0.4;

// Kernel names as YAML writes them, in enum order.
inline constexpr std::array<std::string_view, 5> kernelNames = {"constant", "gaussian", "biweight",
                                                                "wendland", "bump"};

inline std::string_view kernelName(Kernel kernel) {
  return kernelNames[static_cast<std::size_t>(kernel)];
}

// The kernel named `name` (exactly one of kernelNames); std::invalid_argument
// listing the valid names otherwise.
inline Kernel parseKernel(std::string_view name) {
  for (std::size_t i = 0; i < kernelNames.size(); ++i)
    if (kernelNames[i] == name) return static_cast<Kernel>(i);
  std::string message = "unknown kernel \"" + std::string(name) + "\"; valid kernels are";
  for (std::size_t i = 0; i < kernelNames.size(); ++i)
    message += (i == 0 ? " " : ", ") + std::string(kernelNames[i]);
  throw std::invalid_argument(message);
}

// Omega(t), eq. 57. Templated on the scalar so that tests can differentiate
// the very same formulas in long double; the double overloads below are what
// algorithms call.
template <std::floating_point Scalar>
Scalar kernelWeight(Kernel kernel, Scalar t) {
  if (kernel == Kernel::constant) return t <= Scalar(1) ? Scalar(1) : Scalar(0);
  if (!(t < Scalar(1))) return Scalar(0);
  switch (kernel) {
    case Kernel::gaussian: {
      const Scalar sigma = Scalar(gaussianKernelSigma);
      return std::exp(-t * t / (Scalar(2) * sigma * sigma));
    }
    case Kernel::biweight: {
      const Scalar a = Scalar(1) - t * t;
      return a * a;
    }
    case Kernel::wendland: {
      const Scalar a = Scalar(1) - t;
      return a * a * a * a * (Scalar(4) * t + Scalar(1));
    }
    case Kernel::bump: {
      const Scalar t2 = t * t;
      return std::exp(-t2 / (Scalar(1) - t2));
    }
    case Kernel::constant: break;
  }
  return Scalar(0);
}

// dOmega/dt.
template <std::floating_point Scalar>
Scalar kernelDerivative(Kernel kernel, Scalar t) {
  if (kernel == Kernel::constant || !(t < Scalar(1))) return Scalar(0);
  switch (kernel) {
    case Kernel::gaussian: {
      // -t / sigma^2 * Omega
      const Scalar sigma2 = Scalar(gaussianKernelSigma) * Scalar(gaussianKernelSigma);
      return -t / sigma2 * std::exp(-t * t / (Scalar(2) * sigma2));
    }
    case Kernel::biweight:  // -4 t (1 - t^2)
      return Scalar(-4) * t * (Scalar(1) - t * t);
    case Kernel::wendland: {  // -20 t (1 - t)^3
      const Scalar a = Scalar(1) - t;
      return Scalar(-20) * t * a * a * a;
    }
    case Kernel::bump: {
      // Omega = exp(g), g = -t^2/(1 - t^2), g' = -2 t / (1 - t^2)^2.
      const Scalar a = Scalar(1) - t * t;
      const Scalar omega = std::exp(-t * t / a);
      return omega == Scalar(0) ? Scalar(0) : Scalar(-2) * t / (a * a) * omega;
    }
    case Kernel::constant: break;
  }
  return Scalar(0);
}

// d^2 Omega / dt^2.
template <std::floating_point Scalar>
Scalar kernelSecondDerivative(Kernel kernel, Scalar t) {
  if (kernel == Kernel::constant || !(t < Scalar(1))) return Scalar(0);
  switch (kernel) {
    case Kernel::gaussian: {
      // (t^2 / sigma^4 - 1 / sigma^2) Omega
      const Scalar sigma2 = Scalar(gaussianKernelSigma) * Scalar(gaussianKernelSigma);
      return (t * t / (sigma2 * sigma2) - Scalar(1) / sigma2) *
             std::exp(-t * t / (Scalar(2) * sigma2));
    }
    case Kernel::biweight:  // 12 t^2 - 4
      return Scalar(12) * t * t - Scalar(4);
    case Kernel::wendland: {  // (1 - t)^2 (80 t - 20)
      const Scalar a = Scalar(1) - t;
      return a * a * (Scalar(80) * t - Scalar(20));
    }
    case Kernel::bump: {
      // Omega'' = (g'' + g'^2) Omega with g'' = -(2 + 6 t^2) / (1 - t^2)^3.
      const Scalar a = Scalar(1) - t * t;
      const Scalar omega = std::exp(-t * t / a);
      if (omega == Scalar(0)) return Scalar(0);
      const Scalar g1 = Scalar(-2) * t / (a * a);
      const Scalar g2 = -(Scalar(2) + Scalar(6) * t * t) / (a * a * a);
      return (g2 + g1 * g1) * omega;
    }
    case Kernel::constant: break;
  }
  return Scalar(0);
}

inline double kernelWeight(Kernel kernel, double t) { return kernelWeight<double>(kernel, t); }
inline double kernelDerivative(Kernel kernel, double t) {
  return kernelDerivative<double>(kernel, t);
}
inline double kernelSecondDerivative(Kernel kernel, double t) {
  return kernelSecondDerivative<double>(kernel, t);
}

}  // namespace pcflow
