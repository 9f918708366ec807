// AabbTree::forEachOverlapCandidate against brute force on random boxes:
// every primitive whose box meets the query box is visited, and each at most
// once.
#include "pcflow/geometry/meshing/aabb_tree.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "pcflow/geometry/random.hpp"

using pcflow::AabbTree;
using pcflow::Index;
using pcflow::Vec3;

TEST_CASE("forEachOverlapCandidate visits every primitive whose box meets the query, once", "[aabb-tree]") {
  pcflow::Random rng(5, 0);
  const auto randomBox = [&](double size) {
    const Vec3 lower(rng.uniform(), rng.uniform(), rng.uniform());
    const Vec3 upper = lower + size * Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    return AabbTree::Bounds{lower, upper, (lower + upper) / 2};
  };
  std::vector<AabbTree::Bounds> boxes;
  for (int i = 0; i < 2000; ++i) boxes.push_back(randomBox(0.05));
  const AabbTree tree(boxes);
  const auto meet = [](const AabbTree::Bounds& p, const AabbTree::Bounds& q) {
    return (p.lower.array() <= q.upper.array()).all() && (q.lower.array() <= p.upper.array()).all();
  };
  std::size_t found = 0, missed = 0, repeated = 0, visitedTotal = 0;
  for (int query = 0; query < 200; ++query) {
    const AabbTree::Bounds box = randomBox(0.2);
    std::vector<int> visits(boxes.size(), 0);
    tree.forEachOverlapCandidate(box.lower, box.upper, [&](Index i) { ++visits[i]; });
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      repeated += visits[i] > 1;
      if (meet(boxes[i], box)) {
        missed += visits[i] == 0;
        ++found;
      }
      visitedTotal += static_cast<std::size_t>(visits[i]);
    }
  }
  CHECK(missed == 0);
  CHECK(repeated == 0);
  CHECK(found > 300);                             // the queries meet boxes (about 3 each)
  CHECK(visitedTotal < 200 * boxes.size() / 20);  // and the tree prunes
  int none = 0;
  AabbTree(std::vector<AabbTree::Bounds>{}).forEachOverlapCandidate(Vec3::Zero(), Vec3::Ones(), [&](Index) { ++none; });
  CHECK(none == 0);
}
