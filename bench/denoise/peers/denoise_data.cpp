// The peers' self-check data tool (no library beyond the standard one): noisy
// clouds on surfaces with an exact distance, and the RMS distance to them.
//
//   denoise_data plane  OUT.bin --n N --noise SIGMA [--seed S]
//       N points uniform on the square [-1,1]^2 of the plane z = 0
//   denoise_data sphere OUT.bin --n N --noise SIGMA [--seed S]
//       N points uniform on the unit sphere
//   denoise_data score plane|sphere INPUT.bin OUTPUT.bin [NORMALS.bin]
//       {"rms_before","rms_after","max_displacement","normal_rms_deg"}: the
//       RMS distances of INPUT and OUTPUT to the true surface (|z|, or
//       | |p| - 1 |), the largest |OUTPUT_i - INPUT_i|
//       (small only when the rows kept their order), and the RMS angle between
//       row i's normal and the true normal at OUTPUT_i, sign ignored (rows
//       with a zero normal, i.e. dropped, are left out)
//
// Noise is isotropic: N(0, SIGMA^2) added to each coordinate. The generators
// print {"shape","n","noise","seed","spacing","rms"}, where spacing is
// sqrt(area / n), the side of the square each point has on the surface.
// Same seed, same bytes (own uniform and Box-Muller on std::mt19937_64, whose
// output the standard fixes).
#include <algorithm>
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

denoise::Vec3 plane_normal(const denoise::Vec3&) { return {0, 0, 1}; }
denoise::Vec3 sphere_normal(const denoise::Vec3& p) {
  const double len = std::hypot(p[0], p[1], p[2]);
  return {p[0] / len, p[1] / len, p[2] / len};
}

double rms(const std::vector<denoise::Vec3>& pts, double (*distance)(const denoise::Vec3&)) {
  double sum = 0;
  for (const auto& p : pts) sum += distance(p) * distance(p);
  return std::sqrt(sum / static_cast<double>(pts.size()));
}

[[noreturn]] void usage_fail(const std::string& msg) {
  std::cerr << "usage: denoise_data plane|sphere OUT.bin --n N --noise SIGMA [--seed S]\n"
               "       denoise_data score plane|sphere INPUT.bin OUTPUT.bin [NORMALS.bin]\n";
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

int score(const std::string& shape, int argc, char** argv) {
  if (argc != 5 && argc != 6) usage_fail("score expects plane|sphere INPUT.bin OUTPUT.bin [NORMALS.bin]");
  const auto distance = shape == "plane" ? plane_distance : sphere_distance;
  const auto true_normal = shape == "plane" ? plane_normal : sphere_normal;
  const auto input = harness::read_bin(argv[3]);
  const auto output = harness::read_bin(argv[4]);
  if (output.size() != input.size()) usage_fail("OUTPUT.bin has another row count than INPUT.bin");
  double max_displacement = 0;
  for (std::size_t i = 0; i < input.size(); ++i)
    max_displacement = std::max(max_displacement, std::hypot(output[i][0] - input[i][0], output[i][1] - input[i][1],
                                                             output[i][2] - input[i][2]));
  std::cout.precision(9);
  std::cout << "{\"rms_before\":" << rms(input, distance) << ",\"rms_after\":" << rms(output, distance)
            << ",\"max_displacement\":" << max_displacement;
  if (argc == 6) {
    const auto normals = harness::read_bin(argv[5]);
    if (normals.size() != input.size()) usage_fail("NORMALS.bin has another row count than INPUT.bin");
    double sum = 0;
    std::size_t counted = 0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const auto& v = normals[i];
      const double len = std::hypot(v[0], v[1], v[2]);
      if (len == 0) continue;
      const auto t = true_normal(output[i]);
      const double c = std::min(1.0, std::abs(v[0] * t[0] + v[1] * t[1] + v[2] * t[2]) / len);
      const double angle = std::acos(c) * 180.0 / pi;
      sum += angle * angle;
      ++counted;
    }
    std::cout << ",\"normal_rms_deg\":" << (counted ? std::sqrt(sum / static_cast<double>(counted)) : 0.0);
  }
  std::cout << "}" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage_fail("expected plane, sphere or score");
  const std::string cmd = argv[1];
  if (cmd == "plane" || cmd == "sphere") return generate(cmd, argc, argv);
  if (cmd != "score") usage_fail("unknown command '" + cmd + "'");
  if (argc < 3) usage_fail("score expects plane|sphere");
  const std::string shape = argv[2];
  if (shape != "plane" && shape != "sphere") usage_fail("unknown shape '" + shape + "'");
  return score(shape, argc, argv);
}
