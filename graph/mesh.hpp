// Mesh: an OpenMesh triangle mesh (the connectivity) with named vertex and
// face columns beside it, typed like PointCloud's (Column: u8, i32, f32,
// f64). The vertex column `origin` (i32) holds, per vertex, the index of the
// point it stands for: in the raw cloud for BackTrack and BallPivot, in the
// file for ReadMesh. The TriMesh and every column buffer are shared and
// immutable, so adding a column copies neither the connectivity nor the
// other columns.
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// What Mesh::fromArrays does with a triangle that would make the mesh
// non-manifold (a third face on an edge, an orientation flipped against a
// neighbour): reject it (std::invalid_argument), or keep it on copies of its
// three vertices (as OpenMesh's own readers do). Copies take every vertex
// column's row from the vertex they copy, and `origin` then maps every
// vertex, copies included, to its source index. Or drop it (a mesher whose
// own checks are edge-manifold, when OpenMesh's vertex rules refuse a face).
enum class NonManifoldFaces { reject, duplicateVertices, drop };

struct MeshBuildOptions {
  std::vector<Index> origin{};          // empty, or one index per vertex: the `origin` column
  std::vector<Column> vertexColumns{};  // one row per vertex (an `origin` here instead of above)
  std::vector<Column> faceColumns{};    // one row per triangle
  NonManifoldFaces nonManifold = NonManifoldFaces::reject;
};

class Mesh {
 public:
  using NonManifold = NonManifoldFaces;
  static constexpr std::string_view kOrigin = "origin";

  Mesh();
  explicit Mesh(TriMesh mesh, std::vector<Column> vertexColumns = {}, std::vector<Column> faceColumns = {});
  // From plain arrays: vertices and triangles (vertex indices), the columns
  // of `options`; *duplicated counts the triangles kept on copies (dropped,
  // with NonManifold::drop).
  static Mesh fromArrays(const std::vector<Vec3>& vertices, const std::vector<std::array<Index, 3>>& triangles,
                         MeshBuildOptions options = {}, std::size_t* duplicated = nullptr);
  // An `origin` column; std::invalid_argument for an index past i32's range.
  static Column originColumn(std::span<const Index> origin);

  const TriMesh& triMesh() const { return *mesh_; }
  std::size_t vertexCount() const { return mesh_->n_vertices(); }
  std::size_t faceCount() const { return mesh_->n_faces(); }
  std::vector<Vec3> vertices() const;
  std::vector<std::array<Index, 3>> triangles() const;
  // Closed loops of boundary edges: the holes (and outer borders) of the mesh.
  std::size_t boundaryLoopCount() const;

  // Columns, sorted by name: one row per vertex, one row per face.
  const std::vector<Column>& vertexColumns() const { return vertexColumns_; }
  const std::vector<Column>& faceColumns() const { return faceColumns_; }
  const Column* findVertexColumn(std::string_view name) const;
  const Column* findFaceColumn(std::string_view name) const;
  // The `origin` column's indices (never negative); empty without one.
  std::span<const std::int32_t> origin() const;

  // A mesh sharing this one's connectivity and columns, with `column` added
  // or replaced; std::invalid_argument unless it has vertexCount() (or
  // faceCount()) rows, and for an `origin` that is not one i32 >= 0 a row.
  Mesh withVertexColumn(Column column) const;
  Mesh withFaceColumn(Column column) const;

 private:
  std::shared_ptr<const TriMesh> mesh_;
  std::vector<Column> vertexColumns_, faceColumns_;
};

template <>
const TypeInfo& typeOf<Mesh>();

Digest digestValue(const Mesh& mesh);
void serializeValue(const Mesh& mesh, ByteWriter& out);
std::shared_ptr<const void> deserializeValue(TypeTag<Mesh>, ByteReader& in);
nlohmann::json summarizeValue(const Mesh& mesh);
// Counts, vertex and face column names; then vertices paired by `origin`
// (when both name each vertex once) or by position, their positions and
// vertex columns; the faces as sets of triangles in the expected mesh's
// numbering, each rotated to start at its smallest corner (orientation
// kept); and the face columns of paired faces.
CompareReport compareValues(const Mesh& expected, const Mesh& actual, const CompareTolerance& tolerance);
std::size_t byteSizeOf(const Mesh& mesh);

}  // namespace pcflow
