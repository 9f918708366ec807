// Counter-based random numbers: the numbers point i sees depend only on
// (seed, i), so a parallel loop gives bit-identical results at any thread
// count and in any scheduling order.
//
//   parallelFor(n, [&](std::size_t i) {
//     Random rng(seed, i);               // point i's own stream
//     out[i] = p[i] + sigma * Vec3(rng.normal(), rng.normal(), rng.normal());
//   });
//
// The integer sequence is fixed by this file alone (SplitMix64 seeding of
// xoshiro256**, both specified below), so it is the same on every platform
// and compiler. uniform() and bernoulli() are exact functions of it; normal()
// also goes through std::log, std::sqrt, std::cos and std::sin, so its last
// bit can differ between C libraries (not between runs, threads or
// machines sharing one libm).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

namespace pcflow {

// SplitMix64 finaliser (Steele, Lea & Flood 2014; constants of Stafford's
// variant 13): a bijection of 64-bit words with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One SplitMix64 step: advances `state` by the golden gamma and returns the
// mixed word. splitMix64 from state 0 first returns 0xE220A8397B1DCDAF.
constexpr std::uint64_t splitMix64(std::uint64_t& state) noexcept {
  state += 0x9E3779B97F4A7C15ULL;
  return mix64(state);
}

// A seed for one purpose derived from a user's seed. Two random algorithms
// run on the same cloud with the same user seed (sample a shape with seed 0,
// then add noise with seed 0) would otherwise give point i the same stream
// twice, and the noise would be a function of where the point was sampled.
// The sampler (sampleShape) uses the user's seed as is; every later consumer
// derives its own with a fixed purpose tag.
constexpr std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t purpose) noexcept {
  return mix64(seed ^ mix64(purpose + 0x9E3779B97F4A7C15ULL));
}

class Random {
 public:
  // Stream `stream` (typically the point index) of generator `seed`:
  // x = splitMix64(seed) XOR stream, then the four xoshiro words are the next
  // four SplitMix64 outputs from x. For one seed, distinct streams start from
  // distinct states (mix64 is a bijection), and the state is never all zero.
  Random(std::uint64_t seed, std::uint64_t stream) noexcept {
    std::uint64_t x = splitMix64(seed) ^ stream;
    for (auto& word : state_) word = splitMix64(x);
  }

  // xoshiro256** 1.0 (Blackman & Vigna 2018, "Scrambled linear pseudorandom
  // number generators"): next 64 random bits.
  std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits times 2^-53, so every value is a
  // multiple of 2^-53 and the largest is 1 - 2^-53.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform in [a, b) (up to rounding of a + (b - a) u).
  double uniform(double a, double b) noexcept { return a + (b - a) * uniform(); }

  // Standard normal deviate by the Box–Muller transform (Box & Muller 1958):
  // z0 = sqrt(-2 ln u1) cos(2 pi u2), z1 = sqrt(-2 ln u1) sin(2 pi u2) are
  // independent N(0, 1) for independent uniforms u1 in (0, 1], u2 in [0, 1).
  // z1 is kept for the next call. Written here rather than
  // std::normal_distribution, whose algorithm is implementation-defined.
  double normal() noexcept {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log never sees 0
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 6.283185307179586 * u2;  // 2 pi u2
    spare_ = radius * std::sin(angle);
    hasSpare_ = true;
    return radius * std::cos(angle);
  }

  // Normal deviate with the given mean and standard deviation.
  double normal(double mean, double sigma) noexcept { return mean + sigma * normal(); }

  // True with probability p: uniform() < p, so p <= 0 is never and p >= 1
  // always true.
  bool bernoulli(double p) noexcept { return uniform() < p; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }

  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0;
  bool hasSpare_ = false;
};

}  // namespace pcflow
