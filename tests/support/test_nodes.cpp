#include "support/test_nodes.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include <unistd.h>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/builtin.hpp"

namespace pcflow::test {
namespace {

std::mutex countsMutex;
std::map<std::string, int> counts;

void counted(const std::string& type) {
  std::lock_guard lock(countsMutex);
  ++counts[type];
}

PointCloud mapX(const PointCloud& cloud, const std::function<double(double)>& f) {
  std::vector<Vec3> positions(cloud.positions().begin(), cloud.positions().end());
  for (auto& p : positions) p.x() = f(p.x());
  return cloud.withPositions(std::move(positions));
}

struct Meeting {
  std::mutex mutex;
  std::condition_variable arrived;
  int present = 0;
} meeting;

void addTestNodes(Registry& registry) {
  const TypeInfo& cloud = typeOf<PointCloud>();
  registry.add(NodeSpec("Line", "test source").output("points", cloud)
                   .param(Param::real("value").def(0.0)).param(Param::integer("n").def(10).min(1)),
               [](NodeContext& context) {
                 counted("Line");
                 std::vector<Vec3> positions;
                 for (std::int64_t i = 0; i < context.integer("n"); ++i)
                   positions.emplace_back(context.real("value"), static_cast<double>(i), 0.0);
                 context.set("points", PointCloud(std::move(positions)));
               });
  registry.add(NodeSpec("Offset", "test: x += dx").input("points", cloud).output("points", cloud)
                   .param(Param::real("dx").def(1.0)),
               [](NodeContext& context) {
                 counted("Offset");
                 const double dx = context.real("dx");
                 context.set("points", mapX(context.in<PointCloud>("points"), [dx](double x) { return x + dx; }));
               });
  registry.add(NodeSpec("Clamp", "test: x = min(x, max)").input("points", cloud).output("points", cloud)
                   .param(Param::real("max").def(100.0)),
               [](NodeContext& context) {
                 counted("Clamp");
                 const double high = context.real("max");
                 context.set("points", mapX(context.in<PointCloud>("points"), [high](double x) { return std::min(x, high); }));
               });
  registry.add(NodeSpec("Merge", "test: a then b").input("a", cloud).input("b", cloud).output("points", cloud),
               [](NodeContext& context) {
                 counted("Merge");
                 std::vector<Vec3> positions(context.in<PointCloud>("a").positions().begin(),
                                             context.in<PointCloud>("a").positions().end());
                 for (const Vec3& p : context.in<PointCloud>("b").positions()) positions.push_back(p);
                 context.set("points", PointCloud(std::move(positions)));
               });
  registry.add(NodeSpec("Slow", "test: waits, cancellable").input("points", cloud).output("points", cloud)
                   .param(Param::real("seconds").def(1.0)),
               [](NodeContext& context) {
                 counted("Slow");
                 const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(context.real("seconds"));
                 const ProgressFn progress = context.progress(1000);
                 while (std::chrono::steady_clock::now() < until) {
                   progress(1);
                   std::this_thread::sleep_for(std::chrono::milliseconds(2));
                 }
                 context.set("points", context.in<PointCloud>("points"));
               });
  registry.add(NodeSpec("Fail", "test: throws").input("points", cloud).output("points", cloud),
               [](NodeContext&) {
                 counted("Fail");
                 throw std::runtime_error("boom");
               });
  registry.add(NodeSpec("Noise", "test: nondeterministic").nondeterministic().output("points", cloud)
                   .param(Param::integer("n").def(10)),
               [](NodeContext& context) {
                 counted("Noise");
                 std::random_device device;
                 std::vector<Vec3> positions;
                 for (std::int64_t i = 0; i < context.integer("n"); ++i)
                   positions.emplace_back(static_cast<double>(device()), 0.0, 0.0);
                 context.set("points", PointCloud(std::move(positions)));
               });
  registry.add(NodeSpec("Meet", "test: two must run together").input("points", cloud).output("points", cloud)
                   .param(Param::integer("tag").def(0)),
               [](NodeContext& context) {
                 counted("Meet");
                 std::unique_lock lock(meeting.mutex);
                 ++meeting.present;
                 meeting.arrived.notify_all();
                 if (!meeting.arrived.wait_for(lock, std::chrono::seconds(10), [] { return meeting.present >= 2; }))
                   throw std::runtime_error("the other Meet node never ran concurrently");
                 context.set("points", context.in<PointCloud>("points"));
               });
}

}  // namespace

const Registry& testRegistry() {
  static const Registry registry = [] {
    Registry built;
    registerBuiltinNodes(built);
    addTestNodes(built);
    return built;
  }();
  return registry;
}

int executions(const std::string& type) {
  std::lock_guard lock(countsMutex);
  return counts[type];
}

void resetExecutions() {
  std::lock_guard lock(countsMutex);
  counts.clear();
  std::lock_guard meet(meeting.mutex);
  meeting.present = 0;
}

}  // namespace pcflow::test
