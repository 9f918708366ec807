// PCL peer of the hole-filling benchmark (bench/holefill):
// pcl::MovingLeastSquares with upsampling, on the holed cloud.
//
//   pcl_mls_upsample random|voxel POINTS.bin --out OUT.bin --radius R
//       [--order 2] [--density D] [--voxel V --dilation I] [--threads T]
//
// random: RANDOM_UNIFORM_DENSITY, setPointDensity(D): a point with fewer than
//   D/2 neighbours within R is replaced by floor(D / 2 / neighbours) random
//   points of its local plane within R/2, projected to its MLS surface; the
//   others are projected (PCL seeds this sampler from std::random_device, so
//   runs differ).
// voxel: VOXEL_GRID_DILATION, setDilationVoxelSize(V), setDilationIterations(I):
//   the input's voxels dilated I times, each voxel's centre projected to the
//   MLS surface of its nearest input point.
// Both: setSearchRadius(R) (the fit's Gaussian parameter R^2: PCL's default),
// setPolynomialOrder(order), a KdTree search, setNumberOfThreads(T).
// Writes OUT.bin (bench/common/point_files.hpp's format) and prints one JSON
// line: tool, method, n, out, threads, seconds (the process() call),
// read_seconds, write_seconds, peak_rss_mib, params.
#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

namespace {

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "pcl_mls_upsample: " << message << "\n";
  std::exit(2);
}

pcl::PointCloud<pcl::PointXYZ>::Ptr readBin(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n)) fail("cannot read '" + file + "'");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(n);
  for (auto& p : *cloud) {
    double xyz[3];
    if (!in.read(reinterpret_cast<char*>(xyz), sizeof xyz)) fail("'" + file + "' is shorter than its count");
    p.x = static_cast<float>(xyz[0]), p.y = static_cast<float>(xyz[1]), p.z = static_cast<float>(xyz[2]);
  }
  return cloud;
}

void writeBin(const std::string& file, const pcl::PointCloud<pcl::PointNormal>& cloud) {
  std::ofstream out(file, std::ios::binary);
  const std::uint64_t n = cloud.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto& p : cloud) {
    const double xyz[3] = {p.x, p.y, p.z};
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
  }
  if (!out) fail("cannot write '" + file + "'");
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) fail("usage: pcl_mls_upsample random|voxel POINTS.bin --out OUT.bin --radius R [...]");
  const std::string method = argv[1], input = argv[2];
  std::map<std::string, std::string> opt;
  for (int i = 3; i + 1 < argc; i += 2) {
    std::string key = argv[i];
    if (key.rfind("--", 0) != 0) fail("unexpected '" + key + "'");
    opt[key.substr(2)] = argv[i + 1];
  }
  auto get = [&](const std::string& key, const std::string& fallback) {
    const auto it = opt.find(key);
    if (it != opt.end()) return it->second;
    if (fallback.empty()) fail("--" + key + " is required");
    return fallback;
  };
  if (method != "random" && method != "voxel") fail("method must be random or voxel");
  const std::string out = get("out", "");
  const double radius = std::stod(get("radius", ""));
  const int order = std::stoi(get("order", "2"));
  const int threads = std::stoi(get("threads", "1"));

  auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readBin(input);
  const double readSeconds = seconds(t0);

  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(order);
  mls.setComputeNormals(true);
  mls.setNumberOfThreads(static_cast<unsigned>(threads));
  std::string params = "\"radius\":" + std::to_string(radius) + ",\"order\":" + std::to_string(order);
  if (method == "random") {
    const int density = std::stoi(get("density", ""));
    mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal>::RANDOM_UNIFORM_DENSITY);
    mls.setPointDensity(density);
    params += ",\"point_density\":" + std::to_string(density);
  } else {
    const double voxel = std::stod(get("voxel", ""));
    const int dilation = std::stoi(get("dilation", ""));
    mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal>::VOXEL_GRID_DILATION);
    mls.setDilationVoxelSize(static_cast<float>(voxel));
    mls.setDilationIterations(dilation);
    params += ",\"voxel_size\":" + std::to_string(voxel) + ",\"dilation_iterations\":" + std::to_string(dilation);
  }
  pcl::PointCloud<pcl::PointNormal> result;
  t0 = std::chrono::steady_clock::now();
  mls.process(result);
  const double processSeconds = seconds(t0);

  t0 = std::chrono::steady_clock::now();
  writeBin(out, result);
  const double writeSeconds = seconds(t0);

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("{\"tool\":\"pcl\",\"method\":\"mls-%s\",\"n\":%zu,\"out\":%zu,\"threads\":%d,\"seconds\":%.6f,"
              "\"read_seconds\":%.6f,\"write_seconds\":%.6f,\"peak_rss_mib\":%.1f,\"params\":{%s},\"pcl\":\"%s\"}\n",
              method.c_str(), cloud->size(), result.size(), threads, processSeconds, readSeconds, writeSeconds,
              static_cast<double>(usage.ru_maxrss) / 1024.0, params.c_str(), PCL_VERSION_PRETTY);
  return 0;
}
