#include "pcflow/graph/mesh.hpp"

#include <algorithm>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/graph/column_list.hpp"
#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/graph/compare_util.hpp"

namespace pcflow {

namespace {

void requireRows(const Column& column, std::size_t rows, const char* row, const char* rowsName) {
  if (column.rows() != rows)
    throw std::invalid_argument(std::string(row) + " column '" + column.name() + "' has " +
                                std::to_string(column.rows()) + " rows; the mesh has " + std::to_string(rows) + " " +
                                rowsName);
}

void requireOrigin(const Column& column) {
  bool valid = column.width() == 1 && column.type() == ColumnType::i32;
  if (valid)
    for (std::int32_t index : column.as<std::int32_t>()) valid = valid && index >= 0;
  if (!valid)
    throw std::invalid_argument("vertex column 'origin' must hold one i32 index >= 0 a vertex, not " +
                                std::to_string(column.width()) + " " + std::string(columnTypeName(column.type())) +
                                (column.integer() ? " values (a negative one among them?)" : " values"));
}

// The rows `rows[i]` of `column`, in that order: the columns of vertices
// fromArrays copied.
Column gatherRows(const Column& column, std::span<const Index> rows) {
  const auto width = static_cast<std::size_t>(column.width());
  ColumnValues values(column.type(), rows.size() * width);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < width; ++c) values.set(r * width + c, column.at(rows[r], static_cast<int>(c)));
  return Column::fromValues(column.name(), column.width(), std::move(values));
}

}  // namespace

Mesh::Mesh() : mesh_(std::make_shared<const TriMesh>()) {}

Mesh::Mesh(TriMesh mesh, std::vector<Column> vertexColumns, std::vector<Column> faceColumns)
    : mesh_(std::make_shared<const TriMesh>(std::move(mesh))) {
  for (auto& column : vertexColumns) *this = withVertexColumn(std::move(column));
  for (auto& column : faceColumns) *this = withFaceColumn(std::move(column));
}

Column Mesh::originColumn(std::span<const Index> origin) {
  std::vector<std::int32_t> indices(origin.size());
  for (std::size_t v = 0; v < origin.size(); ++v) {
    if (origin[v] > static_cast<Index>(std::numeric_limits<std::int32_t>::max()))
      throw std::invalid_argument("mesh origin " + std::to_string(origin[v]) + " is past the i32 range");
    indices[v] = static_cast<std::int32_t>(origin[v]);
  }
  return Column::typed(std::string(kOrigin), 1, std::move(indices));
}

Mesh Mesh::fromArrays(const std::vector<Vec3>& vertices, const std::vector<std::array<Index, 3>>& triangles,
                      MeshBuildOptions options, std::size_t* duplicated) {
  // pcflow reports rejected faces itself; OpenMesh's own log would print one
  // line per face to stderr
  static std::once_flag quiet;
  std::call_once(quiet, [] { omerr().disable(); });
  std::vector<Column> vertexColumns = std::move(options.vertexColumns);
  if (!options.origin.empty()) {
    if (options.origin.size() != vertices.size())
      throw std::invalid_argument("mesh origin has " + std::to_string(options.origin.size()) + " entries for " +
                                  std::to_string(vertices.size()) + " vertices");
    if (findColumn(vertexColumns, kOrigin))
      throw std::invalid_argument("mesh origin given both as indices and as a vertex column");
    vertexColumns.push_back(originColumn(options.origin));
  }
  // checked before copies read their rows
  for (const auto& column : vertexColumns) requireRows(column, vertices.size(), "vertex", "vertices");
  for (const auto& column : options.faceColumns) requireRows(column, triangles.size(), "face", "faces");

  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(vertices.size());
  for (const Vec3& v : vertices) handles.push_back(mesh.add_vertex(TriMesh::Point(v.x(), v.y(), v.z())));
  std::vector<Index> source;  // per vertex, the input vertex it copies (filled once there is a copy)
  for (const auto& triangle : triangles) {
    for (Index corner : triangle)
      if (corner >= vertices.size()) throw std::invalid_argument("triangle refers to a missing vertex");
    // OpenMesh's add_face asserts (aborts the process) on a repeated corner,
    // so a corrupt cache entry or a bad caller must be stopped here.
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2])
      throw std::invalid_argument("triangle (" + std::to_string(triangle[0]) + ", " + std::to_string(triangle[1]) +
                                  ", " + std::to_string(triangle[2]) + ") repeats a vertex");
    const auto face = mesh.add_face(handles[triangle[0]], handles[triangle[1]], handles[triangle[2]]);
    if (!face.is_valid() && options.nonManifold == NonManifold::duplicateVertices) {
      if (source.empty())
        for (std::size_t i = 0; i < vertices.size(); ++i) source.push_back(static_cast<Index>(i));
      std::array<TriMesh::VertexHandle, 3> copies;
      for (std::size_t c = 0; c < 3; ++c) {
        const Vec3& v = vertices[triangle[c]];
        copies[c] = mesh.add_vertex(TriMesh::Point(v.x(), v.y(), v.z()));
        source.push_back(triangle[c]);
      }
      mesh.add_face(copies[0], copies[1], copies[2]);  // an isolated triangle: always valid
      if (duplicated) ++*duplicated;
      continue;
    }
    if (!face.is_valid() && options.nonManifold == NonManifold::drop) {
      if (duplicated) ++*duplicated;
      continue;
    }
    if (!face.is_valid())
      throw std::invalid_argument("triangle (" + std::to_string(triangle[0]) + ", " + std::to_string(triangle[1]) +
                                  ", " + std::to_string(triangle[2]) + ") would make the mesh non-manifold");
  }
  if (!source.empty()) {
    // the input vertices' own indices, which the copies then take
    if (!findColumn(vertexColumns, kOrigin))
      vertexColumns.push_back(originColumn(std::span<const Index>(source).first(vertices.size())));
    for (auto& column : vertexColumns) column = gatherRows(column, source);
  }
  return Mesh(std::move(mesh), std::move(vertexColumns), std::move(options.faceColumns));
}

std::vector<Vec3> Mesh::vertices() const {
  std::vector<Vec3> result;
  result.reserve(mesh_->n_vertices());
  for (auto vertex : mesh_->vertices()) {
    const auto& p = mesh_->point(vertex);
    result.emplace_back(p[0], p[1], p[2]);
  }
  return result;
}

std::vector<std::array<Index, 3>> Mesh::triangles() const {
  std::vector<std::array<Index, 3>> result;
  result.reserve(mesh_->n_faces());
  for (auto face : mesh_->faces()) {
    std::array<Index, 3> corners{};
    std::size_t c = 0;
    for (auto vertex : mesh_->fv_range(face)) corners[c++] = static_cast<Index>(vertex.idx());
    result.push_back(corners);
  }
  return result;
}

std::size_t Mesh::boundaryLoopCount() const {
  std::vector<bool> visited(mesh_->n_halfedges(), false);
  std::size_t loops = 0;
  for (auto start : mesh_->halfedges()) {
    if (!mesh_->is_boundary(start) || visited[static_cast<std::size_t>(start.idx())]) continue;
    ++loops;
    auto halfedge = start;
    do {
      visited[static_cast<std::size_t>(halfedge.idx())] = true;
      halfedge = mesh_->next_halfedge_handle(halfedge);
    } while (halfedge != start && !visited[static_cast<std::size_t>(halfedge.idx())]);
  }
  return loops;
}

const Column* Mesh::findVertexColumn(std::string_view name) const { return findColumn(vertexColumns_, name); }

const Column* Mesh::findFaceColumn(std::string_view name) const { return findColumn(faceColumns_, name); }

std::span<const std::int32_t> Mesh::origin() const {
  const Column* origin = findVertexColumn(kOrigin);
  return origin ? origin->as<std::int32_t>() : std::span<const std::int32_t>();
}

Mesh Mesh::withVertexColumn(Column column) const {
  requireRows(column, vertexCount(), "vertex", "vertices");
  if (column.name() == kOrigin) requireOrigin(column);
  Mesh result = *this;
  putColumn(result.vertexColumns_, std::move(column));
  return result;
}

Mesh Mesh::withFaceColumn(Column column) const {
  requireRows(column, faceCount(), "face", "faces");
  Mesh result = *this;
  putColumn(result.faceColumns_, std::move(column));
  return result;
}

// ---- TypeInfo -------------------------------------------------------------

template <>
const TypeInfo& typeOf<Mesh>() {
  static const TypeInfoFor<Mesh> info("Mesh");
  return info;
}

Digest digestValue(const Mesh& mesh) {
  const auto vertices = mesh.vertices();
  const auto triangles = mesh.triangles();
  Hasher hasher;
  hasher.text("Mesh").u64(vertices.size()).array(std::span<const Vec3>(vertices));
  hasher.u64(triangles.size()).array(std::span<const std::array<Index, 3>>(triangles));
  hasher.u64(mesh.vertexColumns().size());
  hashColumns(hasher, mesh.vertexColumns());
  hasher.u64(mesh.faceColumns().size());
  hashColumns(hasher, mesh.faceColumns());
  return hasher.finish();
}

void serializeValue(const Mesh& mesh, ByteWriter& out) {
  const auto vertices = mesh.vertices();
  const auto triangles = mesh.triangles();
  out.array(std::span<const Vec3>(vertices));
  out.array(std::span<const std::array<Index, 3>>(triangles));
  writeColumns(mesh.vertexColumns(), out);
  writeColumns(mesh.faceColumns(), out);
}

std::shared_ptr<const void> deserializeValue(TypeTag<Mesh>, ByteReader& in) {
  const auto vertices = in.array<Vec3>();
  const auto triangles = in.array<std::array<Index, 3>>();
  MeshBuildOptions options;
  options.vertexColumns = readColumns(in, vertices.size(), "vertex");
  options.faceColumns = readColumns(in, triangles.size(), "face");
  try {
    return std::make_shared<const Mesh>(Mesh::fromArrays(vertices, triangles, std::move(options)));
  } catch (const std::invalid_argument& error) {
    throw CorruptData(std::string("stored mesh is invalid: ") + error.what());
  }
}

static nlohmann::json summarizeColumns(const std::vector<Column>& columns) {
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& column : columns) summary[column.name()] = summarizeColumn(column);
  return summary;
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
  summary["vertex_columns"] = summarizeColumns(mesh.vertexColumns());
  summary["face_columns"] = summarizeColumns(mesh.faceColumns());
  return summary;
}

// ---- compare --------------------------------------------------------------

namespace {

using Triangle = std::array<Index, 3>;

// Pairs of vertices by `origin`, when both meshes carry one naming each of
// their vertices once (a mesh with copies of vertices does not).
std::optional<std::vector<std::size_t>> matchByOrigin(const Mesh& expected, const Mesh& actual) {
  const auto from = expected.origin(), to = actual.origin();
  if (from.empty() || to.empty()) return std::nullopt;
  std::unordered_map<std::int32_t, std::size_t> byOrigin;
  for (std::size_t v = 0; v < to.size(); ++v) byOrigin.emplace(to[v], v);
  if (byOrigin.size() != to.size()) return std::nullopt;
  std::vector<std::size_t> match(from.size());
  for (std::size_t v = 0; v < from.size(); ++v) {
    auto found = byOrigin.find(from[v]);
    if (found == byOrigin.end()) return std::nullopt;
    match[v] = found->second;
    byOrigin.erase(found);  // a repeated expected origin finds nothing the second time
  }
  return match;
}

// Pairs of vertices by position: by index when every vertex lies within
// `reach` of its namesake; else each expected vertex takes the nearest
// actual vertex not taken yet among its 8 nearest (the nearest when all are
// taken, which leaves the faces of the vertices left out unpaired).
std::vector<std::size_t> matchByPosition(const std::vector<Vec3>& expected, const std::vector<Vec3>& actual,
                                         double reach) {
  std::vector<std::size_t> match(expected.size());
  bool sameOrder = true;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    match[v] = v;
    sameOrder = sameOrder && (expected[v] - actual[v]).norm() <= reach;
  }
  if (sameOrder || expected.empty()) return match;
  const KdTree tree(actual);
  std::vector<bool> taken(actual.size(), false);
  std::vector<Index> nearest;
  std::vector<double> sqDistance;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    tree.knn(expected[v], std::min<std::size_t>(8, actual.size()), nearest, sqDistance);
    auto free = std::find_if(nearest.begin(), nearest.end(), [&](Index candidate) { return !taken[candidate]; });
    match[v] = free == nearest.end() ? nearest.front() : *free;
    taken[match[v]] = true;
  }
  return match;
}

// Rotated to start at its smallest corner: the same triangle with the same
// orientation has one form.
Triangle canonical(Triangle triangle) {
  std::rotate(triangle.begin(), std::min_element(triangle.begin(), triangle.end()), triangle.end());
  return triangle;
}

constexpr Index kUnpaired = std::numeric_limits<Index>::max();

std::string triangleText(const Triangle& triangle) {
  std::string text = "(";
  for (std::size_t c = 0; c < 3; ++c)
    text += (c ? ", " : "") + (triangle[c] == kUnpaired ? std::string("?") : std::to_string(triangle[c]));
  return text + ")";
}

// Canonical triangles with their face index, sorted.
using FaceList = std::vector<std::pair<Triangle, std::size_t>>;

FaceList canonicalFaces(const std::vector<Triangle>& triangles, const std::vector<Index>& renumber) {
  FaceList faces;
  faces.reserve(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    Triangle triangle = triangles[f];
    if (!renumber.empty())
      for (Index& corner : triangle) corner = renumber[corner];
    faces.emplace_back(canonical(triangle), f);
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// The faces of both meshes as sets; on equal sets, the face of `actual`
// paired with each face of `expected`, else nullopt (with a report line).
std::optional<std::vector<std::size_t>> compareFaces(const Mesh& expected, const Mesh& actual,
                                                     const std::vector<std::size_t>& vertexMatch,
                                                     CompareReport& report) {
  std::vector<Index> toExpected(actual.vertexCount(), kUnpaired);
  for (std::size_t v = 0; v < vertexMatch.size(); ++v) toExpected[vertexMatch[v]] = static_cast<Index>(v);
  const FaceList want = canonicalFaces(expected.triangles(), {});
  const FaceList got = canonicalFaces(actual.triangles(), toExpected);
  std::vector<std::size_t> faceMatch(want.size());
  std::size_t missing = 0, extra = 0;
  std::optional<Triangle> firstMissing, firstExtra;
  std::size_t i = 0, j = 0;
  while (i < want.size() || j < got.size()) {
    if (j == got.size() || (i < want.size() && want[i].first < got[j].first)) {
      if (!missing++) firstMissing = want[i].first;
      ++i;
    } else if (i == want.size() || got[j].first < want[i].first) {
      if (!extra++) firstExtra = got[j].first;
      ++j;
    } else {
      faceMatch[want[i].second] = got[j].second;
      ++i;
      ++j;
    }
  }
  if (!missing && !extra) return faceMatch;
  report.fail("faces: " + std::to_string(missing) + " of " + std::to_string(want.size()) +
              " expected triangles are missing" + (firstMissing ? ", first " + triangleText(*firstMissing) : "") +
              "; " + std::to_string(extra) + " others found" +
              (firstExtra ? ", first " + triangleText(*firstExtra) : "") +
              " (corners in the expected mesh's vertex numbering, starting at the smallest; ? for a vertex not "
              "paired)");
  return std::nullopt;
}

bool sameColumnNames(const char* what, const std::vector<Column>& expected, const std::vector<Column>& actual,
                     CompareReport& report) {
  const auto want = columnNames(expected), got = columnNames(actual);
  if (want == got) return true;
  report.fail(std::string(what) + " columns: expected [" + joinNames(want) + "], got [" + joinNames(got) + "]");
  return false;
}

}  // namespace

CompareReport compareValues(const Mesh& expected, const Mesh& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.vertexCount() != actual.vertexCount() || expected.faceCount() != actual.faceCount() ||
      expected.boundaryLoopCount() != actual.boundaryLoopCount()) {
    report.fail("mesh counts: expected " + summarizeValue(expected).dump() + ", got " +
                summarizeValue(actual).dump());
    return report;
  }
  const bool sameVertexColumns = sameColumnNames("vertex", expected.vertexColumns(), actual.vertexColumns(), report);
  const bool sameFaceColumns = sameColumnNames("face", expected.faceColumns(), actual.faceColumns(), report);
  if (!sameVertexColumns || !sameFaceColumns) return report;

  const auto want = expected.vertices(), got = actual.vertices();
  const double reach = tolerance.position * boundingBoxDiagonal(want);
  std::optional<std::vector<std::size_t>> byOrigin = matchByOrigin(expected, actual);
  const std::vector<std::size_t> match = byOrigin ? std::move(*byOrigin) : matchByPosition(want, got, reach);
  comparePositions(want, got, match, tolerance, report);
  for (const auto& column : expected.vertexColumns())
    compareColumn(column, *actual.findVertexColumn(column.name()), match, tolerance, report);
  if (const auto faceMatch = compareFaces(expected, actual, match, report))
    for (const auto& column : expected.faceColumns())
      compareColumn(column, *actual.findFaceColumn(column.name()), *faceMatch, tolerance, report);
  return report;
}

std::size_t byteSizeOf(const Mesh& mesh) {
  std::size_t bytes = mesh.vertexCount() * sizeof(Vec3) + mesh.faceCount() * 3 * sizeof(Index);
  for (const auto& column : mesh.vertexColumns()) bytes += column.byteSize();
  for (const auto& column : mesh.faceColumns()) bytes += column.byteSize();
  return bytes;
}

}  // namespace pcflow
