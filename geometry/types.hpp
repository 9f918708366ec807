// Plain types shared by every algorithm in geometry/.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace pcflow {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Index of a point in a cloud. 32 bits: neighbor lists of 10^7 points with
// k = 16 then take 640 MB instead of 1.3 GB.
using Index = std::uint32_t;

// A cloud's positions as algorithms see them: borrowed, never owned.
using Positions = std::span<const Vec3>;

}  // namespace pcflow
