// Shared plumbing for the denoising peer harnesses (cgal_denoise,
// pcl_denoise): command line, row-order bookkeeping, atomic output and the
// one-line JSON result. The .bin format, timing and peak RSS come from the
// neighborhoods benchmark's harness_common.hpp, included, not copied.
//
//   TOOL_denoise METHOD POINTS.bin --out OUT.bin [--normals-out NORMALS.bin]
//                [--threads T] [--k K] [--repeats R] [method flags]
//
// OUT.bin holds one row per input row, in input order: the smoothed position,
// or the input position where the library dropped the point (counted as
// "dropped" in the JSON). NORMALS.bin likewise holds the tool's normals
// (zero where dropped).
#pragma once

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../../neighborhoods/peers/harness_common.hpp"

namespace denoise {

using harness::Vec3;

struct Options {
  std::string method;       // tool-specific: jet | bilateral | mls
  std::string points;       // input .bin
  std::string out;          // smoothed positions .bin (required)
  std::string normals_out;  // optional normals .bin
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int k = 16;  // neighborhood size, the point itself included
  int repeats = 1;
  std::map<std::string, std::string> extra;  // method flags, e.g. "--radius" -> "0.01"
};

// A tool's command line: its name, its methods and the method flags (each
// takes one value) it accepts, with their help text.
struct Tool_spec {
  const char* name;
  std::vector<std::string> methods;
  std::vector<std::pair<std::string, std::string>> extra_flags;  // flag, help
};

inline void usage(const Tool_spec& spec) {
  std::cerr << "usage: " << spec.name << " ";
  for (std::size_t i = 0; i < spec.methods.size(); ++i) std::cerr << (i ? "|" : "") << spec.methods[i];
  std::cerr << " POINTS.bin --out OUT.bin [--normals-out NORMALS.bin] [--threads T] [--k K] [--repeats R]";
  for (const auto& [flag, help] : spec.extra_flags) std::cerr << "\n    " << flag << " " << help;
  std::cerr << "\n";
}

inline Options parse_args(int argc, char** argv, const Tool_spec& spec) {
  Options o;
  std::set<std::string> extra_names;
  for (const auto& f : spec.extra_flags) extra_names.insert(f.first);
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { usage(spec); harness::fail(a + " needs a value"); }
      return argv[++i];
    };
    if (a == "--threads") o.threads = harness::parse_positive(a, value());
    else if (a == "--k") o.k = harness::parse_positive(a, value());
    else if (a == "--repeats") o.repeats = harness::parse_positive(a, value());
    else if (a == "--out") o.out = value();
    else if (a == "--normals-out") o.normals_out = value();
    else if (extra_names.count(a)) o.extra[a] = value();
    else if (a == "-h" || a == "--help") { usage(spec); std::exit(0); }
    else if (a.rfind("--", 0) == 0) { usage(spec); harness::fail("unknown option " + a); }
    else positional.push_back(a);
  }
  if (positional.size() != 2) { usage(spec); harness::fail("expected METHOD and POINTS.bin"); }
  o.method = positional[0];
  o.points = positional[1];
  bool known = false;
  for (const auto& m : spec.methods) known = known || m == o.method;
  if (!known) { usage(spec); harness::fail("unknown method '" + o.method + "'"); }
  if (o.out.empty()) { usage(spec); harness::fail("--out OUT.bin is required"); }
  if (o.k < 3) harness::fail("--k must be at least 3 (a surface fit needs 3 points)");
  return o;
}

// The method flag's value as a positive finite number, or `fallback` when absent.
inline double positive_number(const Options& o, const std::string& flag, double fallback) {
  const auto it = o.extra.find(flag);
  if (it == o.extra.end()) return fallback;
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size() || !std::isfinite(v) || v <= 0) throw std::invalid_argument(it->second);
    return v;
  } catch (const std::exception&) {
    harness::fail(flag + " expects a positive number, got '" + it->second + "'");
  }
}

inline int positive_integer(const Options& o, const std::string& flag, int fallback) {
  const auto it = o.extra.find(flag);
  return it == o.extra.end() ? fallback : harness::parse_positive(flag, it->second);
}

// Reads the input and refuses what no smoother can take: fewer than K points
// or non-finite coordinates.
inline std::vector<Vec3> read_input(const Options& o) {
  std::vector<Vec3> pts = harness::read_bin(o.points);
  if (pts.size() < static_cast<std::size_t>(o.k))
    harness::fail("'" + o.points + "' holds " + std::to_string(pts.size()) + " points, fewer than --k " +
                  std::to_string(o.k));
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (double c : pts[i])
      if (!std::isfinite(c)) harness::fail("'" + o.points + "' row " + std::to_string(i) + " is not finite");
  return pts;
}

// Writing goes to PATH.tmp, renamed over PATH once complete, so that a failed
// run leaves no half-written file at PATH.
inline void rename_over(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    harness::fail("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

inline void write_bin_atomic(const std::string& path, const std::vector<Vec3>& v) {
  harness::write_bin(path + ".tmp", v);
  rename_over(path + ".tmp", path);
}

// One row per input row: positions/normals scattered by the library's
// output-to-input correspondence; rows the library did not return keep the
// input position and a zero normal.
struct Rows {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::size_t dropped = 0;
};

inline Rows rows_in_input_order(const std::vector<Vec3>& input, const std::vector<std::size_t>& source_row,
                                const std::vector<Vec3>& positions, const std::vector<Vec3>& normals) {
  Rows r{input, std::vector<Vec3>(input.size(), Vec3{0, 0, 0}), 0};
  std::vector<char> seen(input.size(), 0);
  for (std::size_t j = 0; j < source_row.size(); ++j) {
    const std::size_t row = source_row[j];
    if (row >= input.size() || seen[row]) harness::fail("library output row " + std::to_string(j) +
                                                        " maps to no single input row");
    seen[row] = 1;
    r.positions[row] = positions[j];
    if (!normals.empty()) r.normals[row] = normals[j];
  }
  for (char s : seen) r.dropped += s ? 0 : 1;
  return r;
}

// Writes OUT.bin (and NORMALS.bin when asked): both complete before either is
// renamed into place.
inline void write_outputs(const Options& o, const Rows& rows) {
  const bool normals = !o.normals_out.empty();
  harness::write_bin(o.out + ".tmp", rows.positions);
  if (normals) harness::write_bin(o.normals_out + ".tmp", rows.normals);
  rename_over(o.out + ".tmp", o.out);
  if (normals) rename_over(o.normals_out + ".tmp", o.normals_out);
}

// The JSON result: {"tool","method","n","k","threads","seconds":[...],
// [named timings,] "peak_rss_mib","dropped","params":{...}}.
struct Timings {
  std::string name;
  std::vector<double> seconds;
};

inline void print_json(const char* tool, const Options& o, std::size_t n, const std::vector<double>& seconds,
                       const std::vector<Timings>& more, std::size_t dropped,
                       const std::vector<std::pair<std::string, double>>& params) {
  std::ostringstream js;
  auto list = [&](const std::vector<double>& s) {
    js << "[";
    js.precision(6);
    js << std::fixed;
    for (std::size_t i = 0; i < s.size(); ++i) js << (i ? "," : "") << s[i];
    js << std::defaultfloat << "]";
  };
  js << "{\"tool\":\"" << tool << "\",\"method\":\"" << o.method << "\",\"n\":" << n << ",\"k\":" << o.k
     << ",\"threads\":" << o.threads << ",\"seconds\":";
  list(seconds);
  for (const auto& t : more) {
    js << ",\"" << t.name << "\":";
    list(t.seconds);
  }
  js.precision(1);
  js << ",\"peak_rss_mib\":" << std::fixed << harness::peak_rss_mib() << std::defaultfloat;
  js << ",\"dropped\":" << dropped << ",\"params\":{";
  js.precision(17);
  for (std::size_t i = 0; i < params.size(); ++i)
    js << (i ? "," : "") << "\"" << params[i].first << "\":" << params[i].second;
  js << "}}";
  std::cout << js.str() << std::endl;
}

}  // namespace denoise
