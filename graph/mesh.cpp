#include "pcflow/graph/mesh.hpp"

#include <algorithm>
#include <mutex>
#include <sstream>

#include "pcflow/geometry/kd_tree.hpp"

namespace pcflow {

Mesh::Mesh(TriMesh mesh, std::vector<Index> origin) : mesh_(std::move(mesh)), origin_(std::move(origin)) {
  if (!origin_.empty() && origin_.size() != mesh_.n_vertices())
    throw std::invalid_argument("mesh origin has " + std::to_string(origin_.size()) + " entries for " +
                                std::to_string(mesh_.n_vertices()) + " vertices");
}

Mesh Mesh::fromArrays(const std::vector<Vec3>& vertices, const std::vector<std::array<Index, 3>>& triangles,
                      std::vector<Index> origin, NonManifold policy, std::size_t* duplicated) {
  // pcflow reports rejected faces itself; OpenMesh's own log would print one
  // line per face to stderr
  static std::once_flag quiet;
  std::call_once(quiet, [] { omerr().disable(); });
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(vertices.size());
  for (const Vec3& v : vertices) handles.push_back(mesh.add_vertex(TriMesh::Point(v.x(), v.y(), v.z())));
  for (const auto& triangle : triangles) {
    for (Index corner : triangle)
      if (corner >= vertices.size()) throw std::invalid_argument("triangle refers to a missing vertex");
    // OpenMesh's add_face asserts (aborts the process) on a repeated corner,
    // so a corrupt cache entry or a bad caller must be stopped here.
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2])
      throw std::invalid_argument("triangle (" + std::to_string(triangle[0]) + ", " + std::to_string(triangle[1]) +
                                  ", " + std::to_string(triangle[2]) + ") repeats a vertex");
    const auto face = mesh.add_face(handles[triangle[0]], handles[triangle[1]], handles[triangle[2]]);
    if (!face.is_valid() && policy == NonManifold::duplicateVertices) {
      if (origin.empty())
        for (std::size_t i = 0; i < vertices.size(); ++i) origin.push_back(static_cast<Index>(i));
      std::array<TriMesh::VertexHandle, 3> copies;
      for (std::size_t c = 0; c < 3; ++c) {
        const Vec3& v = vertices[triangle[c]];
        copies[c] = mesh.add_vertex(TriMesh::Point(v.x(), v.y(), v.z()));
        origin.push_back(origin[triangle[c]]);
      }
      mesh.add_face(copies[0], copies[1], copies[2]);  // an isolated triangle: always valid
      if (duplicated) ++*duplicated;
      continue;
    }
    if (!face.is_valid())
      throw std::invalid_argument("triangle (" + std::to_string(triangle[0]) + ", " + std::to_string(triangle[1]) +
                                  ", " + std::to_string(triangle[2]) + ") would make the mesh non-manifold");
  }
  return Mesh(std::move(mesh), std::move(origin));
}

std::vector<Vec3> Mesh::vertices() const {
  std::vector<Vec3> result;
  result.reserve(mesh_.n_vertices());
  for (auto vertex : mesh_.vertices()) {
    const auto& p = mesh_.point(vertex);
    result.emplace_back(p[0], p[1], p[2]);
  }
  return result;
}

std::vector<std::array<Index, 3>> Mesh::triangles() const {
  std::vector<std::array<Index, 3>> result;
  result.reserve(mesh_.n_faces());
  for (auto face : mesh_.faces()) {
    std::array<Index, 3> corners{};
    std::size_t c = 0;
    for (auto vertex : mesh_.fv_range(face)) corners[c++] = static_cast<Index>(vertex.idx());
    result.push_back(corners);
  }
  return result;
}

std::size_t Mesh::boundaryLoopCount() const {
  std::vector<bool> visited(mesh_.n_halfedges(), false);
  std::size_t loops = 0;
  for (auto start : mesh_.halfedges()) {
    if (!mesh_.is_boundary(start) || visited[static_cast<std::size_t>(start.idx())]) continue;
    ++loops;
    auto halfedge = start;
    do {
      visited[static_cast<std::size_t>(halfedge.idx())] = true;
      halfedge = mesh_.next_halfedge_handle(halfedge);
    } while (halfedge != start && !visited[static_cast<std::size_t>(halfedge.idx())]);
  }
  return loops;
}

// ---- TypeInfo -------------------------------------------------------------

template <>
const TypeInfo& typeOf<Mesh>() {
  static const TypeInfoFor<Mesh> info("Mesh");
  return info;
}

void serializeValue(const Mesh& mesh, ByteWriter& out) {
  const auto vertices = mesh.vertices();
  const auto triangles = mesh.triangles();
  out.array(std::span<const Vec3>(vertices));
  out.array(std::span<const std::array<Index, 3>>(triangles));
  out.array(std::span<const Index>(mesh.origin()));
}

Digest digestValue(const Mesh& mesh) {
  ByteWriter bytes;
  serializeValue(mesh, bytes);
  Hasher hasher;
  hasher.text("Mesh").text(bytes.bytes());
  return hasher.finish();
}

std::shared_ptr<const void> deserializeValue(TypeTag<Mesh>, ByteReader& in) {
  const auto vertices = in.array<Vec3>();
  const auto triangles = in.array<std::array<Index, 3>>();
  auto origin = in.array<Index>();
  try {
    return std::make_shared<const Mesh>(Mesh::fromArrays(vertices, triangles, std::move(origin)));
  } catch (const std::invalid_argument& error) {
    throw CorruptData(std::string("stored mesh is invalid: ") + error.what());
  }
}

nlohmann::json summarizeValue(const Mesh& mesh) {
  nlohmann::json summary = {{"vertices", mesh.vertexCount()},
                            {"faces", mesh.faceCount()},
                            {"boundary_loops", mesh.boundaryLoopCount()}};
  const auto vertices = mesh.vertices();
  if (!vertices.empty()) {
    Vec3 low = vertices[0], high = vertices[0];
    for (const Vec3& v : vertices) {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    summary["bbox_min"] = {low.x(), low.y(), low.z()};
    summary["bbox_max"] = {high.x(), high.y(), high.z()};
  }
  return summary;
}

// Largest distance from a vertex of `from` to the nearest vertex of `to`.
static double oneSidedHausdorff(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  if (from.empty() || to.empty()) return 0;
  const KdTree tree(to);
  std::vector<Index> index;
  std::vector<double> sqDistance;
  double worst = 0;
  for (const Vec3& v : from) {
    tree.knn(v, 1, index, sqDistance);
    worst = std::max(worst, sqDistance.front());
  }
  return std::sqrt(worst);
}

CompareReport compareValues(const Mesh& expected, const Mesh& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.vertexCount() != actual.vertexCount() || expected.faceCount() != actual.faceCount() ||
      expected.boundaryLoopCount() != actual.boundaryLoopCount()) {
    report.fail("mesh counts: expected " + summarizeValue(expected).dump() + ", got " +
                summarizeValue(actual).dump());
    return report;
  }
  // Vertex-set Hausdorff distance, relative to the bounding-box diagonal.
  const auto a = expected.vertices();
  const auto b = actual.vertices();
  Vec3 low = a.empty() ? Vec3::Zero() : a[0], high = low;
  for (const Vec3& v : a) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  const double diagonal = std::max((high - low).norm(), std::numeric_limits<double>::min());
  const double hausdorff = std::max(oneSidedHausdorff(a, b), oneSidedHausdorff(b, a)) / diagonal;
  if (!(hausdorff <= tolerance.position)) {
    // %g, not std::to_string's fixed 6 decimals: at the default tolerance
    // (1e-9) both numbers printed as "0.000000"
    std::ostringstream line;
    line << "mesh vertices: Hausdorff distance " << hausdorff << " x diagonal exceeds " << tolerance.position;
    report.fail(line.str());
  }
  return report;
}

std::size_t byteSizeOf(const Mesh& mesh) {
  return mesh.vertexCount() * (sizeof(Vec3) + sizeof(Index)) + mesh.faceCount() * 3 * sizeof(Index);
}

}  // namespace pcflow
