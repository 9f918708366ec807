// Shared plumbing for the C++ peer harnesses (cgal_neighborhoods,
// pcl_neighborhoods): command line, the .bin point format, timing, peak RSS
// and the one-line JSON result. No library calls here.
//
// .bin format: little-endian uint64 count n, then n*3 float64 (x y z ...).
#pragma once

#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace harness {

using Vec3 = std::array<double, 3>;

struct Options {
  std::string op;      // knn | normals | orient
  std::string points;  // input .bin
  std::string out;     // optional output normals .bin
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int k = 16;
  int repeats = 3;
};

[[noreturn]] inline void fail(const std::string& msg, int code = 2) {
  std::cerr << "error: " << msg << "\n";
  std::exit(code);
}

inline void usage(const char* prog) {
  std::cerr << "usage: " << prog
            << " knn|normals|orient POINTS.bin [--threads T] [--k K] [--repeats R] [--out NORMALS.bin]\n";
}

inline int parse_positive(const std::string& flag, const std::string& value) {
  try {
    std::size_t used = 0;
    const long v = std::stol(value, &used);
    if (used != value.size() || v < 1 || v > 1'000'000'000) throw std::invalid_argument(value);
    return static_cast<int>(v);
  } catch (const std::exception&) {
    fail(flag + " expects a positive integer, got '" + value + "'");
  }
}

inline Options parse_args(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { usage(argv[0]); fail(a + " needs a value"); }
      return argv[++i];
    };
    if (a == "--threads") o.threads = parse_positive(a, value());
    else if (a == "--k") o.k = parse_positive(a, value());
    else if (a == "--repeats") o.repeats = parse_positive(a, value());
    else if (a == "--out") o.out = value();
    else if (a == "-h" || a == "--help") { usage(argv[0]); std::exit(0); }
    else if (a.rfind("--", 0) == 0) { usage(argv[0]); fail("unknown option " + a); }
    else positional.push_back(a);
  }
  if (positional.size() != 2) { usage(argv[0]); fail("expected OP and POINTS.bin"); }
  o.op = positional[0];
  o.points = positional[1];
  if (o.op != "knn" && o.op != "normals" && o.op != "orient") {
    usage(argv[0]);
    fail("unknown op '" + o.op + "' (expected knn, normals or orient)");
  }
  if (!o.out.empty() && o.op == "knn") fail("--out is only meaningful for normals and orient");
  return o;
}

// Reads a .bin file; any inconsistency is a fatal error.
inline std::vector<Vec3> read_bin(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail("cannot open points file '" + path + "'");
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  unsigned char header[8];
  if (size < 8 || !in.read(reinterpret_cast<char*>(header), 8))
    fail("'" + path + "' is too short to hold the uint64 point count");
  std::uint64_t n = 0;
  for (int b = 7; b >= 0; --b) n = (n << 8) | header[b];  // little-endian
  if (n == 0) fail("'" + path + "' holds no points");
  if ((size - 8) % 24 != 0 || (size - 8) / 24 != n) {
    std::ostringstream m;
    m << "'" << path << "' says " << n << " points but holds " << size - 8 << " bytes of coordinates";
    fail(m.str());
  }
  static_assert(sizeof(double) == 8, "float64 expected");
  std::vector<Vec3> pts(n);
  if (!in.read(reinterpret_cast<char*>(pts.data()), static_cast<std::streamsize>(n * 24)))
    fail("short read from '" + path + "'");
  return pts;  // host is little-endian (x86-64 / aarch64 Linux)
}

inline void write_bin(const std::string& path, const std::vector<Vec3>& v) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail("cannot open output file '" + path + "'");
  const std::uint64_t n = v.size();
  out.write(reinterpret_cast<const char*>(&n), 8);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * 24));
  if (!out) fail("write to '" + path + "' failed");
}

// Runs body() `repeats` times; body returns the seconds of its timed part.
template <class Body>
std::vector<double> repeat(int repeats, Body&& body) {
  std::vector<double> s;
  for (int r = 0; r < repeats; ++r) s.push_back(body());
  return s;
}

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

inline double peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // ru_maxrss is KiB on Linux
}

inline void print_json(const char* tool, const Options& o, std::size_t n,
                       const std::vector<double>& seconds, double check,
                       std::optional<std::size_t> unoriented = std::nullopt) {
  std::ostringstream js;
  js << "{\"tool\":\"" << tool << "\",\"op\":\"" << o.op << "\",\"n\":" << n << ",\"k\":" << o.k
     << ",\"threads\":" << o.threads << ",\"seconds\":[";
  js.precision(6);
  js << std::fixed;
  for (std::size_t i = 0; i < seconds.size(); ++i) js << (i ? "," : "") << seconds[i];
  js << "],\"peak_rss_mib\":";
  js.precision(1);
  js << peak_rss_mib();
  if (unoriented) js << ",\"unoriented\":" << *unoriented;
  js << std::defaultfloat;
  js.precision(17);
  js << ",\"check\":" << check << "}";
  std::cout << js.str() << std::endl;
}

}  // namespace harness
