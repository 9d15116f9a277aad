#include "calculus/channels.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

namespace iinv::calc {

ChannelMatching match_channels(const std::vector<Channel>& a, const std::vector<Channel>& b) {
  std::vector<std::size_t> a_order(a.size()), b_order(b.size());
  std::iota(a_order.begin(), a_order.end(), 0);
  std::iota(b_order.begin(), b_order.end(), 0);
  std::stable_sort(a_order.begin(), a_order.end(), [&](std::size_t x, std::size_t y) { return a[x].bits > a[y].bits; });
  std::stable_sort(b_order.begin(), b_order.end(), [&](std::size_t x, std::size_t y) { return b[x].bits < b[y].bits; });
  std::vector<std::uint64_t> free(b.size());
  for (std::size_t j = 0; j < b.size(); ++j) free[j] = b[j].multiplicity;

  ChannelMatching out;
  for (std::size_t i : a_order) {
    std::uint64_t left = a[i].multiplicity;
    for (std::size_t j : b_order) {
      if (left == 0) break;
      if (b[j].kind != a[i].kind || b[j].bits < a[i].bits || free[j] == 0) continue;
      const std::uint64_t take = std::min(left, free[j]);
      out.assignments.push_back({i, j, take});
      free[j] -= take;
      left -= take;
    }
    out.unmatched_bits += left * a[i].bits;
  }
  return out;
}

std::optional<std::uint64_t> check_matching(const std::vector<Channel>& a, const std::vector<Channel>& b,
                                            const std::vector<ChannelAssignment>& assignments) {
  std::vector<std::uint64_t> used_a(a.size(), 0), used_b(b.size(), 0);
  for (const ChannelAssignment& m : assignments) {
    if (m.a >= a.size() || m.b >= b.size()) return std::nullopt;
    if (a[m.a].kind != b[m.b].kind || b[m.b].bits < a[m.a].bits) return std::nullopt;
    used_a[m.a] += m.count;
    used_b[m.b] += m.count;
  }
  std::uint64_t unmatched = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (used_a[i] > a[i].multiplicity) return std::nullopt;
    unmatched += (a[i].multiplicity - used_a[i]) * a[i].bits;
  }
  for (std::size_t j = 0; j < b.size(); ++j) {
    if (used_b[j] > b[j].multiplicity) return std::nullopt;
  }
  return unmatched;
}

}  // namespace iinv::calc
