// Progress and cancellation of the long entry points: each reports items
// that sum to its documented total, in calls frequent enough to cancel by
// (no call covers more than a batch of serial steps), and a listener that
// throws stops it at once, the serial ones with no further call.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <vector>

#include "pcflow/geometry/curvature/curvature_estimation.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/normals/orientation.hpp"
#include "pcflow/geometry/normals/pca_frames.hpp"
#include "pcflow/geometry/smoothing/projection_filter.hpp"
#include "pcflow/geometry/normals/scale_space_orientation.hpp"
#include "pcflow/geometry/sampling/shapes.hpp"

using namespace pcflow;

namespace {

struct Stop {};

// What an algorithm told its listener. The listener throws at call number
// cancelAtCall, or at the first call that brings the items to cancelAtItems
// (0: never); every later call is counted as work after the request.
struct CancelAt {
  std::size_t call = 0;
  std::size_t items = 0;
};

struct Probe {
  explicit Probe(CancelAt cancel = {}) : cancelAtCall(cancel.call), cancelAtItems(cancel.items) {}
  std::size_t cancelAtCall;
  std::size_t cancelAtItems;
  std::mutex mutex;
  std::vector<std::size_t> items;  // per call, in call order
  std::size_t sum = 0;
  bool stopped = false;
  std::size_t callsAfterStop = 0;

  ProgressFn listener() {
    return [this](std::size_t done) {
      std::lock_guard lock(mutex);
      if (stopped) {
        ++callsAfterStop;
        throw Stop{};
      }
      items.push_back(done);
      sum += done;
      stopped = items.size() == cancelAtCall || (cancelAtItems && sum >= cancelAtItems);
      if (stopped) throw Stop{};
    };
  }
  std::size_t total() const { return sum; }
  std::size_t largest() const { return items.empty() ? 0 : *std::max_element(items.begin(), items.end()); }
};

struct Torus {
  SampledShape sample = sampleShape({.shape = Shape::torus, .count = 30000, .seed = 3});
  NeighborLists knn = knnAll(sample.positions, {.k = 12});
  std::vector<Vec3> normals = pcaFrames(sample.positions, knn).normal;
};

const Torus& torus() {
  static const Torus shape;
  return shape;
}

}  // namespace

TEST_CASE("orientByMst reports 2n items in batches and stops when its listener throws", "[progress]") {
  const Torus& t = torus();
  const std::size_t n = t.sample.positions.size();
  const Orientation reference = orientByMst(t.sample.positions, t.normals, t.knn);

  Probe probe;
  const Orientation reported = orientByMst(t.sample.positions, t.normals, t.knn, {}, probe.listener());
  CHECK(probe.total() == orientByMstWork(n));
  CHECK(reported.normals == reference.normals);  // listening changes nothing
  // a call at least every 4096 serial steps: each reports at most that many items
  CHECK(probe.largest() <= 4096);
  CHECK(probe.items.size() >= orientByMstWork(n) / 4096);

  // cancelled in the graph's phase, then in the tree's: no call after the throw
  for (std::size_t at : {n / 2, n + n / 2}) {
    Probe cancelling({.items = at});
    CHECK_THROWS_AS(orientByMst(t.sample.positions, t.normals, t.knn, {}, cancelling.listener()), Stop);
    CHECK(cancelling.callsAfterStop == 0);
    CHECK(cancelling.total() < at + 4096);
  }
}

TEST_CASE("orientByScaleSpace reports (iterations + 3) n items and stops when its listener throws", "[progress]") {
  const Torus& t = torus();
  const std::size_t n = t.sample.positions.size();
  const ScaleSpaceOptions options{.radius = 0.08, .iterations = 2, .maxNeighbors = 32};
  const Orientation reference = orientByScaleSpace(t.sample.positions, t.normals, options);

  Probe probe;
  const Orientation reported = orientByScaleSpace(t.sample.positions, t.normals, options, probe.listener());
  CHECK(probe.total() == orientByScaleSpaceWork(n, options));
  CHECK(reported.normals == reference.normals);
  CHECK(probe.largest() <= 4096);

  // cancelled in the propagation (serial, the last n items): nothing more runs
  const std::size_t propagating = orientByScaleSpaceWork(n, options) - n + 1;
  Probe cancelling({.items = propagating});
  CHECK_THROWS_AS(orientByScaleSpace(t.sample.positions, t.normals, options, cancelling.listener()), Stop);
  CHECK(cancelling.callsAfterStop == 0);
  CHECK(cancelling.total() < propagating + 4096);
}

TEST_CASE("projectionFilter reports n items per step, and a throwing listener stops it within the running blocks",
          "[progress]") {
  const Torus& t = torus();
  const std::size_t n = t.sample.positions.size();
  Probe probe;
  projectionFilter(t.sample.positions, 0.08, 3, 32, probe.listener());
  CHECK(probe.total() == 3 * n);

  Probe cancelling({.items = n / 2});
  CHECK_THROWS_AS(projectionFilter(t.sample.positions, 0.08, 3, 32, cancelling.listener()), Stop);
  // only blocks already running finish theirs (at most 512 points, one a thread)
  CHECK(cancelling.callsAfterStop <= 64);
  CHECK(cancelling.total() < n);
}

TEST_CASE("KdTree's build gives its listener chances to cancel", "[progress]") {
  const SampledShape sample = sampleShape({.shape = Shape::sphere, .count = 200000, .seed = 5});
  Probe probe;
  const KdTree tree(sample.positions, KdTree::defaultLeafSize, probe.listener());
  CHECK(probe.items.size() >= 4);  // about 3 log2(n / 16) reads per point, a call per 2^20 reads
  CHECK(probe.total() == 0);       // the build counts no items

  Probe cancelling({.call = 1});
  CHECK_THROWS_AS(KdTree(sample.positions, KdTree::defaultLeafSize, cancelling.listener()), Stop);
  CHECK(cancelling.callsAfterStop == 0);
}

TEST_CASE("radiusAll's build and gather stop when the listener throws", "[progress]") {
  const SampledShape sample = sampleShape({.shape = Shape::sphere, .count = 200000, .seed = 5});
  Probe probe;
  radiusAll(sample.positions, 0.02, 0, true, probe.listener());
  CHECK(probe.total() == sample.positions.size());
  // the first calls are the tree's build (0 items): cancelled there, no search runs
  REQUIRE(probe.items.front() == 0);
  Probe cancelling({.call = 1});
  CHECK_THROWS_AS(radiusAll(sample.positions, 0.02, 0, true, cancelling.listener()), Stop);
  CHECK(cancelling.callsAfterStop == 0);
}

TEST_CASE("estimateCurvature gives a chance to cancel before its first estimate", "[progress]") {
  const Torus& t = torus();
  Probe probe;
  estimateCurvature(t.sample.positions, {}, t.knn, {.method = CurvatureMethod::pca, .mlsIterations = 1},
                    probe.listener());
  CHECK(probe.total() == t.sample.positions.size());
  REQUIRE(probe.items.size() >= 2);
  Probe cancelling({.call = 1});
  CHECK_THROWS_AS(estimateCurvature(t.sample.positions, {}, t.knn,
                                    {.method = CurvatureMethod::pca, .mlsIterations = 1}, cancelling.listener()),
                  Stop);
  CHECK(cancelling.callsAfterStop == 0);
  CHECK(cancelling.total() == 0);  // in the index check or the tree's build: no estimate was made
}
