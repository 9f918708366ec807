// viewerHtml: the page is self-contained and deterministic, keeps the point
// budget, embeds positions centred, escapes names; then the page itself in
// headless Chromium: ready with a drawn first frame, or an error without WebGL.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "pcflow/geometry/io/png.hpp"
#include "pcflow/runtime/base64.hpp"
#include "pcflow/runtime/html_viewer.hpp"
#include "support/browser.hpp"
#include "support/files.hpp"

using namespace pcflow;

namespace {

// The page's embedded data block, parsed.
nlohmann::json pageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"pcflow-data\">";
  const std::size_t begin = html.find(open);
  REQUIRE(begin != std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  REQUIRE(end != std::string::npos);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

std::vector<float> decodeFloats(const std::string& base64) {
  const std::string bytes = base64Decode(base64);
  REQUIRE(bytes.size() % 4 == 0);
  std::vector<float> values;
  for (std::size_t i = 0; i < bytes.size(); i += 4) {
    std::uint32_t word = 0;
    for (std::size_t b = 0; b < 4; ++b) word |= std::uint32_t{static_cast<unsigned char>(bytes[i + b])} << (8 * b);
    values.push_back(std::bit_cast<float>(word));
  }
  return values;
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// A torus, R = 1, r = 0.35, on a u x v grid of parameters, with its angle
// around the axis as a scalar column.
ViewerLayer torus(std::size_t n) {
  ViewerLayer layer{.name = "torus"};
  ViewerColumn angle{.name = "angle"};
  const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = 2 * std::numbers::pi * static_cast<double>(i / side) / static_cast<double>(n / side + 1);
    const double v = 2 * std::numbers::pi * static_cast<double>(i % side) / static_cast<double>(side);
    layer.positions.emplace_back((1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u),
                                 0.35 * std::sin(v));
    angle.values.push_back(u);
  }
  layer.columns.push_back(std::move(angle));
  return layer;
}

// A wavy sheet of (side + 1)^2 vertices and 2 side^2 triangles over
// [x0, x0 + 1] x [-0.5, 0.5], with its height as a column.
ViewerLayer sheet(std::size_t side, double x0) {
  ViewerLayer layer{.name = "sheet"};
  ViewerColumn height{.name = "height"};
  for (std::size_t j = 0; j <= side; ++j)
    for (std::size_t i = 0; i <= side; ++i) {
      const double x = static_cast<double>(i) / static_cast<double>(side), y = static_cast<double>(j) / static_cast<double>(side);
      const double z = 0.15 * std::sin(6 * x) * std::cos(5 * y);
      layer.positions.emplace_back(x0 + x, y - 0.5, z);
      height.values.push_back(z);
    }
  const auto vertex = [&](std::size_t i, std::size_t j) { return static_cast<Index>(j * (side + 1) + i); };
  for (std::size_t j = 0; j < side; ++j)
    for (std::size_t i = 0; i < side; ++i) {
      layer.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      layer.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  layer.columns.push_back(std::move(height));
  return layer;
}

}  // namespace

TEST_CASE("viewerHtml: the page is self-contained and embeds runtime/viewer verbatim", "[viewer]") {
  const std::string html = viewerHtml({torus(2000), sheet(8, 1.5)});
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("<script src") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  CHECK(html.find("{{") == std::string::npos);  // every placeholder filled
  // Exactly the two inline scripts: the data block and the viewer.
  CHECK(occurrences(html, "<script") == 2);
  CHECK(occurrences(html, "</script") == 2);
  for (const char* asset : {"viewer.js", "viewer.css"}) {
    const std::string source = test::readFile(std::filesystem::path(PCFLOW_SOURCE_DIR) / "runtime/viewer" / asset);
    INFO(asset);
    REQUIRE(!source.empty());
    CHECK(html.find(source) != std::string::npos);
  }
  CHECK(html.find("<div id=\"pcflow-status\" data-state=\"loading\"") != std::string::npos);
}

TEST_CASE("viewerHtml: the same input gives the same bytes", "[viewer]") {
  const std::vector<ViewerLayer> layers = {torus(5000), sheet(10, 1.5)};
  const ViewerOptions options{.pointBudget = 3000, .title = "twice"};
  const std::string first = viewerHtml(layers, options);
  CHECK(viewerHtml(layers, options) == first);
  CHECK(viewerHtml(layers, {.pointBudget = 3001, .title = "twice"}) != first);
}

TEST_CASE("strideSample: exactly `keep` increasing indices, one per stride, not all at the same offset", "[viewer]") {
  CHECK(strideSample(5, 10) == std::vector<std::size_t>{0, 1, 2, 3, 4});
  CHECK(strideSample(5, 0).empty());
  for (const auto& [count, keep] : std::vector<std::pair<std::size_t, std::size_t>>{{1000, 100}, {1000, 999}, {10007, 313}, {10, 1}}) {
    INFO(count << " " << keep);
    const std::vector<std::size_t> indices = strideSample(count, keep);
    REQUIRE(indices.size() == keep);
    CHECK(std::is_sorted(indices.begin(), indices.end()));
    CHECK(std::adjacent_find(indices.begin(), indices.end()) == indices.end());
    CHECK(indices.back() < count);
    for (std::size_t j = 0; j < keep; ++j) {  // stride j: [floor(j count / keep), floor((j + 1) count / keep))
      CHECK(indices[j] >= j * count / keep);
      CHECK(indices[j] < (j + 1) * count / keep);
    }
    CHECK(strideSample(count, keep) == indices);
  }
  // Offsets within strides of 10 vary (a fixed offset would alias with scan lines of 10).
  std::set<std::size_t> offsets;
  for (const std::size_t i : strideSample(1000, 100)) offsets.insert(i % 10);
  CHECK(offsets.size() >= 8);
  // No overflow where j * count exceeds 64 bits.
  const std::vector<std::size_t> huge = strideSample(std::size_t{1} << 62, 1000);
  CHECK(huge.size() == 1000);
  CHECK(huge.back() < std::size_t{1} << 62);
  CHECK(std::is_sorted(huge.begin(), huge.end()));
}

TEST_CASE("viewerHtml: layers share the point budget in proportion, and the page shows the counts", "[viewer]") {
  ViewerLayer small = torus(10'000), large = torus(30'000);
  small.name = "raw";
  large.name = "denoised";
  const std::string html = viewerHtml({small, large}, {.pointBudget = 4000});
  CHECK(html.find("showing 4,000 of 40,000 points") != std::string::npos);
  const nlohmann::json data = pageData(html);
  CHECK(data["points"] == 40'000);
  CHECK(data["shown"] == 4000);
  const auto& layers = data["layers"];
  REQUIRE(layers.size() == 2);
  CHECK(layers[0]["points"] == 10'000);
  CHECK(layers[0]["shown"] == 1000);  // 4000 * 10000 / 40000
  CHECK(layers[1]["shown"] == 3000);
  // The embedded points are the ones strideSample picks, in its order; the
  // frame maps them back (float precision relative to the unit ball: 1e-6).
  const std::vector<float> positions = decodeFloats(layers[1]["positions"]);
  REQUIRE(positions.size() == 3 * 3000);
  const double scale = data["frame"]["scale"];
  const Vec3 centre(data["frame"]["centre"][0], data["frame"]["centre"][1], data["frame"]["centre"][2]);
  const std::vector<std::size_t> picked = strideSample(30'000, 3000);
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const Vec3 stored(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    REQUIRE((centre + scale * stored - large.positions[picked[i]]).norm() < 1e-6 * scale);
  }
  // Columns go with their points.
  const std::vector<float> angle = decodeFloats(layers[1]["columns"][0]["data"]);
  const double offset = data["columns"][0]["offset"];
  REQUIRE(angle.size() == 3000);
  CHECK(offset + angle[7] == Approx(large.columns[0].values[picked[7]]).margin(1e-6));
  // Within the budget, everything.
  const nlohmann::json all = pageData(viewerHtml({small, large}));
  CHECK(all["shown"] == 40'000);
  CHECK(viewerHtml({small}).find("showing 10,000 points") != std::string::npos);
}

TEST_CASE("viewerHtml: a mesh over its share keeps the triangles whose vertices fit it, renumbered", "[viewer]") {
  const ViewerLayer mesh = sheet(40, 0);  // 1681 vertices, 3200 triangles
  const nlohmann::json data = pageData(viewerHtml({mesh}, {.pointBudget = 420}));
  const auto& layer = data["layers"][0];
  CHECK(layer["points"] == 1681);
  CHECK(layer["triangles"] == 3200);
  // A stride sample of the triangles shares few vertices (up to 3 each): the
  // vertices stay within the budget and use most of it.
  const std::size_t shown = layer["shown"];
  CHECK(shown <= 420);
  CHECK(shown >= 400);
  CHECK(layer["shownTriangles"] >= 420 / 3);
  const std::string indices = base64Decode(layer["indices"].get<std::string>());
  REQUIRE(indices.size() == 12 * layer["shownTriangles"].get<std::size_t>());
  std::set<std::uint32_t> used;
  for (std::size_t i = 0; i < indices.size(); i += 4) {
    std::uint32_t v = 0;
    for (std::size_t b = 0; b < 4; ++b) v |= std::uint32_t{static_cast<unsigned char>(indices[i + b])} << (8 * b);
    used.insert(v);
  }
  // Every kept vertex is used, and nothing else is embedded.
  CHECK(used.size() == shown);
  CHECK(*used.rbegin() == shown - 1);
  CHECK(decodeFloats(layer["positions"]).size() == 3 * shown);
  // Within the budget the mesh is whole.
  CHECK(pageData(viewerHtml({mesh}))["layers"][0]["shownTriangles"] == 3200);
}

TEST_CASE("viewerHtml: clouds far from the origin are embedded centred, without float jitter", "[viewer]") {
  // A 10 m patch at UTM-like coordinates (5e6, 4e6, 120): as float, 5e6 is
  // only resolved to 0.5 m; centred and scaled to the unit ball, to
  // 2^-24 * 10 m = 0.6 um. The check allows 10 um.
  ViewerLayer patch{.name = "utm"};
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      patch.positions.emplace_back(5e6 + 0.2 * i + 0.001 * j, 4e6 + 0.2 * j, 120 + 0.01 * ((i * 7 + j * 3) % 13));
  const nlohmann::json data = pageData(viewerHtml({patch}));
  const double scale = data["frame"]["scale"];
  const Vec3 centre(data["frame"]["centre"][0], data["frame"]["centre"][1], data["frame"]["centre"][2]);
  CHECK(centre.x() == Approx(5e6 + 4.9 + 0.0245));
  CHECK(scale < 10);
  const std::vector<float> positions = decodeFloats(data["layers"][0]["positions"]);
  REQUIRE(positions.size() == 3 * patch.positions.size());
  double worst = 0, largest = 0;
  for (std::size_t i = 0; i < patch.positions.size(); ++i) {
    const Vec3 stored(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    largest = std::max(largest, stored.norm());
    worst = std::max(worst, (centre + scale * stored - patch.positions[i]).norm());
  }
  CHECK(largest <= 1 + 1e-6);
  CHECK(worst < 1e-5);
}

TEST_CASE("viewerHtml: names cannot break out of the page", "[viewer]") {
  const std::string evil = "</script><script>alert(\"x\")</script><!-- ' & {{data}}";
  ViewerLayer layer = torus(100);
  layer.name = evil;
  layer.columns[0].name = evil;
  const std::string html = viewerHtml({layer}, {.title = evil});
  CHECK(html.find("alert") != std::string::npos);  // the name is in the page...
  CHECK(html.find("<script>alert") == std::string::npos);  // ...but never as markup
  CHECK(html.find("<!-- '") == std::string::npos);
  CHECK(occurrences(html, "</script") == 2);
  CHECK(html.find("<title>&lt;/script&gt;&lt;script&gt;alert(&quot;x&quot;)") != std::string::npos);
  const nlohmann::json data = pageData(html);  // parses, and gives back the exact names
  CHECK(data["title"] == evil);
  CHECK(data["layers"][0]["name"] == evil);
  CHECK(data["columns"][0]["name"] == evil);
  // Bytes that are not UTF-8 are replaced, not passed through or thrown on.
  layer.name = "scan\xff.ply";
  CHECK(pageData(viewerHtml({layer}))["layers"][0]["name"] == "scan\xef\xbf\xbd.ply");
}

TEST_CASE("viewerHtml: the colour-by list: scalars with robust ranges, normals, colours, split widths", "[viewer]") {
  ViewerLayer layer{.name = "grid"};
  ViewerColumn value{.name = "value"}, normal{.name = "normal", .width = 3}, color{.name = "color", .width = 3},
      pair{.name = "uv", .width = 2};
  for (int i = 0; i < 1000; ++i) {
    layer.positions.emplace_back(i, 0, 0);
    value.values.push_back(1e9 + i);  // far from 0 too: embedded relative to the range's middle
    normal.values.insert(normal.values.end(), {0, 0, 1});
    color.values.insert(color.values.end(), {255, 128, 0});
    pair.values.insert(pair.values.end(), {double(i), -double(i)});
  }
  layer.columns = {value, normal, color, pair};
  const nlohmann::json data = pageData(viewerHtml({layer}));
  const auto& columns = data["columns"];
  REQUIRE(columns.size() == 5);
  CHECK(columns[0]["name"] == "value");
  CHECK(columns[0]["kind"] == "scalar");
  CHECK(columns[0]["min"] == 1e9);
  CHECK(columns[0]["max"] == 1e9 + 999);
  // robustRange over 1000 values, interpolated: rank 0.01 * 999 = 9.99, 0.99 * 999 = 989.01.
  CHECK(columns[0]["p01"].get<double>() == Approx(1e9 + 9.99).epsilon(1e-15));
  CHECK(columns[0]["p99"].get<double>() == Approx(1e9 + 989.01).epsilon(1e-15));
  const std::vector<float> stored = decodeFloats(data["layers"][0]["columns"][0]["data"]);
  CHECK(columns[0]["offset"].get<double>() + stored[123] == 1e9 + 123);
  CHECK(columns[1]["kind"] == "direction");
  CHECK(columns[2]["kind"] == "rgb");
  CHECK(base64Decode(data["layers"][0]["columns"][2]["data"].get<std::string>()).substr(0, 3) == std::string("\xff\x80\x00", 3));
  CHECK(columns[3]["name"] == "uv[0]");
  CHECK(columns[4]["name"] == "uv[1]");
  CHECK(columns[4]["min"] == -999);
}

TEST_CASE("viewerHtml: inconsistent input is an invalid_argument", "[viewer]") {
  ViewerLayer mesh = sheet(2, 0);
  mesh.triangles.push_back({0, 1, 9});
  CHECK_THROWS_AS(viewerHtml({mesh}), std::invalid_argument);
  ViewerLayer cloud = torus(10);
  cloud.columns[0].values.pop_back();
  CHECK_THROWS_WITH(viewerHtml({cloud}), Catch::Contains("column 'angle' has 9 values for 10 points"));
  CHECK_THROWS_AS(viewerHtml({torus(10)}, {.upAxis = 'w'}), std::invalid_argument);
}

TEST_CASE("viewerLayer: a point table's positions and columns", "[viewer]") {
  PointTable table;
  table.positions = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
  table.columns.push_back({.name = "normal", .width = 3, .values = ColumnValues(std::vector<double>{0, 0, 1, 0, 1, 0})});
  const ViewerLayer layer = viewerLayer("a.ply", table);
  CHECK(layer.name == "a.ply");
  CHECK(layer.positions == table.positions);
  REQUIRE(layer.columns.size() == 1);
  CHECK(layer.columns[0].width == 3);
  CHECK(layer.columns[0].values == table.columns[0].values.toDoubles());
}

// ---- in a real browser -------------------------------------------------------

namespace {

// Headless runs on a loaded 2-core machine: a few seconds each; the bound
// only stops a hung browser.
test::BrowserOptions browserOptions() { return {.virtualTime = std::chrono::milliseconds(1000), .timeout = std::chrono::seconds(45)}; }

std::string describe(const test::BrowserResult& result) {
  return "exit " + std::to_string(result.exitCode) + (result.timedOut ? " (timed out)" : "") + "\nlog tail: " +
         result.log.substr(result.log.size() > 2000 ? result.log.size() - 2000 : 0);
}

}  // namespace

TEST_CASE("viewer page in headless Chromium: a torus and a mesh are drawn, status ready", "[viewer][browser]") {
  PCFLOW_REQUIRE_CHROMIUM(chromium);
  const test::TempDir dir;
  const auto page = dir / "view.html";
  test::writeFile(page, viewerHtml({torus(20'000), sheet(30, 1.6)}, {.title = "browser test", .colorBy = "angle"}));
  test::BrowserOptions options = browserOptions();
  options.screenshot = dir / "view.png";
  const test::BrowserResult result = test::runHeadless(chromium, test::fileUrl(page), options);
  INFO(describe(result));
  REQUIRE_FALSE(result.timedOut);
  const auto status = test::findElement(result.dom, "pcflow-status", "data-state");
  REQUIRE(status);
  INFO("status: " << status->text);
  CHECK(status->attribute == "ready");
  CHECK(status->text.find("showing 20,961 points") != std::string::npos);
  CHECK(result.dom.find("<title>browser test</title>") != std::string::npos);
  // The error box is still hidden and empty.
  const auto error = test::findElement(result.dom, "pcflow-error", "hidden");
  REQUIRE(error);
  CHECK(error->text.empty());
  CHECK(result.dom.find("id=\"pcflow-error\" role=\"alert\" hidden=\"\"") != std::string::npos);

  const RgbImage image = readPng(options.screenshot);
  CHECK(image.width == options.width);
  CHECK(image.height == options.height);
  // Right of the panel (10 + 230 px wide, at the left) only the canvas shows:
  // the background #181a1f and the data. The torus alone covers about a
  // fifth of that area at the initial view; a blank or failed frame, none.
  std::size_t drawn = 0, total = 0;
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; ++y)
    for (int x = 260; x < image.width; ++x) {
      const std::uint8_t* p = &image.pixels[3 * (static_cast<std::size_t>(y) * image.width + x)];
      ++total;
      if (std::abs(p[0] - 0x18) + std::abs(p[1] - 0x1a) + std::abs(p[2] - 0x1f) > 12) ++drawn;
      colours.insert(std::uint32_t{p[0]} << 16 | std::uint32_t{p[1]} << 8 | p[2]);
    }
  const double drawnFraction = static_cast<double>(drawn) / static_cast<double>(total);
  INFO("drawn fraction " << drawnFraction << ", distinct colours " << colours.size());
  CHECK(drawnFraction > 0.08);
  CHECK(colours.size() > 200);  // a colormap, shading and depth cue, not a few flat colours
}

TEST_CASE("viewer page in headless Chromium: without WebGL the page says so", "[viewer][browser]") {
  PCFLOW_REQUIRE_CHROMIUM(chromium);
  const test::TempDir dir;
  const auto page = dir / "view.html";
  test::writeFile(page, viewerHtml({torus(500)}));
  SECTION("WebGL disabled in the browser") {
    test::BrowserOptions options = browserOptions();
    options.webgl = false;
    const test::BrowserResult result = test::runHeadless(chromium, test::fileUrl(page), options);
    INFO(describe(result));
    const auto status = test::findElement(result.dom, "pcflow-status", "data-state");
    REQUIRE(status);
    CHECK(status->attribute == "error");
    CHECK(status->text.find("WebGL is unavailable in this browser") != std::string::npos);
    const auto error = test::findElement(result.dom, "pcflow-error", "role");
    REQUIRE(error);
    CHECK(error->text.find("The viewer could not start.") != std::string::npos);
    CHECK(result.dom.find("<title>error: WebGL is unavailable") != std::string::npos);
  }
  SECTION("?webgl=0") {
    const test::BrowserResult result = test::runHeadless(chromium, test::fileUrl(page, "webgl=0"), browserOptions());
    INFO(describe(result));
    const auto status = test::findElement(result.dom, "pcflow-status", "data-state");
    REQUIRE(status);
    CHECK(status->attribute == "error");
    CHECK(status->text.find("disabled by ?webgl=0") != std::string::npos);
  }
}
