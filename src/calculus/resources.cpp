#include "calculus/resources.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace iinv::calc {

namespace {
constexpr const char* kind_names[] = {"sensor",        "effector", "state",    "computation",
                                      "communication", "clock",    "mechanics"};
}

const char* kind_name(Kind k) { return kind_names[static_cast<int>(k)]; }

std::optional<Kind> kind_from_name(const std::string& name) {
  for (int i = 0; i < 7; ++i) {
    if (name == kind_names[i]) return static_cast<Kind>(i);
  }
  return std::nullopt;
}

ResourceId ResourceTable::add(Resource r) {
  const auto id = static_cast<ResourceId>(resources_.size());
  by_name_.emplace(r.name, id);
  resources_.push_back(std::move(r));
  return id;
}

void ResourceTable::close() {
  const std::size_t n = resources_.size();
  // Sparse: most resources provide nothing, and a spec may declare thousands. One flat array (closure_ids_,
  // each resource's part sorted) instead of a vector per resource: certificates build small tables often.
  closure_begin_.assign(n + 1, 0);
  closure_ids_.clear();
  std::vector<std::size_t> seen_in(n, SIZE_MAX);
  std::vector<ResourceId> stack;
  // Depth-first search from every resource along `provides`; cycles are harmless (docs/language.md §3).
  for (std::size_t start = 0; start < n; ++start) {
    const std::size_t first = closure_ids_.size();
    stack.assign(1, static_cast<ResourceId>(start));
    while (!stack.empty()) {
      const ResourceId r = stack.back();
      stack.pop_back();
      if (seen_in[r] == start) continue;
      seen_in[r] = start;
      closure_ids_.push_back(r);
      for (ResourceId p : resources_[r].provides) stack.push_back(p);
    }
    std::sort(closure_ids_.begin() + static_cast<std::ptrdiff_t>(first), closure_ids_.end());
    closure_begin_[start + 1] = closure_ids_.size();
  }
  servers_.assign(n, {});
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t i = closure_begin_[s]; i < closure_begin_[s + 1]; ++i) {
      servers_[closure_ids_[i]].push_back(static_cast<ResourceId>(s));
    }
  }
}

bool ResourceTable::serves(ResourceId server, ResourceId demanded) const {
  const auto first = closure_ids_.begin() + static_cast<std::ptrdiff_t>(closure_begin_[server]);
  const auto last = closure_ids_.begin() + static_cast<std::ptrdiff_t>(closure_begin_[server + 1]);
  return std::binary_search(first, last, demanded);
}

std::optional<ResourceId> ResourceTable::find(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

ResourceCounts without_mechanics(const ResourceTable& table, ResourceCounts counts) {
  for (auto it = counts.begin(); it != counts.end();) {
    it = table[it->first].kind == Kind::mechanics ? counts.erase(it) : std::next(it);
  }
  return counts;
}

std::uint64_t total_cost(const ResourceTable& table, const ResourceCounts& counts) {
  std::uint64_t sum = 0;
  for (const auto& [id, n] : counts) {
    if (table[id].kind != Kind::mechanics) sum += table[id].cost * n;
  }
  return sum;
}

std::uint64_t total_count(const ResourceCounts& counts) {
  std::uint64_t sum = 0;
  for (const auto& [id, n] : counts) sum += n;
  return sum;
}

std::string format_counts(const ResourceTable& table, const ResourceCounts& counts) {
  std::vector<std::pair<std::string, std::uint64_t>> items;
  for (const auto& [id, n] : counts) {
    if (n > 0) items.emplace_back(table[id].name, n);
  }
  std::sort(items.begin(), items.end());
  std::string out;
  for (const auto& [name, n] : items) {
    if (!out.empty()) out += ", ";
    out += n == 1 ? name : fmt::format("{} x {}", n, name);
  }
  return out;
}

}  // namespace iinv::calc
