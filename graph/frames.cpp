#include "pcflow/graph/frames.hpp"

#include <numeric>

#include "pcflow/graph/compare_util.hpp"

namespace pcflow {

template <>
const TypeInfo& typeOf<Frames>() {
  static const TypeInfoFor<Frames> info("Frames");
  return info;
}

namespace {

// The vector fields in one fixed order, for hashing, storing and comparing.
template <class F>
void forEachVectorField(const Frames& frames, F&& visit) {
  visit("centroid", frames.centroid);
  visit("normal", frames.normal);
  visit("tangent", frames.tangent);
  visit("bitangent", frames.bitangent);
  visit("eigenvalues", frames.eigenvalues);
}

}  // namespace

Digest digestValue(const Frames& frames) {
  Hasher hasher;
  hasher.text("Frames");
  forEachVectorField(frames, [&](const char*, const std::vector<Vec3>& field) {
    hasher.array(std::span<const Vec3>(field));
  });
  hasher.array(std::span<const std::uint8_t>(frames.status));
  return hasher.finish();
}

void serializeValue(const Frames& frames, ByteWriter& out) {
  forEachVectorField(frames, [&](const char*, const std::vector<Vec3>& field) {
    out.array(std::span<const Vec3>(field));
  });
  out.array(std::span<const std::uint8_t>(frames.status));
}

std::shared_ptr<const void> deserializeValue(TypeTag<Frames>, ByteReader& in) {
  auto frames = std::make_shared<Frames>();
  for (auto* field : {&frames->centroid, &frames->normal, &frames->tangent, &frames->bitangent,
                      &frames->eigenvalues})
    *field = in.array<Vec3>();
  frames->status = in.array<std::uint8_t>();
  const std::size_t n = frames->normal.size();
  for (auto* field : {&frames->centroid, &frames->tangent, &frames->bitangent, &frames->eigenvalues})
    if (field->size() != n) throw CorruptData("frame fields have different lengths");
  if (frames->status.size() != n) throw CorruptData("frame status has a different length");
  return frames;
}

nlohmann::json summarizeValue(const Frames& frames) {
  std::size_t counts[3] = {0, 0, 0};
  for (std::uint8_t status : frames.status) ++counts[std::min<std::uint8_t>(status, 2)];
  nlohmann::json summary = {{"frames", frames.size()},
                            {"stable", counts[0]},
                            {"unstable", counts[1]},
                            {"undefined", counts[2]}};
  summary["eigenvalues"] = summarizeColumn(Column::vectors("eigenvalues", frames.eigenvalues));
  return summary;
}

CompareReport compareValues(const Frames& expected, const Frames& actual, const CompareTolerance& tolerance) {
  CompareReport report;
  if (expected.size() != actual.size()) {
    report.fail("frame count: expected " + std::to_string(expected.size()) + ", got " +
                std::to_string(actual.size()));
    return report;
  }
  std::vector<std::size_t> identity(expected.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  comparePositions(expected.centroid, actual.centroid, identity, tolerance, report);
  const std::vector<Vec3> Frames::*fields[] = {&Frames::normal, &Frames::tangent, &Frames::bitangent,
                                               &Frames::eigenvalues};
  const char* names[] = {"normal", "tangent", "bitangent", "eigenvalues"};
  for (std::size_t f = 0; f < 4; ++f)
    compareColumn(Column::vectors(names[f], expected.*fields[f]), Column::vectors(names[f], actual.*fields[f]),
                  identity, tolerance, report);
  if (expected.status != actual.status) report.fail("frame status differs");
  return report;
}

std::size_t byteSizeOf(const Frames& frames) { return frames.size() * (5 * sizeof(Vec3) + 1); }

}  // namespace pcflow
