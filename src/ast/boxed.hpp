#pragma once
/// Boxed<T>: an optional value kept on the heap, copied deeply.
///
/// Why: a syntax tree holds a spec's every declaration at once, and a large spec has hundreds of thousands
/// of nodes. A part that few nodes have (a label, a condition, a composite skill's body, a simulation
/// claim's scenario) costs its full size in every node when held inline, and the largest declaration sets
/// the size of every entry of a file's declaration list. Boxed, an absent part costs one pointer.
/// It reads like std::optional: test it, then `*b` or `b->`.
#include <memory>
#include <utility>

namespace iinv::ast {

template <typename T>
class Boxed {
 public:
  Boxed() = default;
  // Implicit, as std::optional's is: the grammar's actions assign a parsed part straight into its box.
  Boxed(T value) : value_(std::make_unique<T>(std::move(value))) {}
  Boxed(const Boxed& other) : value_(other.value_ ? std::make_unique<T>(*other.value_) : nullptr) {}
  Boxed(Boxed&&) noexcept = default;
  Boxed& operator=(const Boxed& other) {
    if (this != &other) value_ = other.value_ ? std::make_unique<T>(*other.value_) : nullptr;
    return *this;
  }
  Boxed& operator=(Boxed&&) noexcept = default;
  ~Boxed() = default;

  explicit operator bool() const { return value_ != nullptr; }
  const T& operator*() const { return *value_; }
  T& operator*() { return *value_; }
  const T* operator->() const { return value_.get(); }
  T* operator->() { return value_.get(); }

 private:
  std::unique_ptr<T> value_;
};

}  // namespace iinv::ast
