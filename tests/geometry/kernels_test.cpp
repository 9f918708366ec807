// The kernels of survey eq. 57 / Fig. 6 against their closed forms, and every
// analytic derivative against central finite differences of the same
// formulas evaluated in long double.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/kernels.hpp"

using namespace pcflow;

namespace {

constexpr Kernel allKernels[] = {Kernel::constant, Kernel::gaussian, Kernel::biweight,
                                 Kernel::wendland, Kernel::bump};

}  // namespace

TEST_CASE("kernel values at 0, at 1 and beyond", "[kernels]") {
  for (Kernel kernel : allKernels) {
    INFO(kernelName(kernel));
    CHECK(kernelWeight(kernel, 0.0) == 1.0);
    CHECK(kernelWeight(kernel, 1.0) == (kernel == Kernel::constant ? 1.0 : 0.0));
    CHECK(kernelWeight(kernel, 1.0 + 1e-12) == 0.0);
    CHECK(kernelWeight(kernel, 3.0) == 0.0);
    CHECK(kernelWeight(kernel, std::nan("")) == 0.0);
    CHECK(kernelDerivative(kernel, 1.5) == 0.0);
    CHECK(kernelSecondDerivative(kernel, 1.5) == 0.0);
    CHECK(kernelDerivative(kernel, 0.0) == 0.0);  // every kernel is flat at the center
  }
}

TEST_CASE("kernel values at t = 1/2 match the closed forms", "[kernels]") {
  // Omega(1/2): constant 1; gaussian exp(-1/4 / (2 * 0.16)) = exp(-0.78125);
  // biweight (3/4)^2; wendland (1/2)^4 * 3; bump exp(-(1/4)/(3/4)) = exp(-1/3).
  CHECK(kernelWeight(Kernel::constant, 0.5) == 1.0);
  CHECK(kernelWeight(Kernel::gaussian, 0.5) == Approx(std::exp(-0.78125)).epsilon(1e-15));
  CHECK(kernelWeight(Kernel::biweight, 0.5) == 0.5625);
  CHECK(kernelWeight(Kernel::wendland, 0.5) == 0.1875);
  CHECK(kernelWeight(Kernel::bump, 0.5) == Approx(std::exp(-1.0 / 3.0)).epsilon(1e-15));
  // The bump is exp(1 - 1/(1 - t^2)) too (BLM22's form).
  for (double t : {0.1, 0.4, 0.7, 0.95})
    CHECK(kernelWeight(Kernel::bump, t) ==
          Approx(std::exp(1.0 - 1.0 / (1.0 - t * t))).epsilon(1e-13));
  // The documented truncation step of the Gaussian: Omega(1-) = exp(-1/(2 sigma^2)).
  CHECK(kernelWeight(Kernel::gaussian, std::nextafter(1.0, 0.0)) ==
        Approx(std::exp(-3.125)).epsilon(1e-12));
}

TEST_CASE("kernels are non-increasing on [0, 1], strictly for all but the constant", "[kernels]") {
  for (Kernel kernel : allKernels) {
    INFO(kernelName(kernel));
    double previous = kernelWeight(kernel, 0.0);
    for (int step = 1; step <= 1000; ++step) {
      const double t = step / 1000.0;
      const double value = kernelWeight(kernel, t);
      REQUIRE(value >= 0.0);
      REQUIRE(value <= 1.0);
      if (kernel == Kernel::constant) {
        REQUIRE(value == previous);
      } else {
        REQUIRE(value < previous);
        // <= : the bump underflows to 0 (and so its derivative) past t = 0.9993.
        REQUIRE(kernelDerivative(kernel, t - 0.0005) <= 0.0);
      }
      previous = value;
    }
  }
}

TEST_CASE("kernel derivatives equal central finite differences in long double", "[kernels]") {
  // Central differences of the long double formulas (eps = 1.1e-19):
  //   f'  ~ (f(t+h) - f(t-h)) / 2h,             error h^2 |f'''| / 6 + eps |f| / h
  //   f'' ~ (f(t+h) - 2 f(t) + f(t-h)) / h^2,   error h^2 |f''''| / 12 + 4 eps |f| / h^2
  // On [0.01, 0.99] (sympy): |f'| <= 2.2, |f''| <= 21, |f'''| <= 507 and
  // |f''''| <= 22605, all maxima the bump's (the fourth near t = 0.95).
  //   f'  with h = 1e-6: <= 8.5e-11 + 1.1e-13                      -> tolerance 1e-9
  //   f'' with h = 1e-5: <= 1.9e-7 + 4.4e-9                        -> tolerance 1e-6
  //   f'' as the difference of f' with h = 1e-6: <= 3.8e-9 + 5e-13 -> tolerance 1e-8
  // A wrong exponent or factor in any formula is an O(1) error at most t.
  for (Kernel kernel : allKernels) {
    INFO(kernelName(kernel));
    for (int step = 1; step <= 99; ++step) {
      const long double t = step / 100.0L;
      INFO("t = " << static_cast<double>(t));
      const long double h1 = 1e-6L;
      const long double fd1 =
          (kernelWeight(kernel, t + h1) - kernelWeight(kernel, t - h1)) / (2 * h1);
      const long double d1 = kernelDerivative(kernel, t);
      CHECK(std::abs(static_cast<double>(fd1 - d1)) <= 1e-9);

      const long double h2 = 1e-5L;
      const long double fd2 = (kernelWeight(kernel, t + h2) - 2 * kernelWeight(kernel, t) +
                               kernelWeight(kernel, t - h2)) /
                              (h2 * h2);
      const long double d2 = kernelSecondDerivative(kernel, t);
      CHECK(std::abs(static_cast<double>(fd2 - d2)) <= 1e-6);

      // The first derivative's own difference gives the second once more.
      const long double fd21 =
          (kernelDerivative(kernel, t + h1) - kernelDerivative(kernel, t - h1)) / (2 * h1);
      CHECK(std::abs(static_cast<double>(fd21 - d2)) <= 1e-8);
    }
  }
}

TEST_CASE("double kernels agree with the long double formulas", "[kernels]") {
  // Same inputs, so only double rounding differs: 1e-15 relative, except in
  // the bump near t = 1, where the rounding of 1 - t^2 (relative eps / (1 - t^2),
  // 1e-14 at t = 0.995) is multiplied by the exponent t^2 / (1 - t^2) <= 100
  // and the derivatives' factors 1 / (1 - t^2)^k: 1e-10 covers it. The margin
  // 1e-12 is for zero crossings (the Gaussian's Omega'' at t = sigma = 0.4).
  for (Kernel kernel : allKernels) {
    for (int step = 0; step <= 200; ++step) {
      const double t = step / 200.0;
      const long double tl = t;
      CHECK(kernelWeight(kernel, t) ==
            Approx(static_cast<double>(kernelWeight(kernel, tl))).epsilon(1e-10).margin(1e-12));
      CHECK(kernelDerivative(kernel, t) ==
            Approx(static_cast<double>(kernelDerivative(kernel, tl))).epsilon(1e-10).margin(1e-12));
      CHECK(kernelSecondDerivative(kernel, t) ==
            Approx(static_cast<double>(kernelSecondDerivative(kernel, tl)))
                .epsilon(1e-10)
                .margin(1e-12));
    }
  }
}

TEST_CASE("kernel names parse back, unknown names list the valid ones", "[kernels]") {
  REQUIRE(kernelNames.size() == std::size(allKernels));
  for (Kernel kernel : allKernels) CHECK(parseKernel(kernelName(kernel)) == kernel);
  CHECK(kernelName(Kernel::biweight) == "biweight");
  try {
    parseKernel("quartic");
    FAIL("an unknown kernel name was accepted");
  } catch (const std::invalid_argument& error) {
    CHECK(std::string(error.what()) ==
          "unknown kernel \"quartic\"; valid kernels are constant, gaussian, biweight, wendland, "
          "bump");
  }
  CHECK_THROWS_AS(parseKernel("Gaussian"), std::invalid_argument);
  CHECK_THROWS_AS(parseKernel(""), std::invalid_argument);
}
