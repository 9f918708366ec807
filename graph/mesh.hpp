// Mesh: an OpenMesh triangle mesh with, per vertex, the index of the raw
// point it stands for (`origin`), as BackTrack and BallPivot produce.
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

class Mesh {
 public:
  Mesh() = default;
  // `origin` is empty, or has one raw-cloud index per vertex.
  explicit Mesh(TriMesh mesh, std::vector<Index> origin = {});
  // What fromArrays does with a triangle that would make the mesh
  // non-manifold (a third face on an edge, an orientation flipped against a
  // neighbour): reject it (std::invalid_argument), or keep it on copies of
  // its three vertices (as OpenMesh's own readers do), counted in *duplicated;
  // `origin` then maps every vertex, copies included, to its source index.
  enum class NonManifold { reject, duplicateVertices };
  // From plain arrays: vertices and triangles (vertex indices).
  static Mesh fromArrays(const std::vector<Vec3>& vertices, const std::vector<std::array<Index, 3>>& triangles,
                         std::vector<Index> origin = {}, NonManifold policy = NonManifold::reject,
                         std::size_t* duplicated = nullptr);

  const TriMesh& triMesh() const { return mesh_; }
  const std::vector<Index>& origin() const { return origin_; }
  std::size_t vertexCount() const { return mesh_.n_vertices(); }
  std::size_t faceCount() const { return mesh_.n_faces(); }
  std::vector<Vec3> vertices() const;
  std::vector<std::array<Index, 3>> triangles() const;
  // Closed loops of boundary edges: the holes (and outer borders) of the mesh.
  std::size_t boundaryLoopCount() const;

 private:
  TriMesh mesh_;
  std::vector<Index> origin_;
};

template <>
const TypeInfo& typeOf<Mesh>();

Digest digestValue(const Mesh& mesh);
void serializeValue(const Mesh& mesh, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Mesh>, ByteReader& in);
nlohmann::json summarizeValue(const Mesh& mesh);
CompareReport compareValues(const Mesh& expected, const Mesh& actual, const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Mesh& mesh);

}  // namespace pcflow
