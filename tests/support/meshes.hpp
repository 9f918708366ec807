// Small triangle meshes with known geometry, and OFF files of them, for the
// tests of mesh sampling and of the nodes that read meshes.
#pragma once
#include <array>
#include <filesystem>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow::test {

struct TriangleArrays {
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;
};

// The surface of [-h, h]^3 as 12 triangles, oriented outward; vertex v is
// the corner with coordinate k at +h when bit k of v is set.
TriangleArrays cubeMesh(double h);

// The square [0, 1]^2 in z = 0 as an n × n grid of quads, two triangles
// each, normal +z.
TriangleArrays gridMesh(int n);

// An OFF file of the triangles, coordinates written round-trip exact.
void writeOff(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
              const std::vector<std::array<Index, 3>>& triangles);

}  // namespace pcflow::test
