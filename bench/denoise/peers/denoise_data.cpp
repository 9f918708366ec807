// The peers' self-check data tool (no library beyond the standard one): noisy
// clouds on surfaces with an exact distance, and the RMS distance to them.
//
//   denoise_data plane  OUT.bin --n N --noise SIGMA [--seed S]
//       N points uniform on the square [-1,1]^2 of the plane z = 0
//   denoise_data sphere OUT.bin --n N --noise SIGMA [--seed S]
//       N points uniform on the unit sphere
//   denoise_data rms plane|sphere POINTS.bin
//       RMS distance to the true surface: |z|, or | |p| - 1 |
//
// Noise is isotropic: N(0, SIGMA^2) added to each coordinate. The generators
// print {"shape","n","noise","seed","spacing","rms"}, where spacing is
// sqrt(area / n), the side of the square each point has on the surface.
// Same seed, same bytes (own uniform and Box-Muller on std::mt19937_64, whose
// output the standard fixes).
#include <cmath>
#include <cstdint>
#include <random>

#include "denoise_harness.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller, one value per call
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

double plane_distance(const denoise::Vec3& p) { return std::abs(p[2]); }
double sphere_distance(const denoise::Vec3& p) { return std::abs(std::hypot(p[0], p[1], p[2]) - 1.0); }

double rms(const std::vector<denoise::Vec3>& pts, double (*distance)(const denoise::Vec3&)) {
  double sum = 0;
  for (const auto& p : pts) sum += distance(p) * distance(p);
  return std::sqrt(sum / static_cast<double>(pts.size()));
}

[[noreturn]] void usage_fail(const std::string& msg) {
  std::cerr << "usage: denoise_data plane|sphere OUT.bin --n N --noise SIGMA [--seed S]\n"
               "       denoise_data rms plane|sphere POINTS.bin\n";
  harness::fail(msg);
}

double non_negative(const std::string& flag, const std::string& value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used != value.size() || !std::isfinite(v) || v < 0) throw std::invalid_argument(value);
    return v;
  } catch (const std::exception&) {
    harness::fail(flag + " expects a finite number >= 0, got '" + value + "'");
  }
}

int generate(const std::string& shape, int argc, char** argv) {
  if (argc < 3) usage_fail("expected OUT.bin");
  const std::string out = argv[2];
  long n = -1;
  double noise = -1;
  std::uint64_t seed = 1;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage_fail(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--n") n = harness::parse_positive(a, v);
    else if (a == "--noise") noise = non_negative(a, v);
    else if (a == "--seed") seed = static_cast<std::uint64_t>(harness::parse_positive(a, v));
    else usage_fail("unknown option " + a);
  }
  if (n < 0 || noise < 0) usage_fail("--n and --noise are required");

  Rng rng(seed);
  std::vector<denoise::Vec3> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) {
    if (shape == "plane") {
      p = {2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 0};
    } else {  // uniform on the sphere: a normalised Gaussian vector
      double len = 0;
      do {
        p = {rng.normal(), rng.normal(), rng.normal()};
        len = std::hypot(p[0], p[1], p[2]);
      } while (len < 1e-12);
      for (double& c : p) c /= len;
    }
    for (double& c : p) c += noise * rng.normal();
  }
  denoise::write_bin_atomic(out, pts);
  const double area = shape == "plane" ? 4.0 : 4.0 * pi;
  std::cout.precision(17);
  std::cout << "{\"shape\":\"" << shape << "\",\"n\":" << n << ",\"noise\":" << noise << ",\"seed\":" << seed
            << ",\"spacing\":" << std::sqrt(area / static_cast<double>(n))
            << ",\"rms\":" << rms(pts, shape == "plane" ? plane_distance : sphere_distance) << "}" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage_fail("expected plane, sphere or rms");
  const std::string cmd = argv[1];
  if (cmd == "plane" || cmd == "sphere") return generate(cmd, argc, argv);
  if (cmd != "rms") usage_fail("unknown command '" + cmd + "'");
  if (argc != 4) usage_fail("rms expects plane|sphere POINTS.bin");
  const std::string shape = argv[2];
  if (shape != "plane" && shape != "sphere") usage_fail("unknown shape '" + shape + "'");
  const auto pts = harness::read_bin(argv[3]);
  std::cout.precision(9);
  std::cout << rms(pts, shape == "plane" ? plane_distance : sphere_distance) << std::endl;
  return 0;
}
