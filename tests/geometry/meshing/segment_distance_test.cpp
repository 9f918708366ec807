// SegmentSetDistance (and the AabbTree under it): the exact minimum over all
// segments, as brute force gives it, with and without segments.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "pcflow/geometry/meshing/mesh_distance.hpp"
#include "pcflow/geometry/meshing/segment_distance.hpp"
#include "pcflow/geometry/random.hpp"

using pcflow::Index;
using pcflow::Vec3;

TEST_CASE("SegmentSetDistance is the brute-force minimum over the segments", "[mesh-distance]") {
  pcflow::Random rng(7, 0);
  const auto point = [&](double half) {
    return Vec3(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
  };
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 2>> segments;
  for (int s = 0; s < 500; ++s) {
    const Vec3 a = point(1);
    vertices.push_back(a);
    vertices.push_back(a + point(0.1));
    segments.push_back({static_cast<Index>(2 * s), static_cast<Index>(2 * s + 1)});
  }
  segments.push_back({7, 7});  // a point is a segment of length 0
  const pcflow::SegmentSetDistance distance(vertices, segments);
  CHECK(distance.segmentCount() == 501);
  bool same = true;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p = point(1.5);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& s : segments)
      brute = std::min(brute, (pcflow::closestPointOnSegment(p, vertices[s[0]], vertices[s[1]]) - p).norm());
    same = same && distance.distance(p) == brute;
  }
  CHECK(same);
  CHECK(std::isnan(distance.distance(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0))));
}

TEST_CASE("SegmentSetDistance without segments is infinite, and bad segments are rejected", "[mesh-distance]") {
  const pcflow::SegmentSetDistance none({Vec3::Zero()}, {});
  CHECK(none.distance(Vec3(1, 2, 3)) == std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(pcflow::SegmentSetDistance({Vec3::Zero()}, {{0, 1}}),
                    Catch::Contains("segment 0 ends at vertex 1, but there are 1 vertices"));
  CHECK_THROWS_WITH(pcflow::SegmentSetDistance({Vec3::Zero(), Vec3::Constant(std::nan(""))}, {{0, 1}}),
                    Catch::Contains("vertex 1 is not finite"));
}
