// What the runtime knows about each type of value that flows on edges: how to
// identify it (digest), store it (serialize), show it (summary) and check it
// against a snapshot (compare). One TypeInfo per value type.
#pragma once
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/graph/bytes.hpp"
#include "pcflow/graph/digest.hpp"

namespace pcflow {

// Tolerances of a compare. Nothing is rounded: each quantity is checked
// against its own tolerance.
struct CompareTolerance {
  double position = 1e-9;    // positions, relative to the bounding-box diagonal
  double angleDegrees = 1e-6;  // unit-vector columns (normals, directions)
  double relative = 1e-9;    // other numbers: |a - b| <= relative * max(|a|, |b|) + absolute
  double absolute = 1e-12;
  bool signFreeVectors = false;  // compare unit vectors up to sign (unoriented normals)
};

struct CompareReport {
  bool equal = true;
  std::vector<std::string> differences;  // worst offenders first, a line each

  void fail(std::string line) {
    equal = false;
    differences.push_back(std::move(line));
  }
};

class TypeInfo {
 public:
  virtual ~TypeInfo() = default;
  virtual std::string_view name() const = 0;
  virtual Digest digest(const void* value) const = 0;
  virtual void serialize(const void* value, ByteWriter& out) const = 0;
  virtual std::shared_ptr<const void> deserialize(ByteReader& in) const = 0;
  virtual nlohmann::json summary(const void* value) const = 0;
  virtual CompareReport compare(const void* expected, const void* actual,
                                const CompareTolerance& tolerance) const = 0;
  virtual std::size_t byteSize(const void* value) const = 0;
};

// typeOf<T>() is the TypeInfo of a value type; each type's header declares
// its specialization and one .cpp defines it (one instance per process, even
// across shared libraries).
template <class T>
const TypeInfo& typeOf();

// Implements TypeInfo from free functions found by argument-dependent lookup
// for T: digestValue, serializeValue, deserializeValue(tag), summarizeValue,
// compareValues, byteSizeOf.
template <class T>
struct TypeTag {};

template <class T>
class TypeInfoFor final : public TypeInfo {
 public:
  explicit TypeInfoFor(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  Digest digest(const void* value) const override { return digestValue(as(value)); }
  void serialize(const void* value, ByteWriter& out) const override {
    serializeValue(as(value), out);
  }
  std::shared_ptr<const void> deserialize(ByteReader& in) const override {
    return deserializeValue(TypeTag<T>{}, in);
  }
  nlohmann::json summary(const void* value) const override { return summarizeValue(as(value)); }
  CompareReport compare(const void* expected, const void* actual,
                        const CompareTolerance& tolerance) const override {
    return compareValues(as(expected), as(actual), tolerance);
  }
  std::size_t byteSize(const void* value) const override { return byteSizeOf(as(value)); }

 private:
  static const T& as(const void* value) { return *static_cast<const T*>(value); }
  std::string name_;
};

}  // namespace pcflow
