// One registration function per node file (nodes/<name>.cpp), called by
// registerBuiltinNodes().
#pragma once
#include "pcflow/graph/registry.hpp"

namespace pcflow::nodes {

void addInput(Registry& registry);
void addReadPoints(Registry& registry);
void addReadMesh(Registry& registry);
void addAttachColumns(Registry& registry);
void addCrop(Registry& registry);
void addSample(Registry& registry);
void addAddNoise(Registry& registry);
void addKnn(Registry& registry);
void addRadiusGraph(Registry& registry);
void addPcaFrame(Registry& registry);
void addCurvatureEstimator(Registry& registry);
void addRobustNormal(Registry& registry);
void addRobustDenoise(Registry& registry);
void addMlsProject(Registry& registry);
void addMcmStep(Registry& registry);
void addBallPivot(Registry& registry);
void addBackTrack(Registry& registry);
void addFloaterParam(Registry& registry);
void addOrientNormals(Registry& registry);
void addCompare(Registry& registry);
void addSurfaceDistance(Registry& registry);
void addWritePoints(Registry& registry);
void addWriteMesh(Registry& registry);
void addWriteTable(Registry& registry);
void addHoleDetect(Registry& registry);
void addMlsHoleFill(Registry& registry);
void addRender(Registry& registry);

}  // namespace pcflow::nodes
