// Colormaps, value ranges and the normal map of geometry/render/colormap.hpp,
// against matplotlib's viridis table, Moreland's published coolwarm table and
// numpy's percentile definition.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "pcflow/geometry/render/colormap.hpp"

using namespace pcflow;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

int channelDistance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// CIE L* of an sRGB colour (D65), to check that viridis brightens.
double lightness(Rgb c) {
  auto linear = [](int byte) {
    const double v = byte / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
  return y > 0.008856 ? 116 * std::cbrt(y) - 16 : 903.3 * y;
}

}  // namespace

TEST_CASE("viridis has matplotlib's end points and entries", "[render]") {
  CHECK(colormapColor(Colormap::viridis, 0) == Rgb{68, 1, 84});
  CHECK(colormapColor(Colormap::viridis, 1) == Rgb{253, 231, 37});
  // Entry 128 is (0.127568, 0.566949, 0.550556); entry 64 (0.229739, 0.322361, 0.545706),
  // #3b528b.
  CHECK(colormapColor(Colormap::viridis, 128.0 / 255) == Rgb{33, 145, 140});
  CHECK(colormapColor(Colormap::viridis, 64.0 / 255) == Rgb{59, 82, 139});
  // t outside [0, 1] clamps; NaN is the invalid colour.
  CHECK(colormapColor(Colormap::viridis, -3) == Rgb{68, 1, 84});
  CHECK(colormapColor(Colormap::viridis, 7) == Rgb{253, 231, 37});
  CHECK(colormapColor(Colormap::viridis, kNan) == kInvalidValueColor);
  // Lightness increases: L* rises about 0.25 per entry, so 8 entries apart
  // (2 units) it is well clear of 8-bit rounding (under 0.5 unit).
  for (int k = 1; k <= 32; ++k)
    CHECK(lightness(colormapColor(Colormap::viridis, k / 32.0)) >
          lightness(colormapColor(Colormap::viridis, (k - 1) / 32.0)));
}

TEST_CASE("coolwarm follows Moreland's table through grey 221 at the middle", "[render]") {
  CHECK(colormapColor(Colormap::coolwarm, 0) == Rgb{59, 76, 192});
  CHECK(colormapColor(Colormap::coolwarm, 0.5) == Rgb{221, 221, 221});
  CHECK(colormapColor(Colormap::coolwarm, 1) == Rgb{180, 4, 38});
  // Moreland (2009), the 33-entry table of the paper's cool-to-warm map.
  const Rgb table[33] = {{59, 76, 192},   {68, 90, 204},   {77, 104, 215},  {87, 117, 225},  {98, 130, 234},
                         {108, 142, 241}, {119, 154, 247}, {130, 165, 251}, {141, 176, 254}, {152, 185, 255},
                         {163, 194, 255}, {174, 201, 253}, {184, 208, 249}, {194, 213, 244}, {204, 217, 238},
                         {213, 219, 230}, {221, 221, 221}, {229, 216, 209}, {236, 211, 197}, {241, 204, 185},
                         {245, 196, 173}, {247, 187, 160}, {247, 177, 148}, {247, 166, 135}, {244, 154, 123},
                         {241, 141, 111}, {236, 127, 99},  {229, 112, 88},  {222, 96, 77},   {213, 80, 66},
                         {203, 62, 56},   {192, 40, 47},   {180, 4, 38}};
  // The table is rounded to bytes; our matrix inverse and rounding may land
  // on the other side of a half: 1 step.
  for (int k = 0; k <= 32; ++k) {
    INFO("t = " << k << "/32");
    CHECK(channelDistance(colormapColor(Colormap::coolwarm, k / 32.0), table[k]) <= 1);
  }
}

TEST_CASE("gray is round(255 t)", "[render]") {
  CHECK(colormapColor(Colormap::gray, 0) == Rgb{0, 0, 0});
  CHECK(colormapColor(Colormap::gray, 1) == Rgb{255, 255, 255});
  CHECK(colormapColor(Colormap::gray, 0.2) == Rgb{51, 51, 51});
  CHECK(colormapColor(Colormap::gray, 0.5) == Rgb{128, 128, 128});  // 127.5 rounds up
  CHECK(colormapColor(Colormap::gray, 0.3) == Rgb{77, 77, 77});     // 76.5
}

TEST_CASE("colormap names parse back, case-insensitively", "[render]") {
  REQUIRE(colormapNames().size() == 3);
  for (const std::string_view name : colormapNames()) CHECK(colormapName(parseColormap(name)) == name);
  CHECK(parseColormap("Viridis") == Colormap::viridis);
  CHECK(parseColormap("COOLWARM") == Colormap::coolwarm);
  CHECK(colormapName(Colormap::gray) == "gray");
  CHECK_THROWS_WITH(parseColormap("jet"), Catch::Matchers::Contains("viridis, coolwarm or gray"));
}

TEST_CASE("robustRange interpolates percentiles as numpy does", "[render]") {
  // 0, 1, ..., 100 shuffled: the p-th percentile is p.
  std::vector<double> values(101);
  std::iota(values.begin(), values.end(), 0.0);
  std::shuffle(values.begin(), values.end(), std::mt19937(7));
  CHECK(robustRange(values) == ValueRange{1, 99});
  CHECK(robustRange(values, 0, 100) == ValueRange{0, 100});
  CHECK(robustRange(values, 12.5, 50) == ValueRange{12.5, 50});

  // np.percentile(range(10), [25, 90]) = [2.25, 8.1]: ranks 2.25 and 8.1.
  std::vector<double> ten = {9, 3, 0, 7, 1, 8, 2, 6, 4, 5};
  const ValueRange r = robustRange(ten, 25, 90);
  CHECK(r.lo == Approx(2.25).epsilon(1e-15));
  CHECK(r.hi == Approx(8.1).epsilon(1e-15));

  // Non-finite values are left out: the same as without them.
  std::vector<double> withBad = ten;
  withBad.insert(withBad.begin() + 3, {kNan, kInf, -kInf});
  CHECK(robustRange(withBad, 25, 90) == r);
}

TEST_CASE("robustRange widens a single value and defaults to 0..1", "[render]") {
  const std::vector<double> fives(20, 5.0);
  CHECK(robustRange(fives) == ValueRange{4.5, 5.5});
  const std::vector<double> negative = {-2, -2};
  CHECK(robustRange(negative) == ValueRange{-2.2, -1.8});
  const std::vector<double> zeros(3, 0.0);
  CHECK(robustRange(zeros) == ValueRange{-1, 1});
  CHECK(robustRange({}) == ValueRange{0, 1});
  const std::vector<double> bad = {kNan, kInf};
  CHECK(robustRange(bad) == ValueRange{0, 1});
  CHECK_THROWS_AS(robustRange(fives, 60, 40), std::invalid_argument);
  CHECK_THROWS_AS(robustRange(fives, -1, 40), std::invalid_argument);
  CHECK_THROWS_AS(robustRange(fives, 1, 101), std::invalid_argument);
}

TEST_CASE("symmetricRange centres the range on zero", "[render]") {
  CHECK(symmetricRange({-2, 5}) == ValueRange{-5, 5});
  CHECK(symmetricRange({-7, 3}) == ValueRange{-7, 7});
  CHECK(symmetricRange({1, 2}) == ValueRange{-2, 2});
}

TEST_CASE("colorize maps a range linearly, clamps and counts invalid values", "[render]") {
  const std::vector<double> values = {0, 2, 5, 10, -4, 12, kNan, kInf};
  const Colorized c = colorize(values, {.colormap = Colormap::gray, .range = ValueRange{0, 10}});
  CHECK(c.range == ValueRange{0, 10});
  REQUIRE(c.colors.size() == values.size());
  CHECK(c.colors[0] == Rgb{0, 0, 0});
  CHECK(c.colors[1] == Rgb{51, 51, 51});
  CHECK(c.colors[2] == Rgb{128, 128, 128});
  CHECK(c.colors[3] == Rgb{255, 255, 255});
  CHECK(c.colors[4] == Rgb{0, 0, 0});
  CHECK(c.colors[5] == Rgb{255, 255, 255});
  CHECK(c.colors[6] == kInvalidValueColor);
  CHECK(c.colors[7] == kInvalidValueColor);
  CHECK(c.invalidCount == 2);

  // lo > hi reverses the map.
  const Colorized reversed = colorize(values, {.colormap = Colormap::gray, .range = ValueRange{10, 0}});
  CHECK(reversed.colors[0] == Rgb{255, 255, 255});
  CHECK(reversed.colors[1] == Rgb{204, 204, 204});
  // A custom invalid colour.
  const Colorized custom = colorize(values, {.range = ValueRange{0, 1}, .invalidColor = {1, 2, 3}});
  CHECK(custom.colors[6] == Rgb{1, 2, 3});
}

TEST_CASE("colorize with lo == hi puts values below, at and above at t = 0, 0.5, 1", "[render]") {
  const std::vector<double> values = {1, 2, 3};
  const Colorized c = colorize(values, {.colormap = Colormap::gray, .range = ValueRange{2, 2}});
  CHECK(c.colors[0] == Rgb{0, 0, 0});
  CHECK(c.colors[1] == Rgb{128, 128, 128});
  CHECK(c.colors[2] == Rgb{255, 255, 255});
  CHECK_THROWS_AS(colorize(values, {.range = ValueRange{0, kInf}}), std::invalid_argument);
  CHECK_THROWS_AS(colorize(values, {.range = ValueRange{kNan, 1}}), std::invalid_argument);
}

TEST_CASE("colorize defaults to the robust range, made symmetric on request", "[render]") {
  std::vector<double> values(101);
  std::iota(values.begin(), values.end(), -30.0);  // -30 .. 70
  const Colorized robust = colorize(values, {.colormap = Colormap::coolwarm});
  CHECK(robust.range == ValueRange{-29, 69});
  CHECK(robust.invalidCount == 0);
  const Colorized symmetric = colorize(values, {.colormap = Colormap::coolwarm, .symmetric = true});
  CHECK(symmetric.range == ValueRange{-69, 69});
  // 0 sits at the middle of a symmetric diverging map.
  CHECK(symmetric.colors[30] == Rgb{221, 221, 221});
}

TEST_CASE("normalColors maps each component by n/2 + 1/2", "[render]") {
  const std::vector<Vec3> normals = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, Vec3(1, 1, 1).normalized(),
                                     {kNan, 0, 0}, {0, kInf, 0}};
  const std::vector<Rgb> colors = normalColors(normals);
  REQUIRE(colors.size() == normals.size());
  CHECK(colors[0] == Rgb{255, 128, 128});  // 127.5 rounds up
  CHECK(colors[1] == Rgb{128, 0, 128});
  CHECK(colors[2] == Rgb{128, 128, 255});
  // (1/√3 / 2 + 1/2) 255 = 201.1
  CHECK(colors[3] == Rgb{201, 201, 201});
  CHECK(colors[4] == kInvalidValueColor);
  CHECK(colors[5] == kInvalidValueColor);
}
