// orientByMst and orientTowardViewpoint against shapes whose outward normals
// are known: every sign recovered on a sphere, a torus and an ellipsoid from
// scrambled signs, each of two disjoint spheres seeded on its own, undefined
// normals counted and left alone.
#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

// The exact normals with a random half of them negated.
std::vector<Vec3> scrambled(const std::vector<Vec3>& normals, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> out = normals;
  for (Vec3& n : out)
    if (rng() & 1) n = -n;
  return out;
}

double agreement(const std::vector<Vec3>& normals, const std::vector<Vec3>& truth) {
  std::size_t agree = 0;
  for (std::size_t i = 0; i < normals.size(); ++i) agree += normals[i].dot(truth[i]) > 0 ? 1 : 0;
  return static_cast<double>(agree) / static_cast<double>(normals.size());
}

}  // namespace

TEST_CASE("orientByMst recovers the outward sign of every exact normal on closed shapes", "[orientation]") {
  for (Shape shape : {Shape::sphere, Shape::torus, Shape::ellipsoid}) {
    INFO(shapeName(shape));
    const SampledShape sample = sampleShape({.shape = shape, .count = 20000, .seed = 1});
    const NeighborLists knn = knnAll(sample.positions, {.k = 16});
    const Orientation oriented = orientByMst(sample.positions, scrambled(sample.normal, 2), knn);
    // seeded at the highest point with its normal turned up: outward
    CHECK(agreement(oriented.normals, sample.normal) == 1.0);
    CHECK(oriented.components == 1);
    CHECK(oriented.unoriented == 0);
  }
}

TEST_CASE("orientByMst orients PCA normals of a noise-free sphere outward", "[orientation]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 20000, .seed = 3});
  const NeighborLists knn = knnAll(sphere.positions, {.k = 16});
  const PcaFrames frames = pcaFrames(sphere.positions, knn);
  const Orientation oriented = orientByMst(sphere.positions, frames.normal, knn);
  CHECK(agreement(oriented.normals, sphere.normal) == 1.0);
}

TEST_CASE("orientByMst seeds each of two disjoint spheres, or keeps a given seed's sign", "[orientation]") {
  SampledShape a = sampleShape({.shape = Shape::sphere, .count = 5000, .seed = 4});
  const SampledShape b = sampleShape({.shape = Shape::sphere, .count = 5000, .seed = 5});
  std::vector<Vec3> points = a.positions, truth = a.normal;
  for (std::size_t i = 0; i < b.positions.size(); ++i) {
    points.push_back(b.positions[i] + Vec3(5, 0, -1));  // lower, so each has its own top
    truth.push_back(b.normal[i]);
  }
  const NeighborLists knn = knnAll(points, {.k = 16});
  const std::vector<Vec3> normals = scrambled(truth, 6);
  const Orientation oriented = orientByMst(points, normals, knn);
  CHECK(oriented.components == 2);
  CHECK(agreement(oriented.normals, truth) == 1.0);
  // a seed keeps its sign: seeded with an inward normal, its sphere turns inward
  std::vector<Vec3> inwardSeed = normals;
  inwardSeed[0] = -truth[0];
  const Orientation seeded = orientByMst(points, inwardSeed, knn, 0);
  for (std::size_t i = 0; i < 5000; ++i) CHECK(seeded.normals[i].dot(truth[i]) < 0);
  for (std::size_t i = 5000; i < points.size(); ++i) CHECK(seeded.normals[i].dot(truth[i]) > 0);
}

TEST_CASE("orientation leaves zero and NaN normals alone and counts them", "[orientation][bad_input]") {
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 2000, .seed = 7});
  std::vector<Vec3> normals = scrambled(sphere.normal, 8);
  normals[10] = Vec3::Zero();
  normals[20] = Vec3::Constant(std::nan(""));
  const NeighborLists knn = knnAll(sphere.positions, {.k = 16});
  const Orientation oriented = orientByMst(sphere.positions, normals, knn);
  CHECK(oriented.unoriented == 2);
  CHECK(oriented.normals[10] == Vec3::Zero());
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (i != 10 && i != 20) CHECK(oriented.normals[i].dot(sphere.normal[i]) > 0);
  CHECK_THROWS_AS(orientByMst(sphere.positions, normals, knn, 10), std::invalid_argument);  // seed without a normal
  CHECK_THROWS_AS(orientByMst(sphere.positions, std::span<const Vec3>(normals).first(5), knn), std::invalid_argument);
  CHECK(orientTowardViewpoint(sphere.positions, normals, Vec3::Zero()).unoriented == 2);
}

TEST_CASE("orientTowardViewpoint turns every normal to the viewpoint", "[orientation]") {
  // a sphere seen from its centre: every normal turns inward
  const SampledShape sphere = sampleShape({.shape = Shape::sphere, .count = 2000, .seed = 9});
  const Orientation oriented = orientTowardViewpoint(sphere.positions, scrambled(sphere.normal, 10), Vec3::Zero());
  CHECK(agreement(oriented.normals, sphere.normal) == 0.0);
  // a plane seen from above: every normal up
  const SampledShape plane = sampleShape({.shape = Shape::plane, .count = 2000, .seed = 11});
  const Orientation up = orientTowardViewpoint(plane.positions, scrambled(plane.normal, 12), Vec3(0, 0, 10));
  CHECK(agreement(up.normals, plane.normal) == 1.0);
}

TEST_CASE("orientLike turns normals and their signed lengths to the reference's side", "[orientation]") {
  std::vector<Vec3> normals{{0, 0, 1}, {0, 0, -1}, {0, 0, 0}, {1, 0, 0}};
  std::vector<double> lengths{0.5, 0.25, 0.0, -1.0};
  const std::vector<Vec3> reference{{0, 0, 1}, {0, 0.1, 1}, {0, 0, 1}, {0, 0, 0}};
  CHECK(orientLike(normals, lengths, reference) == 1);
  CHECK(normals == std::vector<Vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}});  // zero ones left alone
  CHECK(lengths == std::vector<double>{0.5, -0.25, 0.0, -1.0});
  CHECK_THROWS_AS(orientLike(normals, lengths, std::vector<Vec3>(2)), std::invalid_argument);
}
