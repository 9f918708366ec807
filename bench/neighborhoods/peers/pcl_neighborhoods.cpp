// PCL peer harness for the neighborhoods benchmark.
//
//   pcl_neighborhoods knn|normals POINTS.bin [--threads T] [--k K]
//                     [--repeats R] [--out NORMALS.bin]
//
// The .bin points (float64) are converted to a pcl::PointCloud<pcl::PointXYZ>
// (float32) before timing. Library calls timed:
//   knn     : pcl::KdTreeFLANN<pcl::PointXYZ>::setInputCloud (builds the FLANN
//             index), then pcl::KdTreeFLANN::nearestKSearch(point, K, ...) for
//             every point in an `omp parallel for num_threads(T)`; indices and
//             squared distances are stored.
//   normals : pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> with
//             setNumberOfThreads(T), setSearchMethod(pcl::search::KdTree),
//             setKSearch(K), compute() (which builds the tree).
//   orient  : not available in PCL (no consistent-orientation algorithm):
//             prints an error and exits with status 3.
#include <pcl/features/normal_3d_omp.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "harness_common.hpp"

// All neighbors of all points, K per point, nearest first.
struct Knn_result {
  std::unique_ptr<pcl::index_t[]> indices;
  std::unique_ptr<float[]> sq_dists;
};

// Returns the seconds from allocating the result to the last query (the
// tree's destruction is left out).
static double run_knn(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, int k, int threads,
                      Knn_result& result) {
  const auto t0 = harness::Clock::now();
  const std::size_t n = cloud->size();
  result = Knn_result{std::unique_ptr<pcl::index_t[]>(new pcl::index_t[n * k]),
                      std::unique_ptr<float[]>(new float[n * k])};

  pcl::KdTreeFLANN<pcl::PointXYZ> tree;  // sorted results, exact search (epsilon 0)
  tree.setInputCloud(cloud);

  pcl::Indices nn_indices(k);
  std::vector<float> nn_sq_dists(k);
#pragma omp parallel for num_threads(threads) schedule(static) firstprivate(nn_indices, nn_sq_dists)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    tree.nearestKSearch((*cloud)[i], k, nn_indices, nn_sq_dists);
    std::copy(nn_indices.begin(), nn_indices.end(), &result.indices[i * k]);
    std::copy(nn_sq_dists.begin(), nn_sq_dists.end(), &result.sq_dists[i * k]);
  }
  return harness::seconds_since(t0);
}

// Returns the seconds of the normal estimation, tree construction included.
static double run_normals(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, int k, int threads,
                          pcl::PointCloud<pcl::Normal>& normals) {
  const auto t0 = harness::Clock::now();
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNumberOfThreads(static_cast<unsigned int>(threads));
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setKSearch(k);
  estimation.compute(normals);
  return harness::seconds_since(t0);
}

int main(int argc, char** argv) {
  const harness::Options opt = harness::parse_args(argc, argv);
  if (opt.op == "orient") {
    std::cerr << "error: PCL has no normal orientation\n";
    return 3;
  }
  omp_set_num_threads(opt.threads);

  const std::vector<harness::Vec3> raw = harness::read_bin(opt.points);
  const std::size_t n = raw.size();
  if (static_cast<std::size_t>(opt.k) > n) harness::fail("--k is larger than the number of points");
  if (opt.op == "normals" && opt.k < 3) harness::fail("normals need --k >= 3");

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(n);
  for (const auto& p : raw)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));

  if (opt.op == "knn") {
    Knn_result knn;
    const auto seconds = harness::repeat(opt.repeats, [&] {
      knn = Knn_result{};  // free the previous repeat's result first
      return run_knn(cloud, opt.k, opt.threads, knn);
    });
    // Sum of distances to the farthest (K-th) neighbor, measured on the
    // float64 input so that it compares with the float64 libraries.
    double check = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto* row = &knn.sq_dists[i * opt.k];
      const std::size_t far = knn.indices[i * opt.k + (std::max_element(row, row + opt.k) - row)];
      check += std::sqrt((raw[far][0] - raw[i][0]) * (raw[far][0] - raw[i][0]) +
                         (raw[far][1] - raw[i][1]) * (raw[far][1] - raw[i][1]) +
                         (raw[far][2] - raw[i][2]) * (raw[far][2] - raw[i][2]));
    }
    harness::print_json("pcl", opt, n, seconds, check);
    return 0;
  }

  // normals
  pcl::PointCloud<pcl::Normal> normals;
  const auto seconds = harness::repeat(opt.repeats, [&] {
    normals = pcl::PointCloud<pcl::Normal>{};
    return run_normals(cloud, opt.k, opt.threads, normals);
  });
  std::vector<harness::Vec3> out(n);
  double check = 0;  // mean |n_z|
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = {normals[i].normal_x, normals[i].normal_y, normals[i].normal_z};
    check += std::abs(out[i][2]);
  }
  check /= static_cast<double>(n);
  if (!opt.out.empty()) harness::write_bin(opt.out, out);
  harness::print_json("pcl", opt, n, seconds, check);
  return 0;
}
