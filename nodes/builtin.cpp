#include "pcflow/nodes/builtin.hpp"

#include "pcflow/nodes/node_list.hpp"

namespace pcflow {

void registerBuiltinNodes(Registry& registry) {
  nodes::addInput(registry);
  nodes::addReadPoints(registry);
  nodes::addReadMesh(registry);
  nodes::addAttachColumns(registry);
  nodes::addCrop(registry);
  nodes::addSample(registry);
  nodes::addAddNoise(registry);
  nodes::addKnn(registry);
  nodes::addRadiusGraph(registry);
  nodes::addPcaFrame(registry);
  nodes::addOrientNormals(registry);
  nodes::addCurvatureEstimator(registry);
  nodes::addRobustNormal(registry);
  nodes::addRobustDenoise(registry);
  nodes::addMlsProject(registry);
  nodes::addMcmStep(registry);
  nodes::addBackTrack(registry);
  nodes::addBallPivot(registry);
  nodes::addFloaterParam(registry);
  nodes::addCompare(registry);
  nodes::addSurfaceDistance(registry);
  nodes::addWritePoints(registry);
  nodes::addWriteMesh(registry);
  nodes::addWriteTable(registry);
  nodes::addHoleDetect(registry);
  nodes::addMlsHoleFill(registry);
  nodes::addRender(registry);
}

}  // namespace pcflow
