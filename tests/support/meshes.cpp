#include "support/meshes.hpp"

#include <sstream>

#include "support/files.hpp"

namespace pcflow::test {

TriangleArrays cubeMesh(double h) {
  TriangleArrays cube;
  for (int v = 0; v < 8; ++v) cube.vertices.emplace_back(v & 1 ? h : -h, v & 2 ? h : -h, v & 4 ? h : -h);
  // Each face as a quad (a, b, c, d), counter-clockwise seen from outside.
  const std::array<std::array<Index, 4>, 6> quads = {
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& q : quads) {
    cube.triangles.push_back({q[0], q[1], q[2]});
    cube.triangles.push_back({q[0], q[2], q[3]});
  }
  return cube;
}

TriangleArrays gridMesh(int n) {
  TriangleArrays grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.vertices.emplace_back(double(i) / n, double(j) / n, 0.0);
  const auto at = [&](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      grid.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      grid.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return grid;
}

void writeOff(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
              const std::vector<std::array<Index, 3>>& triangles) {
  std::ostringstream text;
  text.precision(17);
  text << "OFF\n" << vertices.size() << " " << triangles.size() << " 0\n";
  for (const Vec3& p : vertices) text << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& f : triangles) text << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  writeFile(file, text.str());
}

}  // namespace pcflow::test
