#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "pcflow/geometry/random.hpp"

using pcflow::Random;

namespace {

constexpr std::size_t kDraws = 1000000;

// |estimate - expected| <= 5 standard errors: a false alarm has probability
// about 6e-7 per check for an (asymptotically) normal estimator.
void checkWithinFiveStandardErrors(double estimate, double expected, double standardError) {
  INFO("estimate " << estimate << ", expected " << expected << ", standard error "
                   << standardError);
  CHECK(std::abs(estimate - expected) <= 5 * standardError);
}

}  // namespace

TEST_CASE("Random matches the spec in random.hpp bit for bit", "[random]") {
  // Published reference: SplitMix64 started from 0 first returns 0xE220A8397B1DCDAF.
  std::uint64_t state = 0;
  CHECK(pcflow::splitMix64(state) == 0xE220A8397B1DCDAFULL);
  static_assert(pcflow::mix64(0) == 0, "mix64 is a xor-shift-multiply bijection fixing 0");

  // The expected words come from an independent transcription of the spec
  // (x = splitMix64(seed) ^ stream, four SplitMix64 words from x, then
  // xoshiro256** 1.0) in Python big integers; that transcription reproduces
  // the reference xoshiro256** outputs 11520, 0, 1509978240 for the state
  // {1, 2, 3, 4}. Integer arithmetic only, so these hold on every platform.
  Random zero(0, 0);
  CHECK(zero.next() == 0xfb5405f7bd79c540ULL);
  CHECK(zero.next() == 0x780c98e26cea5883ULL);
  CHECK(zero.next() == 0x2a146e0980febc66ULL);
  Random other(42, 7);
  CHECK(other.next() == 0x4150452ab869a892ULL);
  CHECK(other.next() == 0x63980fc0383ce41bULL);
  CHECK(other.next() == 0x6276ee9c4552e56dULL);

  // uniform() is the top 53 bits of the next word times 2^-53, exactly.
  Random uniformSource(42, 7);
  CHECK(uniformSource.uniform() == static_cast<double>(0x4150452ab869a892ULL >> 11) * 0x1.0p-53);
}

TEST_CASE("Random is reproducible and streams differ", "[random]") {
  Random a(123, 456), b(123, 456);
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(a.next() == b.next());
    REQUIRE(a.uniform() == b.uniform());
    REQUIRE(a.normal() == b.normal());  // includes the cached Box–Muller spare
  }

  // First words of 10^4 consecutive streams of one seed, and of stream 0 of
  // 10^4 consecutive seeds: a collision among random 64-bit words has
  // probability ~ n^2 / 2^65 ≈ 3e-12, so any repeat is a seeding bug.
  std::set<std::uint64_t> byStream, bySeed;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    byStream.insert(Random(7, i).next());
    bySeed.insert(Random(i, 0).next());
  }
  CHECK(byStream.size() == 10000);
  CHECK(bySeed.size() == 10000);
  CHECK(Random(1, 0).next() != Random(0, 1).next());

  CHECK(pcflow::deriveSeed(0, 1) != 0);
  CHECK(pcflow::deriveSeed(0, 1) != pcflow::deriveSeed(0, 2));
  CHECK(pcflow::deriveSeed(0, 1) != pcflow::deriveSeed(1, 1));
}

TEST_CASE("Random::uniform has the moments of U(0, 1)", "[random]") {
  // U[0,1): mean 1/2, variance 1/12, and Var((u - 1/2)^2) = 1/80 - 1/144 = 1/180.
  // With N = 10^6 draws the standard errors are sqrt(1/12 / N) for the mean
  // and sqrt(1/180 / N) for the mean of (u - 1/2)^2.
  const double n = static_cast<double>(kDraws);
  Random rng(2024, 0);
  double sum = 0, sumSquares = 0;
  bool inRange = true;
  for (std::size_t i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    inRange = inRange && u >= 0 && u < 1;
    sum += u;
    sumSquares += (u - 0.5) * (u - 0.5);
  }
  CHECK(inRange);
  checkWithinFiveStandardErrors(sum / n, 0.5, std::sqrt(1.0 / 12 / n));
  checkWithinFiveStandardErrors(sumSquares / n, 1.0 / 12, std::sqrt(1.0 / 180 / n));

  // uniform(a, b) = a + (b - a) u: mean (a + b)/2, standard error (b - a) sqrt(1/12 / N).
  Random ranged(2024, 1);
  double rangedSum = 0;
  bool rangedInRange = true;
  for (std::size_t i = 0; i < kDraws; ++i) {
    const double x = ranged.uniform(-3, 5);
    rangedInRange = rangedInRange && x >= -3 && x < 5;
    rangedSum += x;
  }
  CHECK(rangedInRange);
  checkWithinFiveStandardErrors(rangedSum / n, 1.0, 8 * std::sqrt(1.0 / 12 / n));
}

TEST_CASE("first draws of consecutive streams are uniform and uncorrelated", "[random]") {
  // The way parallel loops use Random: point i takes the first uniform of
  // stream i. Across N = 10^6 streams: mean 1/2 (SE sqrt(1/12/N)), variance
  // 1/12 (SE sqrt(1/180/N)), and the lag-1 product (u_i - 1/2)(u_{i+1} - 1/2)
  // has mean 0 and, for independent streams, standard deviation 1/12 (SE 1/12/sqrt(N)).
  const double n = static_cast<double>(kDraws);
  double sum = 0, sumSquares = 0, sumLag = 0, previous = Random(99, 0).uniform() - 0.5;
  for (std::uint64_t i = 1; i <= kDraws; ++i) {
    const double centred = Random(99, i).uniform() - 0.5;
    sum += centred;
    sumSquares += centred * centred;
    sumLag += centred * previous;
    previous = centred;
  }
  checkWithinFiveStandardErrors(sum / n, 0.0, std::sqrt(1.0 / 12 / n));
  checkWithinFiveStandardErrors(sumSquares / n, 1.0 / 12, std::sqrt(1.0 / 180 / n));
  checkWithinFiveStandardErrors(sumLag / n, 0.0, 1.0 / 12 / std::sqrt(n));
}

TEST_CASE("Random::normal has the moments of N(0, 1)", "[random]") {
  // N(0,1): E z = 0 (SE 1/sqrt(N)), E z^2 = 1 (Var z^2 = 2: SE sqrt(2/N)),
  // E z^4 = 3 (Var z^4 = E z^8 - 9 = 105 - 9 = 96: SE sqrt(96/N)); the
  // fourth moment catches a wrong Box–Muller radius that keeps the variance.
  const double n = static_cast<double>(kDraws);
  Random rng(31337, 5);
  double sum = 0, sumSquares = 0, sumFourth = 0;
  for (std::size_t i = 0; i < kDraws; ++i) {
    const double z = rng.normal();
    sum += z;
    sumSquares += z * z;
    sumFourth += z * z * z * z;
  }
  checkWithinFiveStandardErrors(sum / n, 0.0, std::sqrt(1.0 / n));
  checkWithinFiveStandardErrors(sumSquares / n, 1.0, std::sqrt(2.0 / n));
  checkWithinFiveStandardErrors(sumFourth / n, 3.0, std::sqrt(96.0 / n));

  // Both halves of each Box–Muller pair are used: the product of the two
  // has mean 0 and variance 1 when they are independent (SE 1/sqrt(N/2)).
  Random pairs(31337, 6);
  double sumProducts = 0;
  for (std::size_t i = 0; i < kDraws / 2; ++i) {
    const double first = pairs.normal();
    sumProducts += first * pairs.normal();
  }
  checkWithinFiveStandardErrors(sumProducts / (n / 2), 0.0, std::sqrt(2.0 / n));

  Random shifted(31337, 7);
  double shiftedSum = 0;
  for (std::size_t i = 0; i < kDraws; ++i) shiftedSum += shifted.normal(10, 0.5);
  checkWithinFiveStandardErrors(shiftedSum / n, 10.0, 0.5 / std::sqrt(n));
}

TEST_CASE("Random::bernoulli has the success probability p", "[random]") {
  // Binomial fraction: standard error sqrt(p (1 - p) / N).
  const double n = static_cast<double>(kDraws), p = 0.3;
  Random rng(5, 5);
  std::size_t successes = 0;
  for (std::size_t i = 0; i < kDraws; ++i)
    if (rng.bernoulli(p)) ++successes;
  checkWithinFiveStandardErrors(static_cast<double>(successes) / n, p, std::sqrt(p * (1 - p) / n));

  // uniform() < p: exactly never for p = 0 and always for p = 1.
  Random edges(5, 6);
  bool neverAtZero = true, alwaysAtOne = true;
  for (int i = 0; i < 100000; ++i) {
    neverAtZero = neverAtZero && !edges.bernoulli(0);
    alwaysAtOne = alwaysAtOne && edges.bernoulli(1);
  }
  CHECK(neverAtZero);
  CHECK(alwaysAtOne);
}
