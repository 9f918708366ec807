// A value on an edge of the graph: immutable, shared, typed at run time.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>

#include "pcflow/graph/type_info.hpp"

namespace pcflow {

class Value {
 public:
  Value() = default;
  Value(const TypeInfo& type, std::shared_ptr<const void> data)
      : type_(&type), data_(std::move(data)) {}

  template <class T>
  static Value of(std::shared_ptr<const T> data) {
    return Value(typeOf<T>(), std::move(data));
  }
  template <class T>
  static Value of(T data) {
    return of<T>(std::make_shared<const T>(std::move(data)));
  }

  explicit operator bool() const { return data_ != nullptr; }
  const TypeInfo& type() const {
    if (!type_) throw std::logic_error("empty value");
    return *type_;
  }
  std::string_view typeName() const { return type_ ? type_->name() : std::string_view("none"); }
  const void* raw() const { return data_.get(); }

  template <class T>
  bool is() const {
    return type_ && type_->name() == typeOf<T>().name();
  }
  template <class T>
  const T& as() const {
    return *share<T>();
  }
  template <class T>
  std::shared_ptr<const T> share() const {
    if (!is<T>())
      throw std::logic_error("value is a " + std::string(typeName()) + ", not a " +
                             std::string(typeOf<T>().name()));
    return std::static_pointer_cast<const T>(data_);
  }

  Digest digest() const { return type().digest(raw()); }
  std::size_t byteSize() const { return type().byteSize(raw()); }
  nlohmann::json summary() const { return type().summary(raw()); }

 private:
  const TypeInfo* type_ = nullptr;
  std::shared_ptr<const void> data_;
};

}  // namespace pcflow
