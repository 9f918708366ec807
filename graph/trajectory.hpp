// Trajectory: where each point of a smoothed cloud was at every step of the
// smoothing (MCMStep), and which raw point it is: what BackTrack reverses
// (Digne et al. §2, "Back propagation": each point P_t keeps P_0).
#pragma once
#include <memory>
#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

struct Trajectory {
  // steps[t]: the positions after t steps, one row per kept point (steps[0]
  // the raw positions); every step has the same rows. Shared, so the last
  // step is the smoothed cloud's own buffer.
  std::vector<std::shared_ptr<const std::vector<Vec3>>> steps;
  std::vector<Index> origin;  // per row: the raw cloud's index of the point
  double radius = 0;          // the smoothing radius r (BackTrack's PCA balls)

  std::size_t size() const { return origin.size(); }
  std::size_t stepCount() const { return steps.size(); }
  Positions at(std::size_t step) const { return *steps.at(step); }
};

template <>
const TypeInfo& typeOf<Trajectory>();

Digest digestValue(const Trajectory& trajectory);
void serializeValue(const Trajectory& trajectory, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Trajectory>, ByteReader& in);
nlohmann::json summarizeValue(const Trajectory& trajectory);
// Rows, steps and origin exactly; positions of each step within the position
// tolerance of the first step's bounding-box diagonal; the radius relatively.
CompareReport compareValues(const Trajectory& expected, const Trajectory& actual, const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Trajectory& trajectory);

}  // namespace pcflow
