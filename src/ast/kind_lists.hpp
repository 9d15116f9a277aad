#pragma once
/// KindLists<std::variant<T...>>: a sequence of variant values stored as one list per alternative, plus the
/// order they were added in.
///
/// Why not std::vector<std::variant<T...>>: every entry of that is as large as the largest alternative. A
/// file's declarations are mostly resources, skills and claims, whose sizes differ by two to one, and a large
/// spec holds hundreds of thousands of them at once, so the padding was a fifth of a wide spec's peak memory.
/// Here each declaration costs its own size, plus eight bytes for its place in the order.
#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace iinv::ast {

template <typename Variant>
class KindLists;

template <typename... T>
class KindLists<std::variant<T...>> {
 public:
  using Value = std::variant<T...>;

  /// Appends the value's alternative to its own list.
  void push_back(Value value) {
    const auto kind = static_cast<std::uint32_t>(value.index());
    std::visit(
        [&](auto&& alternative) {
          auto& list = std::get<std::vector<std::decay_t<decltype(alternative)>>>(lists_);
          order_.push_back({kind, static_cast<std::uint32_t>(list.size())});
          list.push_back(std::forward<decltype(alternative)>(alternative));
        },
        std::move(value));
  }
  static constexpr std::size_t kinds = sizeof...(T);
  /// Room for `per_kind[i]` values of the i-th alternative. Counting first and reserving matters for a
  /// large list: grown by doubling, the lists held up to twice their size, and each re-growth left the
  /// old block behind in the process's memory.
  void reserve(const std::array<std::size_t, kinds>& per_kind) {
    std::size_t total = 0;
    for (std::size_t n : per_kind) total += n;
    order_.reserve(total);
    reserve_lists(per_kind, std::index_sequence_for<T...>{});
  }

  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

  /// Every value of one alternative, in the order added.
  template <typename U>
  const std::vector<U>& of() const {
    return std::get<std::vector<U>>(lists_);
  }
  template <typename U>
  std::vector<U>& of() {
    return std::get<std::vector<U>>(lists_);
  }

  /// The position of U among the alternatives (kinds when it is none of them).
  template <typename U>
  static constexpr std::size_t index_of() {
    std::size_t i = 0;
    const bool found = ((std::is_same_v<U, T> ? true : (++i, false)) || ...);
    return found ? i : kinds;
  }

  /// The index-th value added, if it is a U.
  template <typename U>
  const U* get_if(std::size_t index) const {
    const Entry e = order_.at(index);
    if (e.kind != index_of<U>()) return nullptr;
    return &of<U>()[e.index];
  }

  /// Calls f on every value, in the order added.
  template <typename F>
  void visit(F&& f) const {
    for (const Entry& e : order_) visit_entry<0>(e, f);
  }

 private:
  struct Entry {
    std::uint32_t kind;
    std::uint32_t index;
  };

  template <std::size_t... I>
  void reserve_lists(const std::array<std::size_t, kinds>& per_kind, std::index_sequence<I...>) {
    (std::get<I>(lists_).reserve(per_kind[I]), ...);
  }

  template <std::size_t I, typename F>
  void visit_entry(Entry e, F& f) const {
    if constexpr (I < sizeof...(T)) {
      if (e.kind == I) {
        f(std::get<I>(lists_)[e.index]);
      } else {
        visit_entry<I + 1>(e, f);
      }
    }
  }

  std::tuple<std::vector<T>...> lists_;
  std::vector<Entry> order_;
};

}  // namespace iinv::ast
