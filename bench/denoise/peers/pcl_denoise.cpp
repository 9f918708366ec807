// PCL peer harness for the denoising benchmark.
//
//   pcl_denoise mls POINTS.bin --out OUT.bin --radius R [--normals-out NORMALS.bin]
//               [--threads T] [--k K] [--repeats R]
//
// The .bin points (float64) are converted to a pcl::PointCloud<pcl::PointXYZ>
// (float32) before timing. Library calls timed ("seconds"), each repeat with a
// fresh object:
//   mls : pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> with
//         setInputCloud, setSearchMethod(pcl::search::KdTree), setSearchRadius(R)
//         (which also sets the Gaussian parameter to R^2, PCL's default),
//         setPolynomialOrder(2), setComputeNormals(true), setUpsamplingMethod(NONE),
//         setProjectionMethod(SIMPLE) (PCL's default: along the plane normal to
//         the polynomial at the origin), setNumberOfThreads(T), process()
//         (which builds the tree).
//
// MLS is a radius method: the run script passes R = s*sqrt(K/pi) for a cloud of
// spacing s, a disc of about K points. --k is only recorded (and bounds the
// cloud size from below). The output rows come back grouped by OpenMP thread;
// getCorrespondingIndices() maps them to input rows. MLS skips points with fewer
// than 3 neighbors within R: those are "dropped" and keep their input position.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <omp.h>

#include "denoise_harness.hpp"

// Returns the seconds of MLS, tree construction included.
static double run_mls(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double radius, int threads,
                      pcl::PointCloud<pcl::PointNormal>& output, pcl::PointIndices& source_rows) {
  const auto t0 = harness::Clock::now();
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(2);
  mls.setComputeNormals(true);
  mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal>::NONE);
  mls.setProjectionMethod(pcl::MLSResult::SIMPLE);
  mls.setNumberOfThreads(static_cast<unsigned int>(threads));
  mls.process(output);
  const double s = harness::seconds_since(t0);
  source_rows = *mls.getCorrespondingIndices();
  return s;
}

int main(int argc, char** argv) {
  const denoise::Tool_spec spec{
      "pcl_denoise",
      {"mls"},
      {{"--radius", "R  search radius and Gaussian kernel width (required; R = s*sqrt(K/pi) for spacing s)"}}};
  const denoise::Options opt = denoise::parse_args(argc, argv, spec);
  if (!opt.extra.count("--radius")) harness::fail("mls needs --radius R");
  const double radius = denoise::positive_number(opt, "--radius", 0);
  omp_set_num_threads(opt.threads);

  const std::vector<denoise::Vec3> raw = denoise::read_input(opt);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(raw.size());
  for (const auto& p : raw)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));

  pcl::PointCloud<pcl::PointNormal> output;
  pcl::PointIndices source_rows;
  std::vector<double> seconds;
  for (int r = 0; r < opt.repeats; ++r) {
    output = pcl::PointCloud<pcl::PointNormal>{};
    seconds.push_back(run_mls(cloud, radius, opt.threads, output, source_rows));
  }
  if (source_rows.indices.size() != output.size())
    harness::fail("MLS returned " + std::to_string(output.size()) + " points but " +
                  std::to_string(source_rows.indices.size()) + " corresponding indices");

  std::vector<denoise::Vec3> positions(output.size()), normals(output.size());
  std::vector<std::size_t> source_row(output.size());
  for (std::size_t j = 0; j < output.size(); ++j) {
    const auto& q = output[j];
    positions[j] = {q.x, q.y, q.z};
    normals[j] = {q.normal_x, q.normal_y, q.normal_z};
    source_row[j] = static_cast<std::size_t>(source_rows.indices[j]);
  }
  const denoise::Rows rows = denoise::rows_in_input_order(raw, source_row, positions, normals);
  denoise::write_outputs(opt, rows);
  denoise::print_json("pcl", opt, raw.size(), seconds, {}, rows.dropped,
                      {{"radius", radius}, {"polynomial_order", 2}});
  return 0;
}
