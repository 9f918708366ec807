// The survey's benchmark protocol (§6) on pcflow's estimators: every
// (shape, perturbation, radius, method) cell of a grid, scored against the
// shapes' exact differential quantities (eq. 58 on absolute values; RMS
// unoriented angles; undefined estimates counted, never scored as zero).
//
//   pcflow_curvature_bench --quick --out DIR      the CI grid (under 2 minutes on 2 cores)
//   pcflow_curvature_bench --out DIR              the survey's full grid (hours)
//   pcflow_curvature_bench --points 50000 --radii 0.1 --perturbations none,position:0.01
//       --convergence 10000,20000,50000,100000 --out DIR       (one line) one column of the grid
//
// Writes DIR/results.csv (one row per cell), DIR/summary.md (medians over
// the shapes, next to the survey's own figures), and SVG plots like the
// survey's Figure 10 (error against radius, one line per method) and
// Figure 13 (convergence at r = 0.075 as the sample count grows). With
// --quick it also checks the survey's trends and exits 1 if one fails.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pcflow/geometry/curvature/curvature_estimation.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/metrics.hpp"
#include "pcflow/geometry/sampling/noise.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"
#include "svg_chart.hpp"

using namespace pcflow;
using namespace pcflow::bench;

namespace {

// One perturbation of §6.2: its kind and level, and the noise it means.
struct Perturbation {
  std::string kind;  // none | position | normal | flip | outlier
  double level = 0;
};

NoiseOptions noiseFor(const Perturbation& p) {
  NoiseOptions noise{.seed = 2};
  if (p.kind == "position") noise.positionSigma = p.level;
  if (p.kind == "normal") noise.normalSigma = p.level;
  if (p.kind == "flip") noise.flipProbability = p.level;
  if (p.kind == "outlier") {
    noise.outlierProbability = p.level;
    noise.outlierSigma = 0.1;  // the smallest of the survey's outlier deviations
  }
  return noise;
}

Perturbation parsePerturbation(const std::string& text) {
  const auto colon = text.find(':');
  Perturbation p{text.substr(0, colon), colon == std::string::npos ? 0.0 : std::stod(text.substr(colon + 1))};
  if (p.kind != "none" && p.kind != "position" && p.kind != "normal" && p.kind != "flip" && p.kind != "outlier")
    throw std::invalid_argument("unknown perturbation '" + text + "': none, position:S, normal:S, flip:P, outlier:P");
  return p;
}

// A method as the benchmark runs it: the survey's kernel (Table 2, "Exp."),
// the radius of the cell. Jet runs at degree 2 (the node's default) and 4.
struct MethodSetup {
  std::string label;
  CurvatureMethod method = CurvatureMethod::jet;
  int degree = 2;
};

MethodSetup parseMethodSetup(const std::string& label) {
  if (label == "Jet4") return {label, CurvatureMethod::jet, 4};
  return {label, parseCurvatureMethod(label)};
}

struct Grid {
  std::vector<Shape> shapes;
  std::size_t points = 50000;  // the survey samples each shape with 50,000 points
  std::vector<double> radii;
  std::vector<Perturbation> perturbations;
  std::vector<MethodSetup> methods;
  std::vector<std::size_t> convergenceCounts;  // Figure 13 (Goursat, r = 0.075); empty: skipped
};

std::vector<MethodSetup> allMethods() {
  std::vector<MethodSetup> methods;
  for (std::string_view name : curvatureMethodNames()) {
    methods.push_back(parseMethodSetup(std::string(name)));
    if (methods.back().method == CurvatureMethod::jet) methods.push_back(parseMethodSetup("Jet4"));
  }
  return methods;
}

// §6.2: shapes with exact ground truth in [-1, 1]^3, the perturbation levels
// (each kind varied alone), and the radii of §6.4.
Grid fullGrid() {
  Grid grid;
  grid.shapes = {Shape::sphere, Shape::ellipsoid, Shape::torus,      Shape::wave1,  Shape::wave2,
                 Shape::plane,  Shape::goursat,   Shape::hyperboloid, Shape::paraboloid, Shape::saddle};
  grid.radii = {0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2};
  grid.perturbations = {{"none", 0}};
  for (double s : {0.0025, 0.005, 0.0075, 0.01, 0.015}) grid.perturbations.push_back({"position", s});
  for (double s : {0.025, 0.05, 0.075, 0.1, 0.15}) grid.perturbations.push_back({"normal", s});
  for (double p : {0.01, 0.05, 0.1}) grid.perturbations.push_back({"flip", p});
  for (double p : {0.01, 0.05, 0.1}) grid.perturbations.push_back({"outlier", p});
  grid.methods = allMethods();
  grid.convergenceCounts = {10000, 20000, 50000, 100000, 200000};
  return grid;
}

Grid quickGrid() {
  Grid grid;
  grid.shapes = {Shape::sphere, Shape::torus, Shape::goursat, Shape::saddle};
  grid.points = 10000;
  grid.radii = {0.1, 0.15};
  grid.perturbations = {{"none", 0}, {"position", 0.01}, {"normal", 0.05}, {"flip", 0.05}, {"outlier", 0.05}};
  grid.methods = allMethods();
  grid.convergenceCounts = {10000, 20000};
  return grid;
}

struct Cell {
  std::string shape;
  Perturbation perturbation;
  double radius = 0;
  std::string method;
  std::size_t points = 0;
  ErrorSummary meanCurvature = {}, gaussCurvature = {}, kmin = {}, kmax = {}, normal = {}, dmin = {};
  std::size_t statusUndefined = 0;  // points whose fit the method declared undefined
  double seconds = 0;               // the estimator alone, neighbor search excluded
};

struct Sample {
  SampledShape truth;
  NoiseResult noisy;
};

void score(Cell& cell, const SampledShape& truth, const CurvatureEstimates& e) {
  std::vector<std::uint8_t> undefined(e.status.size()), umbilic(truth.kmin.size());
  for (std::size_t i = 0; i < undefined.size(); ++i) undefined[i] = e.status[i] == FitStatus::undefined;
  for (std::size_t i = 0; i < umbilic.size(); ++i) umbilic[i] = std::abs(truth.kmax[i] - truth.kmin[i]) < 1e-6;
  cell.statusUndefined = static_cast<std::size_t>(std::count(undefined.begin(), undefined.end(), 1));
  cell.meanCurvature = rmseAbsolute(e.meanCurvature, truth.meanCurvature, undefined);
  cell.gaussCurvature = rmseAbsolute(e.gaussCurvature, truth.gaussCurvature, undefined);
  cell.kmin = rmseAbsolute(e.kmin, truth.kmin, undefined);
  cell.kmax = rmseAbsolute(e.kmax, truth.kmax, undefined);
  cell.normal = rmsAngleDegrees(e.normal, truth.normal, undefined);
  cell.dmin = rmsAngleDegrees(e.dmin, truth.dmin, undefined, umbilic);
}

// Every method on one perturbed sample at one radius (the ball of eq. 57 of
// the perturbed positions, §6.4); ground truth at the unperturbed positions (§6.5).
void runCells(const std::string& shapeLabel, const Perturbation& perturbation, const Sample& sample, double radius,
              const std::vector<MethodSetup>& methods, std::vector<Cell>& cells) {
  const NeighborLists balls = radiusAll(sample.noisy.positions, radius);
  for (const MethodSetup& setup : methods) {
    Cell cell{.shape = shapeLabel, .perturbation = perturbation, .radius = radius, .method = setup.label,
              .points = sample.truth.positions.size()};
    const auto start = std::chrono::steady_clock::now();
    const CurvatureEstimates e = estimateCurvature(
        sample.noisy.positions, sample.noisy.normals, balls,
        {.method = setup.method, .kernel = defaultKernel(setup.method), .radius = radius, .degree = setup.degree});
    cell.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    score(cell, sample.truth, e);
    // a normal the method passes through from its input is not an estimate of its own
    if (!estimatesNormal(setup.method)) cell.normal = {.value = std::nan(""), .undefined = cell.points};
    cells.push_back(std::move(cell));
  }
}

Sample makeSample(Shape shape, std::size_t count, const Perturbation& perturbation) {
  Sample s;
  s.truth = sampleShape({.shape = shape, .count = count, .seed = 1});
  s.noisy = addNoise(s.truth.positions, s.truth.normal, noiseFor(perturbation));
  return s;
}

// ---- output ----------------------------------------------------------------

std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void writeAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

std::string csv(const std::vector<Cell>& cells) {
  std::string out =
      "shape,perturbation,level,radius,method,points,rmse_H,rmse_K,rmse_kmin,rmse_kmax,rms_normal_deg,rms_dmin_deg,"
      "evaluated_H,undefined_H,fit_undefined,seconds\n";
  for (const Cell& c : cells)
    out += c.shape + "," + c.perturbation.kind + "," + csvNumber(c.perturbation.level) + "," + csvNumber(c.radius) +
           "," + c.method + "," + std::to_string(c.points) + "," + csvNumber(c.meanCurvature.value) + "," +
           csvNumber(c.gaussCurvature.value) + "," + csvNumber(c.kmin.value) + "," + csvNumber(c.kmax.value) + "," +
           csvNumber(c.normal.value) + "," + csvNumber(c.dmin.value) + "," + std::to_string(c.meanCurvature.evaluated) +
           "," + std::to_string(c.meanCurvature.undefined) + "," + std::to_string(c.statusUndefined) + "," +
           csvNumber(c.seconds) + "\n";
  return out;
}

double median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

using Metric = double (*)(const Cell&);
double metricH(const Cell& c) { return c.meanCurvature.value; }
double metricNormal(const Cell& c) { return c.normal.value; }
double metricDmin(const Cell& c) { return c.dmin.value; }

// The median over the shapes (and over the levels, when level < 0) of a
// metric, for one method, kind and radius, over the grid's cells only
// (convergence cells carry the shape label "goursat@N").
double medianOf(const std::vector<Cell>& cells, const std::string& method, const std::string& kind, double level,
                double radius, Metric metric) {
  std::vector<double> values;
  for (const Cell& c : cells)
    if (c.method == method && c.perturbation.kind == kind && (level < 0 || c.perturbation.level == level) &&
        c.radius == radius && c.shape.find('@') == std::string::npos)
      values.push_back(metric(c));
  return median(values);
}

struct Anchor {
  const char* method;
  double noiseFreeH;      // the survey's median RMSE |H| over its nine shapes, r = 0.1, noise-free
  double noisyH;          // the same with position noise sigma = 0.01
  double noiseFreeNormal; // RMS normal angle, degrees
};
// Section "Accuracy anchors" of pcflow's issue 5, read from the survey's data.
const std::vector<Anchor> kAnchors = {{"Jet", 0.0026, 2.0, 0.012},      {"ShapeOperator", 0.024, NAN, NAN},
                                      {"Monge2", 0.029, NAN, NAN},      {"AvgHexagram", 0.029, 0.049, NAN},
                                      {"ASO", 0.063, NAN, 0.19},        {"APSS", 0.085, NAN, NAN}};

std::string cellText(double value) {
  if (!std::isfinite(value)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string summary(const Grid& grid, const std::vector<Cell>& cells) {
  std::ostringstream md;
  std::vector<std::string> shapes;
  for (Shape s : grid.shapes) shapes.emplace_back(shapeName(s));
  md << "# Curvature benchmark (survey §6)\n\n";
  md << "Shapes: ";
  for (std::size_t i = 0; i < shapes.size(); ++i) md << (i ? ", " : "") << shapes[i];
  md << "; " << grid.points << " points each; values are medians over the shapes. RMSE on absolute values "
     << "(eq. 58); angles in degrees; \"—\": not estimated by the method. Undefined fits are counted in "
     << "results.csv and excluded from the errors.\n\n";

  const auto hasCell = [&](const std::string& kind, double level, double radius) {
    return std::any_of(cells.begin(), cells.end(), [&](const Cell& c) {
      return c.perturbation.kind == kind && c.perturbation.level == level && c.radius == radius;
    });
  };
  if (hasCell("none", 0, 0.1) || hasCell("position", 0.01, 0.1)) {
    md << "## Side by side with the survey (r = 0.1)\n\n";
    md << "| method | RMSE \\|H\\| noise-free | survey | RMSE \\|H\\| σ = 0.01 | survey | normal ° noise-free | survey |\n";
    md << "|---|---|---|---|---|---|---|\n";
    for (const MethodSetup& m : grid.methods) {
      const std::string& name = m.label;
      const auto anchor = std::find_if(kAnchors.begin(), kAnchors.end(), [&](const Anchor& a) { return name == a.method; });
      const bool known = anchor != kAnchors.end();
      md << "| " << name << " | " << cellText(medianOf(cells, name, "none", 0, 0.1, metricH)) << " | "
         << (known ? cellText(anchor->noiseFreeH) : "") << " | "
         << cellText(medianOf(cells, name, "position", 0.01, 0.1, metricH)) << " | "
         << (known ? cellText(anchor->noisyH) : "") << " | "
         << cellText(medianOf(cells, name, "none", 0, 0.1, metricNormal)) << " | "
         << (known ? cellText(anchor->noiseFreeNormal) : "") << " |\n";
    }
    md << "\n";
  }
  for (const std::string kind : {"none", "position", "normal", "flip", "outlier"}) {
    std::vector<double> levels;
    for (const Perturbation& p : grid.perturbations)
      if (p.kind == kind) levels.push_back(p.level);
    if (levels.empty()) continue;
    md << "## RMSE |H|, " << kind << (kind == std::string("none") ? "" : " (levels " + [&] {
      std::string list;
      for (double l : levels) list += (list.empty() ? "" : ", ") + cellText(l);
      return list;
    }() + ", median over shapes and levels)") << "\n\n| method |";
    for (double r : grid.radii) md << " r = " << cellText(r) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < grid.radii.size(); ++i) md << "---|";
    md << "\n";
    for (const MethodSetup& m : grid.methods) {
      const std::string& name = m.label;
      md << "| " << name << " |";
      for (double r : grid.radii) md << " " << cellText(medianOf(cells, name, kind, -1, r, metricH)) << " |";
      md << "\n";
    }
    md << "\n";
  }
  return md.str();
}

void writePlots(const Grid& grid, const std::vector<Cell>& cells, const std::filesystem::path& dir) {
  const std::vector<std::pair<const char*, Metric>> metrics = {
      {"H", metricH}, {"normal", metricNormal}, {"dmin", metricDmin}};
  for (const std::string kind : {"none", "position", "normal", "flip", "outlier"}) {
    if (std::none_of(grid.perturbations.begin(), grid.perturbations.end(),
                     [&](const Perturbation& p) { return p.kind == kind; }))
      continue;
    for (const auto& [label, metric] : metrics) {
      LineChart chart{.title = std::string(label == std::string("H") ? "RMSE |H|" : std::string("RMS angle of ") + label) +
                               ", " + (kind == "none" ? "noise-free" : kind + " noise (median over levels)") +
                               ", median over shapes",
                      .xLabel = "radius r",
                      .yLabel = label == std::string("H") ? "RMSE |H|" : "degrees",
                      .logY = true};
      for (const MethodSetup& m : grid.methods) {
        Series s{.label = m.label};
        for (double r : grid.radii) s.points.emplace_back(r, medianOf(cells, s.label, kind, -1, r, metric));
        chart.series.push_back(std::move(s));
      }
      writeSvg(chart, dir / ("fig10-" + std::string(label) + "-" + kind + ".svg"));
    }
  }
  if (grid.convergenceCounts.empty()) return;
  for (const bool noisy : {false, true}) {
    LineChart chart{.title = std::string("Convergence on goursat, r = 0.075") + (noisy ? ", position noise 0.0025" : ", noise-free"),
                    .xLabel = "points",
                    .yLabel = "RMSE |H|",
                    .logX = true,
                    .logY = true};
    for (const MethodSetup& m : grid.methods) {
      Series s{.label = m.label};
      for (const Cell& c : cells)
        if (c.method == s.label && c.shape.rfind("goursat@", 0) == 0 && (c.perturbation.kind == "position") == noisy)
          s.points.emplace_back(static_cast<double>(c.points), c.meanCurvature.value);
      chart.series.push_back(std::move(s));
    }
    writeSvg(chart, dir / (std::string("fig13-convergence") + (noisy ? "-noisy" : "") + ".svg"));
  }
}

// The survey's trends (§7), checked on the quick grid; each failure is printed.
int checkTrends(const std::vector<Cell>& cells) {
  int failures = 0;
  const auto expect = [&](bool ok, const std::string& what) {
    std::cout << (ok ? "PASS " : "FAIL ") << what << "\n";
    failures += !ok;
  };
  // Exact answers: the sphere-type fits on the noise-free sphere.
  for (const char* method : {"Sphere", "APSS", "UnorientedSphere", "ASO", "Quadric3D"}) {
    double worst = 0;
    for (const Cell& c : cells)
      if (c.shape == "sphere" && c.perturbation.kind == "none" && c.method == method)
        worst = std::max(worst, c.meanCurvature.value);
    expect(worst < 1e-6, std::string(method) + " is exact on the noise-free sphere: RMSE |H| " + cellText(worst));
  }
  const double jetClean = medianOf(cells, "Jet", "none", 0, 0.1, metricH);
  const double jetNoisy = medianOf(cells, "Jet", "position", -1, 0.1, metricH);
  const double sphereNoisy = medianOf(cells, "APSS", "position", -1, 0.1, metricH);
  const double apssClean = medianOf(cells, "APSS", "none", 0, 0.1, metricH);
  expect(jetClean < apssClean, "noise-free, Jet beats APSS at r = 0.1: " + cellText(jetClean) + " < " + cellText(apssClean));
  expect(jetNoisy > 5 * jetClean, "position noise makes Jet collapse: " + cellText(jetNoisy) + " > 5 x " + cellText(jetClean));
  expect(sphereNoisy < jetNoisy,
         "under position noise the oriented sphere fit (APSS) is more robust than Jet: " + cellText(sphereNoisy) + " < " + cellText(jetNoisy));
  // pcflow's auto: the jet's accuracy on clean data, at least AvgHexagram's robustness under noise
  const double autoClean = medianOf(cells, "auto", "none", 0, 0.1, metricH);
  const double autoNoisy = medianOf(cells, "auto", "position", -1, 0.1, metricH);
  const double hexagramNoisy = medianOf(cells, "AvgHexagram", "position", -1, 0.1, metricH);
  expect(autoClean < 2 * jetClean, "noise-free, auto within 2x of Jet: " + cellText(autoClean) + " < 2 x " + cellText(jetClean));
  expect(autoNoisy < 1.05 * hexagramNoisy, "under position noise auto is as robust as AvgHexagram: " +
                                               cellText(autoNoisy) + " < 1.05 x " + cellText(hexagramNoisy));
  for (const Cell& c : cells)
    if (2 * c.statusUndefined > c.points && c.shape.find('@') == std::string::npos)
      expect(false, c.method + " undefined on most points of " + c.shape + " at r = " + cellText(c.radius));
  return failures;
}

[[noreturn]] void usage(int code) {
  std::cerr << "usage: pcflow_curvature_bench [--quick] [--out DIR] [--points N] [--radii R,R,...]\n"
               "         [--shapes NAME,...] [--perturbations none,position:S,normal:S,flip:P,outlier:P,...]\n"
               "         [--methods NAME,...] [--convergence N,N,... | --no-convergence]\n";
  std::exit(code);
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool quick = std::find(args.begin(), args.end(), "--quick") != args.end();
  Grid grid = quick ? quickGrid() : fullGrid();
  std::filesystem::path out = "curvature-bench";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) usage(2);
      return args[++i];
    };
    if (a == "--quick") continue;
    if (a == "--out") out = value();
    else if (a == "--points") grid.points = std::stoul(value());
    else if (a == "--no-convergence") grid.convergenceCounts.clear();
    else if (a == "--convergence") {
      grid.convergenceCounts.clear();
      for (const auto& c : splitList(value())) grid.convergenceCounts.push_back(std::stoul(c));
    }
    else if (a == "--radii") {
      grid.radii.clear();
      for (const auto& r : splitList(value())) grid.radii.push_back(std::stod(r));
    } else if (a == "--shapes") {
      grid.shapes.clear();
      for (const auto& s : splitList(value())) grid.shapes.push_back(parseShape(s));
    } else if (a == "--perturbations") {
      grid.perturbations.clear();
      for (const auto& p : splitList(value())) grid.perturbations.push_back(parsePerturbation(p));
    } else if (a == "--methods") {
      grid.methods.clear();
      for (const auto& m : splitList(value())) grid.methods.push_back(parseMethodSetup(m));
    } else if (a == "--help" || a == "-h") usage(0);
    else {
      std::cerr << "unknown argument '" << a << "'\n";
      usage(2);
    }
  }
  std::filesystem::create_directories(out);

  std::vector<Cell> cells;
  const auto start = std::chrono::steady_clock::now();
  for (Shape shape : grid.shapes)
    for (const Perturbation& perturbation : grid.perturbations) {
      const Sample sample = makeSample(shape, grid.points, perturbation);
      for (double radius : grid.radii)
        runCells(std::string(shapeName(shape)), perturbation, sample, radius, grid.methods, cells);
      std::cerr << shapeName(shape) << " " << perturbation.kind << " " << perturbation.level << ": "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    }
  for (std::size_t count : grid.convergenceCounts)
    for (const Perturbation& perturbation : {Perturbation{"none", 0}, Perturbation{"position", 0.0025}}) {
      const Sample sample = makeSample(Shape::goursat, count, perturbation);
      runCells("goursat@" + std::to_string(count), perturbation, sample, 0.075, grid.methods, cells);
    }
  writeAtomically(out / "results.csv", csv(cells));
  writeAtomically(out / "summary.md", summary(grid, cells));
  writePlots(grid, cells, out);
  std::cerr << cells.size() << " cells in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s; wrote "
            << (out / "results.csv").string() << ", summary.md and the fig*.svg plots\n";
  return quick ? (checkTrends(cells) == 0 ? 0 : 1) : 0;
} catch (const std::exception& e) {
  std::cerr << "error: " << e.what() << "\n";
  return 2;
}
